#include "tire_estimate.h"

#include "config_problems.h"

#include <cmath>
#include <iterator>

namespace motive::plugins::tire_common {

namespace {

// Payload per load index, kg (ISO 4000-1 / ETRTO load index table): 45 kg at
// index 0, growing about 2.9 % per index, rounded as the standard prints it.
constexpr double kLoadIndexPayloadKg[] = {
    45,     46.2,   47.5,   48.7,   50,     51.5,   53,     54.5,   56,     58,      // 0
    60,     61.5,   63,     65,     67,     69,     71,     73,     75,     77.5,    // 10
    80,     82.5,   85,     87.5,   90,     92.5,   95,     97.5,   100,    103,     // 20
    106,    109,    112,    115,    118,    121,    125,    128,    132,    136,     // 30
    140,    145,    150,    155,    160,    165,    170,    175,    180,    185,     // 40
    190,    195,    200,    206,    212,    218,    224,    230,    236,    243,     // 50
    250,    257,    265,    272,    280,    290,    300,    307,    315,    325,     // 60
    335,    345,    355,    365,    375,    387,    400,    412,    425,    437,     // 70
    450,    462,    475,    487,    500,    515,    530,    545,    560,    580,     // 80
    600,    615,    630,    650,    670,    690,    710,    730,    750,    775,     // 90
    800,    825,    850,    875,    900,    925,    950,    975,    1000,   1030,    // 100
    1060,   1090,   1120,   1150,   1180,   1215,   1250,   1285,   1320,   1360,    // 110
    1400,   1450,   1500,   1550,   1600,   1650,   1700,   1750,   1800,   1850,    // 120
    1900,   1950,   2000,   2060,   2120,   2180,   2240,   2300,   2360,   2430,    // 130
    2500,   2575,   2650,   2725,   2800,   2900,   3000,   3075,   3150,   3250,    // 140
    3350,   3450,   3550,   3650,   3750,   3875,   4000,   4125,   4250,   4375,    // 150
    4500,   4625,   4750,   4875,   5000,   5150,   5300,   5450,   5600,   5800,    // 160
    6000,   6150,   6300,   6500,   6700,   6900,   7100,   7300,   7500,   7750,    // 170
    8000,   8250,   8500,   8750,   9000,   9250,   9500,   9750,   10000,  10300,   // 180
    10600,  10900,  11200,  11500,  11800,  12150,  12500,  12850,  13200,  13600,   // 190
    14000,  14500,  15000,  15500,  16000,  16500,  17000,  17500,  18000,  18500,   // 200
    19000,  19500,  20000,  20600,  21200,  21800,  22400,  23000,  23600,  24300,   // 210
    25000,  25750,  26500,  27250,  28000,  29000,  30000,  30750,  31500,  32500,   // 220
    33500,  34500,  35500,  36500,  37500,  38750,  40000,  41250,  42500,  43750,   // 230
    45000,  46250,  47500,  48750,  50000,  51500,  53000,  54500,  56000,  58000,   // 240
    60000,  61500,  63000,  65000,  67000,  69000,  71000,  73000,  75000,  77500,   // 250
    80000,  82500,  85000,  87500,  90000,  92500,  95000,  97500,  100000, 103000,  // 260
    106000, 109000, 112000, 115000, 118000, 121000, 125000, 128500, 132000, 136000,  // 270
};
static_assert(std::size(kLoadIndexPayloadKg) == 280);

}  // namespace

std::optional<double> load_index_capacity(int load_index) {
  if (load_index < 0 || load_index >= static_cast<int>(std::size(kLoadIndexPayloadKg))) return std::nullopt;
  return kLoadIndexPayloadKg[load_index] * 9.81;
}

double estimated_nominal_load(double max_load, double p_use, double p_design) {
  return 0.5 * max_load * std::pow(p_use / p_design, 0.8);
}

double estimated_radial_damping(double stiffness, double tire_mass, double damping_ratio) {
  return 2 * damping_ratio * std::sqrt(stiffness * tire_mass);
}

TireFamily read_tire_family(const ConfigValue& root, ConfigProblems& p) {
  const ConfigValue* type = root.find("Vehicle Type");
  if (!type) {
    p.missing(root, "Vehicle Type", "\"Truck\" or \"Passenger\" (needed to estimate the coefficients)");
  } else if (type->is_string() && (type->string() == "Truck" || type->string() == "Passenger")) {
    return type->string() == "Truck" ? TireFamily::Truck : TireFamily::Passenger;
  } else {
    p.add(type->where, "expected \"Truck\" or \"Passenger\", got " + type->describe());
  }
  return TireFamily::Truck;
}

std::optional<double> read_payload(const ConfigValue& root, std::string& source, ConfigProblems& p) {
  if (const ConfigValue* li = root.find("Load Index")) {
    const std::optional<double> load =
        li->is_number() && li->integral ? load_index_capacity(static_cast<int>(li->number)) : std::nullopt;
    if (!load) {
      p.add(li->where, "expected an integer load index in [0, 279], got " + li->describe());
      return std::nullopt;
    }
    source = "Load Index " + li->to_json();
    return load;
  }
  if (const auto cap = nonnegative_at(root, "Maximum Bearing Capacity [N]", false, true, "N", p)) {
    source = "Maximum Bearing Capacity [N]";
    return cap;
  }
  if (!root.find("Maximum Bearing Capacity [N]"))
    p.add(root.where, "expected \"Parameters\", a \"Load Index\" or a \"Maximum Bearing Capacity [N]\", "
                      "found none of them");
  return std::nullopt;
}

}  // namespace motive::plugins::tire_common
