// The pneumatic trail of TMeasy (Rill, "Road Vehicle Dynamics", 2011,
// sec. 3.3.3), shared by TMeasyTire (from its file's data) and TMsimpleTire
// (estimated): n/L = n0/L at zero lateral slip, falling to a sign change at
// sy0 and to zero from syE on, smooth in between; Mz = -n Fy.
#pragma once

namespace motive::plugins::tire_common {

// The trail's parameters at one load.
struct Trail {
  double n0_L = 0;  // trail at zero slip over the contact length, -
  double sy0 = 0;   // lateral slip where the trail changes sign
  double syE = 0;   // lateral slip from which the trail is zero, > sy0
};

// n/L at lateral slip sy (either sign); the zero-slip trail when the
// parameters give no curve (sy0 <= 0 or syE <= sy0).
double trail_over_length(const Trail& t, double sy);

}  // namespace motive::plugins::tire_common
