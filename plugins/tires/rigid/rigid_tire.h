// Tire RigidTire: the tire as a rigid body surface in the kernel's smooth
// contact (motive/kernel/contact.h): a cylinder of the tire's radius and
// width about the wheel's spin axis y, or a mesh (OBJ) given in the wheel
// frame.  It applies no force itself: initialize() adds the contact shape to
// the wheel body, the kernel's contact stage computes the forces with the
// terrain (and any obstacle) inside the implicit step, and report() reads
// their resultant back for output channels.  Its material asks for Chrono's
// SMC tangential law (FrictionLaw::SmcOneStep, motive/kernel/contact.h), as
// Chrono's RigidTire gets from its ChSystemSMC.
//
// Frames: W world, S the wheel (spindle) body, spin axis y_S; K the contact
// frame of TireSubsystem::Report (z_K the terrain normal, x_K = y_S x z_K).
#pragma once

#include "rigid_tire_params.h"

#include <span>

namespace motive::plugins {

class RigidTire final : public TireSubsystem {
 public:
  static constexpr const char* kTemplate = "RigidTire";
  static constexpr const char* kMeaning = "rigid cylinder or mesh tire in the kernel's smooth (penalty) contact, with Chrono's SMC friction "
      "(viscous k_t h + g_t up to mu f_n)";
  static std::span<const motive_param> parameters() { return rigid_tire::parameter_description(); }

  using Params = rigid_tire::Params;

  RigidTire(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  // Reads the contact resultant of the last step into the report; adds no load.
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }

  double unloaded_radius() const noexcept override { return params_.radius; }
  double width() const noexcept override { return params_.width; }
  double mass() const noexcept override { return params_.mass; }
  Vec3 inertia() const noexcept override { return params_.inertia; }
  void set_terrain(const TerrainSubsystem* terrain) noexcept override { terrain_ = terrain; }
  void set_step(double) noexcept override {}
  Report report() const noexcept override { return report_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  System* system_ = nullptr;
  BodyId wheel_;
  const TerrainSubsystem* terrain_ = nullptr;
  Report report_;
};

}  // namespace motive::plugins
