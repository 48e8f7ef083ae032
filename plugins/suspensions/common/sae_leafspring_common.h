// What the SAELeafspringAxle and SAEToeBarLeafspringAxle templates share
// (Chrono::Vehicle's ChSAELeafspringAxle and ChSAEToeBarLeafspringAxle,
// release 9/10): the axle tube held by two leaf springs modelled after the
// SAE Spring Design Manual's "three-link" leaf (SAE HS-788, the kinematic
// model of a semi-elliptic spring: front leaf, clamp, rear leaf, shackle).
//
// Per side, with every body in the chassis' axes (R) and at the midpoint of
// its two hardpoints:
//   chassis -spherical(front hanger)- front leaf -revolute about -y(clamp A)-
//   clamp A -revolute about z(clamp A)- axle tube -revolute about z(clamp B)-
//   clamp B -revolute about -y(clamp B)- rear leaf -spherical(shackle)-
//   shackle -revolute about -y(rear hanger)- chassis.
// Each of the four revolutes has a rotational spring-damper: the two about
// -y carry the leaf's vertical rate, the two about z its lateral rate.  The
// tube has no guide joint: the leaves locate it.  An auxiliary spring and a
// shock per side act between chassis and tube (chrono_tsda.h).
//
// The rates (Chrono's SAELeafspringAxle::Create): with the front segment
// r_a = clamp A - front hanger and the rear one r_b = clamp B - shackle, and
// bias b = "Stiffness Bias",
//   k_A = K / (1 + b), k_B = b k_A          (K: "Vertical Stiffness", per side)
//   kr_A = k_A |r_a|^2, kr_B = k_B |r_b|^2  (N m/rad, a point force k at the
//                                            segment's end turned into a
//                                            torque about the clamp)
// and likewise the lateral rates from "Lateral Stiffness"; every rotational
// damper is 1 % of its rate (N m s/rad).  The vertical springs' preload is
// Chrono's: with F = "Vertical Preload Force", M = (0, 0, F/2) x r, the
// preload torque is M_y / kr (Chrono passes the angle a torque M_y would
// wind the spring by as the torque itself: a few hundredths of a N m for the
// UAZ files, so the leaves carry the static load by their deflection; its
// "replica" GenericWheeledSuspension file gives the same ±0.0468 N m).
// Chrono's code names that number a rest angle; "Hold Preload At Design"
// (Motive's opt-in) winds each vertical spring by |M_y| / k_rot the way that
// makes its leaf segment push the axle down by F/2 at design (the torque
// |M_y| about the clamp; the moment F/2 at the segment's end makes about its
// other end), so the wheel carries F at design.
#pragma once

#include <optional>
#include <string>

#include "leafspring_common.h"
#include "wishbone_common.h"

namespace motive::plugins::sae_leaf {

namespace param_tables {
using namespace motive::param;

inline constexpr motive_param kAuxSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Spring Coefficient", "N/m", "rate of the auxiliary spring (0: none; the leaves carry the axle)").at_least(0),
    number("Free Length", "m", "length at which the spring force is zero").greater_than(0),
    number("Preload", "N", "force pushing the ends apart").optional("0"),
    number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(),
    number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above").at_least(0).optional(),
};

inline constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kLeafBodyParams[] = {
    number("Mass", "kg", "mass of the part").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, chassis axes").greater_than(0),
};

inline constexpr motive_param kLeafspringParams[] = {
    vector3("Location Front Hanger", "m", "front leaf's spherical joint on the chassis, left side"),
    vector3("Location Clamp A", "m", "front end of the clamp on the axle: front leaf's revolute, left side"),
    vector3("Location Clamp B", "m", "rear end of the clamp on the axle: rear leaf's revolute, left side"),
    vector3("Location Shackle", "m", "rear leaf's spherical joint on the shackle, left side"),
    vector3("Location Rear Hanger", "m", "shackle's revolute on the chassis, left side"),
    number("Vertical Stiffness", "N/m", "the leaf's vertical rate at the axle, per side").greater_than(0),
    number("Stiffness Bias", "-", "rear segment's rate over the front one's").greater_than(0),
    number("Lateral Stiffness", "N/m", "the leaf's lateral rate at the axle, per side").at_least(0),
    number("Vertical Preload Force", "N",
           "F, per side; as Chrono: each leaf's vertical spring gets the preload torque M_y / k_rot (N m), "
           "M = (0, 0, F/2) x (clamp - hanger or shackle), k_rot its rate"),
    boolean("Hold Preload At Design",
            "Motive's opt-in: true winds the vertical springs so that each leaf segment pushes the axle away from "
            "the chassis by F/2 at design (the wheel carries F there); false (Chrono 9/10): Chrono's preload "
            "torque M_y / k_rot, a few hundredths of a N m")
        .optional("false"),
    object("Frontleaf", kLeafBodyParams, "front segment, front hanger to clamp A"),
    object("Rearleaf", kLeafBodyParams, "rear segment, clamp B to shackle"),
    object("Half Clamp", kLeafBodyParams, "each of the two clamp halves (A and B)"),
    object("Shackle", kLeafBodyParams, "the shackle, rear hanger to the rear leaf"),
    object("Shackle Bushing Data", wishbone::kBushingParams, "the shackle's revolute becomes a bushing").optional(),
    object("Clamp Bushing Data", wishbone::kBushingParams, "the clamp halves' revolutes become bushings").optional(),
    object("Leafspring Bushing Data", wishbone::kBushingParams,
           "the leaves' revolutes on the clamp become bushings (Chrono 9/10 reads this key into the shackle's "
           "bushing; here it means what it says)")
        .optional(),
};
}  // namespace param_tables

struct LeafChainParams {
  // left side, in R
  Vec3 front_hanger = Vec3::Zero(), clamp_a = Vec3::Zero(), clamp_b = Vec3::Zero(), shackle = Vec3::Zero(),
       rear_hanger = Vec3::Zero();
  axle::DiagBody front_leaf, rear_leaf, half_clamp, shackle_body;
  std::optional<wishbone::BushingParams> shackle_bushing, clamp_bushing, leaf_bushing;
  // the four rotational spring-dampers, derived once (see the header comment)
  double k_vert_a = 0, k_vert_b = 0;              // N m/rad
  double k_lat_a = 0, k_lat_b = 0;                // N m/rad
  double preload_a = 0, preload_b = 0;            // N m, Chrono's
  double rest_angle_a = 0, rest_angle_b = 0;      // rad, 0 unless "Hold Preload At Design"
  static constexpr double kDampingFactor = 0.01;  // s: damping over rate
};

// The axle side (camber, toe, spindle, tube, "Auxiliary Spring" as the
// spring, shock, axle) and the leaf chain.
struct Params {
  leafspring::LeafParams axle;
  LeafChainParams leaf;
};

// Reads everything but the toe-bar pieces; throws ConfigError naming the key
// for a segment of no length, a right-side point or a rate out of range.
Params read(const ConfigValue& config);

// The tube at its centre in R's axes (no guide: the leaves hold it).
BodyId add_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, const Params& p,
                BuildSummary& summary);

// One side's leaf chain between chassis and tube (the header's bodies,
// joints and rotational springs), plus the side's auxiliary spring and shock.
void build_side(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis, BodyId tube,
                const Params& p, Side s, BuildSummary& summary);

}  // namespace motive::plugins::sae_leaf
