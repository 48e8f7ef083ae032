// A spring-damper with the force laws Chrono's ReadTSDAFunctorJSON builds
// for the axle files (Chrono ChUtilsJSON / utils/ChForceFunctors, release
// 9/10), where they differ from the kernel's spring-damper:
//   - the stops are Chrono's: both "Minimum Length" and "Maximum Length"
//     given (one alone is ignored, as Chrono does), each a force table from
//     an ADAMS/Car example over the overshoot (0..60 mm, 200 N/mm up to
//     10 mm, then 2.5, 4.5, 7.5, 12.5 and 125 kN at 20..60 mm), held at its
//     last value beyond; bump below the minimum pushes apart, rebound above
//     the maximum pulls together, and both act at once when the file's
//     minimum exceeds its maximum (Chrono's leaf-spring files: they then
//     cancel within 60 mm of both and form hard stops outside);
//   - "Spring Curve Data" and "Damping Curve Data" (Chrono's
//     NonlinearSpringForce / NonlinearDamperForce), with the same stops;
//   - "Degressivity Compression" and "Degressivity Expansion" (both given)
//     make the damper degressive: force c v / (1 + d_e v) in extension,
//     c v / (1 - d_c v) in compression.
// Force (tension positive, pulling the ends together):
//   T = k (l - l0) - preload - stops(l) + damper(v).
// The iteration matrix gets the axial terms J^T (dT/dl) J and J^T (dT/dv) J
// (positive parts), as the kernel's spring-damper.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins::axle {

struct ChronoTsdaParams {
  Vec3 p_chassis_R = Vec3::Zero(), p_other_R = Vec3::Zero();        // left side, m
  double free_length = 0;                                           // m ("Free Length"; 0 for a damper)
  double stiffness = 0;                                             // N/m
  double preload = 0;                                               // N, pushes apart
  std::optional<double> min_length, max_length;                     // m, both or neither
  double damping = 0;                                               // N s/m
  double degressivity_compression = 0, degressivity_expansion = 0;  // s/m
  // Chrono's nonlinear laws, when the file gives them: "Spring Curve Data"
  // (tension N vs extension m from the free length) replaces the rate,
  // "Damping Curve Data" (tension N vs extension rate m/s) the damper; both
  // piecewise linear, held at the end values beyond the table
  // (ChFunctionInterp without extrapolation).
  std::vector<std::pair<double, double>> spring_curve, damping_curve;
};

// Reads a "Spring" or "Shock" object: "Location Chassis", `other_key`, and
// the law's keys; throws ConfigError naming the key when the law is missing
// or out of range.
ChronoTsdaParams read_chrono_tsda(const ConfigValue& node, const std::string& other_key, bool needs_spring,
                                  bool needs_damper);

// Tension (N) at length l (m) and rate v (m/s), and its derivatives.
struct TsdaLaw {
  double tension = 0, dT_dl = 0, dT_dv = 0;
};
TsdaLaw evaluate(const ChronoTsdaParams& t, double l, double v);
// Chrono's stop table at overshoot x >= 0 (m), N, and its slope.
double stop_force(double x, double* slope = nullptr);

// Between body a's point and body c's point, given in world coordinates at
// assembly.
std::unique_ptr<ForceElement> make_chrono_tsda(const System& system, const std::string& name, BodyId a,
                                               const Vec3& point_A_W, BodyId c, const Vec3& point_C_W,
                                               const ChronoTsdaParams& t);

}  // namespace motive::plugins::axle
