// What TranslationalIdler and DistanceIdler share (Chrono::Vehicle ChIdler,
// ChTranslationalIdler, ChDistanceIdler and their JSON readers, release
// 9/10): the "Carrier" object, the idler wheel created from "Idler Wheel
// Input File" through the config tree, and the carrier body, in the idler's
// frame R (the track assembly's idler "Location", the chassis axes; Chrono
// puts the idler wheel's centre at R's origin, "Location Wheel" only draws
// the carrier).
#pragma once

#include "track_wheel_common.h"

#include "motive/plugin_api/plugin_api.h"

#include <memory>
#include <string>

namespace motive::plugins::tracks {

struct CarrierParams {
  double mass = 1;                  // kg
  Vec3 com_R = Vec3::Zero();        // m
  Vec3 inertia = Vec3::Ones();      // kg m^2, principal, R's axes
  Vec3 wheel_R = Vec3::Zero();      // m, "Location Wheel" (display only in Chrono)
  Vec3 chassis_R = Vec3::Zero();    // m, "Location Chassis": the joint to the chassis
  double pitch_angle = 0;           // rad, "Pitch Angle"
};

// The "Carrier" object's keys, for a template's description.
inline constexpr motive_param kCarrierParams[] = {
    param::number("Mass", "kg", "carrier mass").greater_than(0),
    param::vector3("COM", "m", "carrier centre of mass, idler frame"),
    param::vector3("Inertia", "kg m^2", "principal moments about the centre, idler frame axes").greater_than(0),
    param::vector3("Location Wheel", "m", "where the carrier holds the wheel (display only; the wheel sits at the "
                                          "idler frame's origin, as in Chrono)"),
    param::vector3("Location Chassis", "m", "the carrier's joint to the chassis, idler frame"),
    param::number("Visualization Radius", "m", "for display only").optional(),
    param::number("Pitch Angle", "rad", "TranslationalIdler: the slide's pitch from x_R about y_R (read, unused by "
                                        "DistanceIdler)").optional("0"),
};

CarrierParams read_carrier(const ConfigValue& carrier);


// The idler's wheel is create_owned_wheel(config, "Idler Wheel Input File",
// ...) and build_owned_wheel(..., carrier, ...) (track_wheel_common.h).

// Adds the carrier body (at its COM, R's axes).
BodyId add_carrier(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, const CarrierParams& p);

// The force of a two-point element on its second body projected on the
// line from its first point to its second: positive pushing the ends apart
// (Chrono ChLinkTSDA::GetForce's sign).
double line_force(const System& system, ForceId f, BodyId a, const Vec3& a_B, BodyId c, const Vec3& c_B);

std::string format_vec3(const Vec3& v);

}  // namespace motive::plugins::tracks
