// What the three sprocket templates (SprocketSinglePin, SprocketDoublePin,
// SprocketBand) share: the keys common to Chrono's sprocket files, the gear
// body on its revolute joint, the axle shaft, and the contact elements that
// engage() builds between the gear's tooth profile and the shoes.
//
// engage() first turns the tooth profile so that the wrapped pins sit in
// the gaps (align_profile), then builds one contact element per body that
// carries pins, teeth or the guide.
//
// Topology (Chrono::Vehicle ChSprocket::Initialize, release 9/10): the gear
// body at the sprocket's location, axes of the chassis (attach_to), turning
// about its y axis on a revolute joint to the chassis; the axle shaft
// ("Axle Inertia") turns with the gear about minus y against the ground
// (Chrono's ChShaftBodyRotation with direction (0, -1, 0)), the axle sign of
// the wheeled axles (subsystem.h): a positive driveline torque drives the
// vehicle forward.
#pragma once

#include "contact_material.h"
#include "sprocket_contact.h"
#include "sprocket_profile.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <memory>
#include <string>
#include <vector>

namespace motive::plugins::tracks {

// The keys every sprocket file has besides "Profile" (one list, spliced
// into each template's description).
#define MOTIVE_SPROCKET_COMMON_PARAMS                                                                               \
  param::integer("Number Teeth", "teeth of the gear").at_least(1),                                                  \
      param::number("Gear Mass", "kg", "mass of the gear body").greater_than(0),                                   \
      param::vector3("Gear Inertia", "kg m^2", "principal moments of inertia of the gear, y the spin axis"),       \
      param::number("Axle Inertia", "kg m^2", "inertia of the axle shaft the driveline drives").greater_than(0),   \
      param::number("Gear Separation", "m", "distance between the two gear plates (their profiles)").at_least(0),  \
      param::number("Lateral Backlash", "m", "free play of the shoes' guide off the gear's mid-plane before the "   \
                    "plates stop it").at_least(0),                                                                 \
      param::object("Contact Material", ::motive::plugins::tracks::kContactMaterialParams,                          \
                    "the gear's material against the shoes"),                                                      \
      param::boolean("Lateral Contact", "the plates stop the shoes' guide sideways (Chrono's default; "             \
                     "ChSprocket::DisableLateralContact turns it off)").optional("true"),                          \
      param::boolean("Full Profile Contact", "Motive's opt-in: the pins also touch the tooth tops and corners that " \
                     "Chrono's test leaves out (a pin riding over a tooth is stopped, not passed through)")        \
          .optional("false"),                                                                                       \
      param::number("Tangential Displacement Time", "s",                                                          \
                    "Motive's opt-in: the time T over which the pin-gear contacts' SMC one-step friction takes "  \
                    "its tangential displacement |v_t| T; Chrono takes the step, so that its friction, and the "   \
                    "vehicle's speed, change with the step; a fixed T is one model at every step")               \
          .greater_than(0)                                                                                          \
          .optional("the vehicle's step"),                                                                          \
      param::any("Visualization", "for display: its \"Mesh\" (Chrono's vehicle data folder, the gear's frame) "    \
                 "is drawn when the file exists, else the gear plates of the \"Profile\", 0.03 m thick at "     \
                 "+-Gear Separation/2").optional()

struct SprocketParams {
  int num_teeth = 0;
  double gear_mass = 0;                  // kg
  Vec3 gear_inertia = Vec3::Zero();      // kg m^2, principal, gear axes (y the spin axis)
  double axle_inertia = 0;               // kg m^2
  double separation = 0;                 // m, between the two gear plates
  double lateral_backlash = 0;           // m, the guide's free play off the mid-plane
  double assembly_radius = 0;            // m, where the wrapped shoes' pins sit
  double addendum_radius = 0;            // m
  ContactMaterial material;              // the gear's "Contact Material"
  bool lateral_contact = true;           // Chrono's default (ChSprocket::DisableLateralContact turns it off)
  bool full_profile = false;             // Motive's opt-in: tooth tops and corners too
  double tangential_time = 0;            // s, Motive's opt-in fixed SMC displacement time; 0: the step
  bool has_mesh = false;                 // "Visualization" names a "Mesh"
  VisualMesh mesh;                       // that mesh (body and pose set once built)
};

// Reads the common keys of `config` (all but "Profile"), the mesh resolved
// on `data_path`; throws ConfigError naming the key, followed by `context`
// (empty in a template's constructor: the registry adds the template's
// label itself).
SprocketParams read_sprocket_params(const ConfigValue& config, const std::string& context,
                                    const std::vector<std::string>& data_path = {});

// Builds the profile with `make`, turning a ProfileError into a ConfigError
// at the key it names (under "Profile", or "Number Teeth").
template <class Make>
std::shared_ptr<const GearProfile> build_profile(const ConfigValue& config, const std::string& context, Make&& make) {
  try {
    return std::make_shared<const GearProfile>(make());
  } catch (const ProfileError& e) {
    const ConfigValue* at = &config;
    std::string key = e.key();
    for (std::size_t slash; (slash = key.find('/')) != std::string::npos;) {
      if (const ConfigValue* next = at->find(key.substr(0, slash))) at = next;
      key = key.substr(slash + 1);
    }
    if (const ConfigValue* leaf = at->find(key)) at = leaf;
    throw ConfigError(at->where, e.what() + context);
  }
}

class SprocketBase : public SprocketSubsystem, public VisualShapesPort {
 public:
  SprocketBase(std::string name, SprocketParams params, std::shared_ptr<const GearProfile> profile,
               std::string context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  // the vehicle's step, which the contacts' SMC one-step tangential law
  // takes as its displacement time (Chrono's ChSystem::GetStep), unless the
  // file fixes that time ("Tangential Displacement Time")
  Status advance(double step) noexcept override {
    if (!(params_.tangential_time > 0)) *law_time_ = step;
    return {};
  }
  // that time is state: a run restarted from a checkpoint takes its first
  // step with the law of the step before, as the uninterrupted run does
  int num_states() const noexcept override { return 1; }
  void save_state(double* out) const noexcept override { out[0] = *law_time_; }
  void restore_state(const double* in) noexcept override { *law_time_ = in[0]; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId gear() const noexcept override { return gear_; }
  ShaftId axle() const noexcept override { return axle_; }
  int num_teeth() const noexcept override { return params_.num_teeth; }
  double assembly_radius() const noexcept override { return params_.assembly_radius; }
  Status engage(const std::vector<SprocketEngagement>& shoes, System& system) noexcept override;
  double contact_torque() const noexcept override;
  // The file's "Visualization" mesh, and the gear plates of the profile
  // (sprocket_visual.h) unless that mesh's file exists; both turned with
  // the profile's alignment.  Empty before initialize().
  std::vector<VisualMesh> visual_meshes() const override;

  const GearProfile& profile() const { return *profile_; }
  const SprocketParams& params() const { return params_; }
  // The contact elements engage() built, in the order of the shoes.
  const std::vector<ForceId>& contacts() const { return contacts_; }
  // How far engage() turned the profile (rad, about -y_G: counter-clockwise
  // in the gear's (x, z)) so that the wrapped pins sit in the gaps.
  double alignment() const { return alignment_; }

 protected:
  SprocketParams params_;
  std::shared_ptr<const GearProfile> profile_;
  std::string context_;
  System* system_ = nullptr;  // outlives the sprocket (plugin_api.h)
  BodyId gear_{-1};
  ShaftId axle_{-1};
  BuildSummary summary_;
  std::vector<ForceId> contacts_;
  // s, the time every contact's SMC law reads: the file's fixed time, else
  // the last advance's step (0 before the first)
  std::shared_ptr<double> law_time_;
  double alignment_ = 0;

  // Turns the profile so that the pins (or band teeth) near the gear sit,
  // on average, at the centres of its gaps: the gear's angle at assembly,
  // which Chrono's track assembly gets by starting its wrap in a gap and
  // Motive's wrap does not fix (the corpus gears' inertias are
  // axisymmetric about y, so turning the profile is turning the gear).
  void align_profile(const std::vector<SprocketEngagement>& shoes, const System& system);
};

}  // namespace motive::plugins::tracks
