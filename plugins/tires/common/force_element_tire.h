// The frame of every semi-empirical (force element) tire plugin: it keeps the
// wheel body and terrain, finds the contact patch each step (tire_contact.h),
// asks the model for its forces, applies them, substeps the model's states
// in advance(), and reports.  A model implements only what is its own:
//
//   class FialaTire final : public ForceElementTire {
//     FialaTire(...) { ...; set_properties(r0, width, mass, inertia, mu0, method); }
//     Output evaluate(const tire_common::Patch& patch, double time) override;
//     void integrate(const tire_common::Patch& patch, double h) override;  // states, if any
//   };
//
// Shared by the models too: slip_relaxation.h (Fiala, TMsimple),
// transient_slips.h (Pac02, Pac89), config_problems.h (parameter readers),
// tire_estimate.h (TMeasy, TMsimple).
//
// (cf. Chrono's ChForceElementTire, which splits its tires the same way.)
#pragma once

#include "tire_contact.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/wheel_ports.h"

namespace motive::plugins {

// It can sit on a dual wheel, off its body's origin (OffsetWheelTire).
class ForceElementTire : public TireSubsystem, public OffsetWheelTire {
 public:
  void set_wheel_offset(double offset) noexcept override { wheel_offset_ = offset; }
  // Keeps the system and the wheel body (ctx.attach_to); builds nothing.
  Status initialize(const BuildContext& ctx) noexcept override;
  // Finds the patch, evaluates the model and adds its force and moment to
  // the wheel's external loads (the vehicle clears them once per step).
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  // Records `step` (vehicle_step_) and integrates the model's states over
  // it in substeps of the tire step, with the patch of the last
  // synchronize() or, with find_contact_after_step_, the patch found again
  // after the vehicle's step.
  Status advance(double step) noexcept override;
  BuildSummary built() const noexcept override { return {}; }

  void set_terrain(const TerrainSubsystem* terrain) noexcept override { terrain_ = terrain; }
  void set_step(double step) noexcept override { step_ = step; }
  Report report() const noexcept override { return report_; }
  const tire_common::Patch& patch() const noexcept { return patch_; }

  // The tire's own state: the model's (num_model_states()), then the frame's
  // vehicle step (vehicle_step_, which the next synchronize() uses: a run
  // restarted from a checkpoint needs it before its first advance()).
  int num_states() const noexcept final { return num_model_states() + 1; }
  void save_state(double* out) const noexcept final {
    save_model_state(out);
    out[num_model_states()] = vehicle_step_;
  }
  void restore_state(const double* in) noexcept final {
    restore_model_state(in);
    vehicle_step_ = in[num_model_states()];
  }

  // What the model's parameters give (set_properties()).
  double unloaded_radius() const noexcept override { return contact_radius_; }
  double width() const noexcept override { return contact_width_; }
  double mass() const noexcept override { return mass_; }
  Vec3 inertia() const noexcept override { return inertia_; }

 protected:
  // What a model returns: force and moment on the wheel in K about the
  // contact point, and the slips it used (for the report).
  struct Output {
    Vec3 force_K = Vec3::Zero();   // Fx, Fy, Fz, N
    Vec3 moment_K = Vec3::Zero();  // Mx, My, Mz, N m
    double kappa = 0;              // -
    double alpha = 0;              // rad, Motive's sign (tire_contact.h, practical_slips)
  };

  // `default_mu`: the friction used without a terrain.
  ForceElementTire(std::string name, double unloaded_radius, double width, double default_mu,
                   tire_common::ContactMethod method = tire_common::ContactMethod::SinglePoint);

  // For a model whose parameters are read after the base is built: its
  // size (also the contact patch's), mass properties, the friction used
  // without a terrain, and the contact method (read_contact_method()).
  void set_properties(double unloaded_radius, double width, double mass, const Vec3& inertia, double default_mu,
                      tire_common::ContactMethod method);

  // Called only for a patch in contact; may throw (reported as an error
  // naming the tire).
  virtual Output evaluate(const tire_common::Patch& patch, double time) = 0;
  // Advances the model's states by h with the patch of the last
  // synchronize(); `patch.in_contact` is false when airborne (the model
  // should then relax its states).  Default: no states.
  virtual void integrate(const tire_common::Patch& patch, double h) {
    (void)patch, (void)h;
  }
  // The model's states (slips, tread deflections), as doubles; default none.
  virtual int num_model_states() const noexcept { return 0; }
  virtual void save_model_state(double* out) const noexcept { (void)out; }
  virtual void restore_model_state(const double* in) noexcept { (void)in; }

  double contact_radius_;
  double contact_width_;
  double default_mu_;
  tire_common::ContactMethod method_;
  double mass_ = 0;                  // kg
  Vec3 inertia_ = Vec3::Zero();      // kg m^2, principal, spin axis y
  double step_ = 1e-3;
  // The last step advance() was given, s: the vehicle step the force of
  // synchronize() is held over.
  double vehicle_step_ = 1e-3;
  // Opt-in: advance() integrates the states with the patch found after the
  // vehicle's step, not the one of synchronize().  The slip velocities then
  // lead the forces by a step (symplectic Euler between the wheel's spin and
  // the carcass spring); with the patch of synchronize() both lag (explicit
  // Euler), which pumps energy into the spin mode on a stiff carcass spring
  // (a longitudinal limit cycle on the vehicle at 2 ms steps, FialaTire and
  // TMsimpleTire).  Off by default.
  bool find_contact_after_step_ = false;

 private:
  // The wheel's centre and velocity: the body's, moved by the dual-wheel
  // offset along its spin axis (set_wheel_offset).
  BodyKinematics wheel_kinematics() const;

  System* system_ = nullptr;
  BodyId wheel_;
  double wheel_offset_ = 0;  // m along the wheel body's y axis (set_wheel_offset)
  const TerrainSubsystem* terrain_ = nullptr;
  tire_common::Patch patch_;
  Report report_;
};

// Reads "Contact Method" ("single point" or "four point"; Motive's key, not
// in Chrono's files) from a tire config, default single point.
tire_common::ContactMethod read_contact_method(const ConfigValue& config);

}  // namespace motive::plugins
