// What TranslationalDamperSuspension and RotationalDamperSuspension share
// (Chrono::Vehicle ChTranslationalDamperSuspension,
// ChRotationalDamperSuspension and their JSON readers, release 9/10): in the
// suspension's frame R (the station's "Location", the chassis axes; the road
// wheel's centre at R's origin)
//   - the arm, a body of "Suspension Arm" "Mass" and "Inertia" at its "COM",
//     axes x along "Location Chassis" -> "Location Wheel", y as y_R's part
//     normal to x, z = x cross y (Chrono's arm frame), on a revolute about
//     y_R to the chassis at "Location Chassis";
//   - the torsion spring on that axis, on the arm
//       T = Preload - k (angle - "Free Angle") [- c d(angle)/dt],
//     angle the arm's turn about +y_R from assembly ("Spring Constant" k or
//     "Curve Data" [[rad, N m]]);
//   - the road wheel from "Road Wheel Input File", turning on the arm at R's
//     origin.
#pragma once

#include "track_wheel_common.h"

#include "motive/plugin_api/plugin_api.h"

#include <string>
#include <utility>
#include <vector>

namespace motive::plugins::tracks {

inline constexpr motive_param kRoadWheelArmParams[] = {
    param::number("Mass", "kg", "arm mass").greater_than(0),
    param::vector3("COM", "m", "arm centre of mass, suspension frame"),
    param::vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x: pivot to wheel)")
        .greater_than(0),
    param::vector3("Location Chassis", "m", "pivot on the chassis (axis along y), suspension frame"),
    param::vector3("Location Wheel", "m", "where the arm carries the wheel, suspension frame (sets the arm's x axis)"),
    param::number("Radius", "m", "for display only").optional(),
};

struct RoadWheelArmParams {
  double arm_mass = 1;              // kg
  Vec3 arm_com_R = Vec3::Zero();    // m
  Vec3 arm_inertia = Vec3::Ones();  // kg m^2, arm axes
  Vec3 pivot_R = Vec3::Zero();      // m, "Location Chassis"
  Vec3 arm_wheel_R = Vec3::Zero();  // m, "Location Wheel"
  double free_angle = 0;            // rad
  double spring_k = 0;              // N m/rad
  std::vector<std::pair<double, double>> spring_curve;  // rad -> N m
  double spring_c = 0;              // N m s/rad, the spring's own damping (TranslationalDamperSuspension)
  double preload = 0;               // N m
};

// [[x, y], ...] of node[key] with at least two points, x increasing.
std::vector<std::pair<double, double>> read_curve(const ConfigValue& node, const std::string& key,
                                                  const std::string& context);

// "Suspension Arm" and "Torsional Spring" (its "Damping Coefficient" too
// when `spring_damping`).
RoadWheelArmParams read_road_wheel_arm(const ConfigValue& config, bool spring_damping, const std::string& context);

// The arm, its pivot and the spring, built; the spring is element `spring`.
struct RoadWheelArm {
  BodyId chassis{-1}, arm{-1};
  ForceId spring{-1};
  Frame pivot;                     // at the pivot, z = y_R, at assembly
  Mat3 U_A = Mat3::Identity();     // the pivot frame in the chassis' body axes
  Mat3 U_C = Mat3::Identity();     // ... in the arm's
  double wheel_up_sign = 1;        // +1 when a turn about +y lifts the wheel

  // the arm's turn about +y_R from assembly, rad
  double angle(const System& system) const;
  // the torque of element f on the arm about the pivot axis, N m
  double torque_on_arm(const System& system, ForceId f) const;
};
RoadWheelArm build_road_wheel_arm(const BuildContext& ctx, const std::string& name, const RoadWheelArmParams& p,
                                  const std::string& context, BuildSummary& summary);

}  // namespace motive::plugins::tracks
