// The contact of a sprocket gear with one body's track pins: a kernel force
// element over the gear body and the pins' body (a shoe, or a double-pin
// shoe's connector), so that it enters the implicit integrator with its
// stiffness and damping.
//
// What it computes, as Chrono::Vehicle's sprocket collision callbacks do
// (ChSprocketSinglePin / ChSprocketDoublePin .cpp, release 9/10):
//   - each pin's axis cuts the two gear plates, the planes y_G = +-s/2 of
//     the gear frame G (s = "Gear Separation"); a pin engages each plate
//     its ends come within s/2 of (a single pin spanning the shoe meets
//     both, as Chrono's ChSprocketSinglePin; a double-pin connector's end
//     at one side meets that side's plate, as ChSprocketDoublePin tests
//     each connector end once; a pin of half length 0 meets both); in
//     each plane the pin is a circle of its radius, tested against the 2-D
//     tooth profile
//     (sprocket_profile.h), which gives every touching point with its
//     normal and depth;
//   - each touching point carries Chrono's smooth (SMC) contact force, with
//     the kernel's force laws (motive/kernel/contact_force.h): a normal
//     force f_n = k_n(delta) delta + g_n delta_dot (Hertz by default, the
//     system's ContactSettings), and the pair's tangential law: Chrono's
//     SMC one-step law (FrictionLaw::SmcOneStep, which the tracked
//     vehicles' materials ask for: Chrono's sprocket callbacks add these
//     contacts to its SMC container, so ChDefaultContactForceTorqueSMC
//     computes them like every other contact) over the vehicle's step, else
//     Coulomb friction regularized by the settings' slip speed; the pair's
//     material combines the sprocket's and the shoe's "Contact Material"
//     (E*, min friction, min restitution).
//     Chrono gives these custom contacts its default effective radius of
//     curvature, 0.1 m (ChCollisionInfo::GetDefaultEffectiveCurvatureRadius),
//     and the effective mass m_gear m_shoe / (m_gear + m_shoe);
//   - a band's teeth (SprocketBand) meet the notches as Chrono's
//     ChSprocketBand tests them, in the gear's mid-plane: each tooth flank
//     arc against the nearest notch's flank arc on its side, the tooth's
//     tip against the rim (band_tooth_contact.h);
//   - the lateral stop against detracking: when the shoe's guide point
//     (SprocketEngagement::guide_*) lies within the gear's outer radius and
//     more than the "Lateral Backlash" b off the gear's mid-plane, a contact
//     along y_G of depth |y_G| - b pushes it back, with Chrono's material
//     for it (friction 0, restitution 0.1, Young's modulus 1e7 Pa, Poisson
//     0.3 on both sides).
// The force acts on both bodies at the midpoint of the two surfaces (so
// momentum is conserved); its Jacobian blocks are k_n J^T n n^T J and
// g_n J^T n n^T J + J^T D_t J over the relative velocity of that point,
// J = [-J_gear, J_pin].
#pragma once

#include "band_tooth_contact.h"
#include "sprocket_profile.h"

#include "motive/kernel/contact_force.h"
#include "motive/kernel/element.h"
#include "motive/plugin_api/subsystem.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace motive::plugins::tracks {

struct SprocketContactSpec {
  std::string name;
  BodyId gear;
  BodyId body;                  // the pins' body
  std::vector<TrackPin> pins;   // all on `body` (their own body index is not read)
  // Band teeth on `body` (a band sprocket), one per distinct outline,
  // tested against band_gear's notches in the gear's mid-plane
  // (band_tooth_contact.h).
  std::vector<BandTooth2D> band_teeth;
  BandGear2D band_gear;
  std::shared_ptr<const GearProfile> profile;
  bool full_profile = false;    // also the tooth tops and corners (Motive's opt-in)
  double separation = 0;        // m, between the two gear plates
  detail::PairMaterial material;
  ContactSettings settings;
  double effective_radius = 0.1;  // m, Hertz R*
  double effective_mass = 1;      // kg, m*
  // s, the step over which the SMC one-step law takes its tangential
  // displacement |v_t| h (the sprocket's advance(h) writes it: 0 in the
  // first step, where only the law's damping acts; null: always 0)
  std::shared_ptr<const double> step;
  // lateral stop (off when lateral is false)
  bool lateral = false;
  Vec3 guide_point_B = Vec3::Zero();  // on `body`
  double backlash = 0;                // m
  double outer_radius = 0;            // m, the gear's: no lateral contact beyond it
  detail::PairMaterial lateral_material;
};

// Chrono's material of the lateral (detracking) contact, on both sides.
ContactMaterial lateral_stop_material();

// One touching point as of an evaluation, for reports and tests.
struct SprocketContactPoint {
  Vec3 point_W = Vec3::Zero();
  Vec3 normal_W = Vec3::UnitZ();  // on the pins' body, out of the gear
  double depth = 0;
  Vec3 force_W = Vec3::Zero();    // on the pins' body
  bool lateral = false;
};

class SprocketContact final : public ForceElement {
 public:
  explicit SprocketContact(SprocketContactSpec spec);

  const char* kind() const override { return "SprocketContact"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool has_jacobian() const override { return true; }
  // evaluate() zeroes its blocks itself, and only when the last evaluation
  // into the same blocks touched them: a track's shoes are out of a gear's
  // reach most of the time, and zeroing every shoe's 12 x 12 blocks at each
  // evaluation cost more than the contacts themselves
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView& kin, ForceOutput& out) const override;
  double potential_energy(const KinematicsView& kin) const override;

  // The touching points at this state (no force output).
  std::vector<SprocketContactPoint> points(const KinematicsView& kin) const;

 private:
  SprocketContactSpec spec_;
  std::array<NodeRef, 2> nodes_;
  // the blocks of the last evaluation, when it left them all zero (nulls:
  // it wrote a contact, or none yet); a cache of what is in the caller's
  // blocks, not state: it holds as long as only this element writes them,
  // as the kernel's element blocks are
  mutable std::array<const double*, 3> zero_blocks_{};

  // Adds every contact's force (and blocks, when out is given) at `kin`;
  // returns the stored elastic energy; `wrote` (when given) tells whether
  // it added to out.
  double accumulate(const KinematicsView& kin, ForceOutput* out, std::vector<SprocketContactPoint>* points,
                    bool* wrote = nullptr) const;
};

}  // namespace motive::plugins::tracks
