// What the LeafspringAxle and ToeBarLeafspringAxle templates share
// (Chrono's ChLeafspringAxle and ChToeBarLeafspringAxle build these alike):
// their parameter pieces, and the axle tube on its guide with a spring and
// a shock per side, the laws Chrono's (chrono_tsda.h).
#pragma once

#include <string>

#include "axle_common.h"
#include "chrono_tsda.h"

namespace motive::plugins::leafspring {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kSpindleParams[] = {
    number("Mass", "kg", "mass of the spindle").greater_than(0),
    vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    number("Width", "m", "for display only").optional(),
};

inline constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored); the guide joint's centre"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Spring Coefficient", "N/m", "the leaves' rate along the spring").at_least(0),
    number("Free Length", "m", "length at which the spring force is zero").greater_than(0),
    number("Preload", "N", "force pushing the ends apart").optional("0"),
    number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(),
    number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above").at_least(0).optional(),
};

inline constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Damping Coefficient", "N s/m", "damping at low speed").at_least(0),
    number("Degressivity Compression", "s/m", "with Degressivity Expansion: force c v / (1 - d v) compressing")
        .at_least(0)
        .optional("0"),
    number("Degressivity Expansion", "s/m", "with Degressivity Compression: force c v / (1 + d v) extending")
        .at_least(0)
        .optional("0"),
};

inline constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

}  // namespace param_tables

struct LeafParams {
  double camber_rad = 0, toe_rad = 0;
  axle::SpindleParams spindle;
  axle::DiagBody tube;
  Vec3 tube_com_R = Vec3::Zero();
  axle::ChronoTsdaParams spring, shock;
  double axle_inertia = 0;  // kg m^2
};

// Camber, toe, "Spindle", "Axle Tube", "Spring", "Shock", "Axle".
LeafParams read_leaf(const ConfigValue& config);

// The tube at its centre (axes of R), guided on `chassis` to roll about R's
// x and move along R's z (Chrono's revolute-prismatic joint, the chassis
// turned a quarter about y).
BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const LeafParams& p, BuildSummary& summary);

// The side's spring and shock, chassis to tube; the spring's chassis end on
// spring_body instead when given (index >= 0): a subchassis's beam, where
// Chrono's leaf-spring, De Dion and push-pipe axles put it.
void add_spring_and_shock(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                          BodyId tube, const LeafParams& p, Side s, BuildSummary& summary,
                          BodyId spring_body = BodyId{-1});

}  // namespace motive::plugins::leafspring
