// Terrain SCMTerrain: deformable soil after the Soil Contact Model
// (scm_soil.h), as a terrain subsystem.  Reads Chrono's SCM JSON as it is
// (scm_params.h).
//
// Contact: at the first synchronize() it takes every collision shape the
// system holds on a free body (rigid cylinder or mesh tires, track shoes,
// any sphere, box, cylinder, capsule or mesh) and, each step, casts vertical
// rays from the soil nodes under each shape's bounding box; the soil's force
// and torque on each body are added as external loads (at the body's centre
// of mass, the node forces' resultant and moment about it) before the kernel
// step.  Semi-empirical tires get the deformed surface from height() (normal
// +z, the patch is flat apart from the ruts; friction tan(phi)).
//
// Off the patch, height() and friction() are NaN and normal() is NaN (the run
// loop then reports that the vehicle left the terrain); synchronize() fails
// with a message naming the body and the point when a shape near the soil
// surface has left the patch.
//
// Soil state (the plastic sinkage of every touched node) lives in the
// sparse grid, outside the kernel's state block (its size changes as it
// grows); num_states/save_state/restore_state give it in the growing form.
#pragma once

#include "scm_params.h"
#include "scm_soil.h"

#include "motive/plugin_api/subsystem.h"
#include "motive/plugin_api/terrain_ports.h"

#include <deque>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace motive::plugins {
namespace scm {
class SoilElement;
}

class SCMTerrain : public TerrainSubsystem, public SoilNodesPort {
 public:
  static constexpr const char* kTemplate = "SCMTerrain";
  static constexpr const char* kMeaning =
      "SCM deformable soil: Bekker-Wong pressure, Mohr-Coulomb/Janosi shear, sparse tiled grid, per-body tasks on a thread team";
  static std::span<const motive_param> parameters() { return scm::parameter_description(); }

  SCMTerrain(const ConfigValue& config, const CreateContext& context);
  explicit SCMTerrain(const scm::Params& params);
  ~SCMTerrain() override;

  Status initialize(const BuildContext& ctx) noexcept override;
  // Finds the shapes (first call), casts the rays and adds the soil loads.
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }
  // The soil (every touched node, the contact lists, the last loads) in the
  // growing form of motive/plugin_api/growing_state.h (scm_checkpoint.cpp);
  // restore_state into a terrain of the same file, driven on or not (its
  // nodes are forgotten first: the live view's reset).
  int num_states() const noexcept override;
  void save_state(double* out) const noexcept override;
  void restore_state(const double* in) noexcept override;

  double height(double x, double y) const noexcept override { return soil_.height(x, y); }
  Vec3 normal(double x, double y) const noexcept override;
  double friction(double x, double y) const noexcept override;
  // The soil's resultant on the body in the last step (centre of pressure,
  // largest sinkage as the depth); false when the body touched no soil.
  bool load_on(BodyId body, ContactResultant& out) const noexcept override;

  // SoilNodesPort (scm_soil_nodes_port.cpp): the stored nodes for output files
  SoilGridFrame soil_grid() const noexcept override;
  void stored_soil_nodes(std::vector<SoilNodeState>& out) const override;

  const scm::SoilGrid& soil() const noexcept { return soil_; }
  scm::SoilGrid& soil() noexcept { return soil_; }
  // The loads of the last synchronize(), one per shape found.
  const std::vector<scm::SoilLoad>& last_loads() const noexcept { return loads_; }
  int num_shapes() const noexcept { return static_cast<int>(shapes_.size()); }

 private:
  void find_shapes();
  void print_timings() const;

  scm::SoilGrid soil_;
  System* system_ = nullptr;
  bool shapes_found_ = false;
  std::vector<int> shapes_;     // contact shape indices on free bodies
  std::vector<double> radii_;   // their bounding radii, m
  std::vector<const ContactShape*> ray_shapes_;  // what the rays see of each: the shape, or its hull's mesh
  std::deque<ContactShape> hull_meshes_;         // (a deque: the pointers stay valid)
  std::vector<scm::SoilContactBody> bodies_;
  std::vector<scm::SoilLoad> loads_;
  double last_time_ = 0;
  bool started_ = false;
  // the soil element of each body with shapes (owned by the System)
  std::vector<std::pair<BodyId, scm::SoilElement*>> elements_;
  std::unique_ptr<scm::UpdateTimings> timings_;  // MOTIVE_SCM_PROFILE set
  std::string profile_file_;                      // MOTIVE_SCM_PROFILE_FILE, with it
};

}  // namespace motive::plugins
