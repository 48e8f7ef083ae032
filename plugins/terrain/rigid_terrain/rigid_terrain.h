// Terrain RigidTerrain: Chrono's rigid terrain JSON read as it is, with box,
// mesh and height-map patches.
//
//   "Patches": [ { "Location": [x, y, z],            // origin of the patch frame T, world, m
//                  "Orientation": [e0, e1, e2, e3],  // R_WT
//                  "Geometry": { "Dimensions": [length, width, thickness] }   // box, m
//                           or { "Mesh Filename": "terrain/meshes/bump.obj" } // OBJ, vertices in T
//                           or { "Height Map Filename": "terrain/height_maps/bump64.bmp",
//                                "Size": [length, width], "Height Range": [min, max] },  // m
//                  "Contact Material": { "Coefficient of Friction": 0.9,
//                                        "Coefficient of Restitution": 0.01, ... },
//                  "Visualization": { ... } }, ... ]
//
// Any number of patches of any kinds, overlapping or not; at a world point
// (x, y) the terrain is the highest patch surface above or below it (ties:
// the patch listed first).  A box patch is its top face (box_patch.h), a mesh
// patch its highest triangle, cast exactly through a BVH (mesh_patch.h), a
// height map bilinear between its pixels (height_map_patch.h, bmp_reader.h
// for the image).  File names resolve against the data path.
// "Properties" of the contact material (Young Modulus, Poisson Ratio) feed
// the kernel's smooth contact, for which initialize() registers each patch
// as static geometry on the ground: a box as a bounded plane, a height map as
// a height field, a mesh as a height field resampled from its exact heights
// (the kernel has no sphere/cylinder vs static mesh contact; see
// mesh_patch.h).  "Coefficients" are not used.
//
// Off the terrain: where no patch lies under (x, y), height(), normal() and
// friction() return NaN (all components), on purpose: no tire force can be
// computed there, and a NaN stops the run with a message instead of letting
// the vehicle roll on an invented plane.  The vehicle checks
// on_terrain(x, y) (or std::isnan(height(x, y))) for each wheel and reports
// "left the terrain" with the wheel, the time and the point.
#pragma once

#include <span>
#include <vector>

#include "box_patch.h"
#include "height_map_patch.h"
#include "mesh_patch.h"
#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

class RigidTerrain final : public TerrainSubsystem {
 public:
  static constexpr const char* kTemplate = "RigidTerrain";
  static constexpr const char* kMeaning = "rigid box, mesh and height-map patches: height, normal and friction of the highest patch";
  static std::span<const motive_param> parameters();

  struct Params {
    std::vector<terrain::BoxPatch> patches;  // the box patches
    std::vector<terrain::MeshPatch> meshes;
    std::vector<terrain::HeightMapPatch> height_maps;
    // each patch's position in "Patches", per kind (SurfacePoint::patch)
    std::vector<int> patch_index, mesh_index, height_map_index;
    // "Mesh Contact": mesh patches as resampled height fields for contact
    bool mesh_as_height_field = false;
  };

  RigidTerrain(const ConfigValue& config, const CreateContext& context);

  // Registers the patches as static contact geometry (rigid_terrain.cpp).
  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }

  double height(double x, double y) const noexcept override { return query(x, y).height; }
  Vec3 normal(double x, double y) const noexcept override { return query(x, y).normal_W; }
  double friction(double x, double y) const noexcept override { return query(x, y).friction; }

  // Whether a patch lies under (x, y); false where height() is NaN.
  bool on_terrain(double x, double y) const noexcept { return query(x, y).found(); }
  // The highest patch surface at (x, y); SurfacePoint::patch is the patch's
  // position in "Patches".
  terrain::SurfacePoint query(double x, double y) const noexcept;
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
};

}  // namespace motive::plugins
