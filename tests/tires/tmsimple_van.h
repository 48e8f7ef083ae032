// The van's TMsimple file used by the TMsimple plugin tests: Chrono's
// full TMsimple data, a linear vertical spring, Motive's relaxation lengths.
#pragma once

namespace motive::test {

inline constexpr const char* kTMsimpleVan = R"({
  "Name": "Rig TMsimple", "Type": "Tire", "Template": "TMsimpleTire",
  "Design": {"Unloaded Radius [m]": 0.376, "Mass [kg]": 19.8, "Inertia [kg.m2]": [1.2369, 2.22357, 1.2369],
             "Width [m]": 0.185, "Rim Radius [m]": 0.1778},
  "Coefficient of Friction": 0.8, "Rolling Resistance Coefficient": 0.015,
  "X Relaxation Length [m]": 0.2, "Y Relaxation Length [m]": 0.6,
  "Parameters": {
    "Vertical": {"Nominal Vertical Force [N]": 2599.65, "Vertical Tire Stiffness [N/m]": 163954,
                 "Vertical Tire Damping [Ns/m]": 1801.74},
    "Longitudinal": {"Initial Slopes dFx/dsx [N]": [48550.5, 104900], "Maximum Fx Load [N]": [2912.91, 5573.65],
                     "Sliding Fx Load [N]": [2278.85, 4286.82]},
    "Lateral": {"Initial Slopes dFy/dsy [N]": [38957.8, 52255.6], "Maximum Fy Load [N]": [2621.49, 4679.53],
                "Sliding Fy Load [N]": [2182.17, 3992.13]}
  }
})";


}  // namespace motive::test
