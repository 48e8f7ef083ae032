// Parameters of the SCM (Soil Contact Model) deformable terrain, read from
// Chrono's SCM JSON as it is (e.g. chrono-vehicle-data/cosim/terrain/scm_soft.json):
//
//   "Patch dimensions": { "Length": 4, "Width": 1 },      // m, along world x and y
//   "Grid spacing": 0.1,                                 // m, between soil nodes
//   "Soil parameters": {
//       "Bekker Kphi": 2e6,               // Pa/m^n, frictional modulus k_phi
//       "Bekker Kc": 0,                   // Pa/m^(n-1), cohesive modulus k_c
//       "Bekker n exponent": 1.1,         // -, sinkage exponent n
//       "Mohr cohesive limit": 0,         // Pa, cohesion c
//       "Mohr friction limit": 30,        // deg, internal friction angle phi
//       "Janosi shear coefficient": 0.01, // m, shear deformation modulus K
//       "Elastic stiffness": 4e7,         // Pa/m, before plastic yield and on unloading
//       "Damping": 3e4 },                 // Pa s/m, on the sinkage speed
//   "Simulation settings": { ... }        // Chrono's co-simulation proxies; not used
//
// Motive's additions, all optional:
//   "Location": [x, y, z]     centre of the undisturbed soil surface, world, m (default 0)
//   "Threads": 2              threads of the soil's team (0: all cores, or `motive run --threads N`);
//                             the environment variable MOTIVE_SCM_THREADS overrides it
//   "Bulldozing": { "Erosion Angle (deg)": 40, "Flow Factor": 1, "Erosion Iterations": 3 }
//                             soil pushed out of the ruts to their rim, then slopes steeper
//                             than the erosion angle slide down (absent: no bulldozing)
//   "Output": { "Prefix": "out/hmmwv_scm", "Largest Image Side": 2048,
//               "Sinkage File": "out/sinkage.csv", "Sinkage Image": "out/sinkage.pgm" }
//                             written when the terrain is destroyed at the end of a
//                             run (paths relative to the working folder); Prefix names
//                             the grid CSV and the PNG/SVG images of scm_output.h
//                             (<prefix>_sinkage.csv, _sinkage.png, _height.png,
//                             _pressure.png, _footprint.png and the .svg overviews)
#pragma once

#include "motive/plugin_api/config.h"
#include "motive/plugin_api/manifest.h"

#include <span>
#include <string>

namespace motive::plugins::scm {

struct Params {
  std::string name = "scm_terrain";
  Vec3 center_W = Vec3::Zero();  // centre of the undisturbed surface, m
  double length = 0;             // m, along x
  double width = 0;              // m, along y
  double spacing = 0;            // m
  double bekker_kphi = 0;        // Pa/m^n
  double bekker_kc = 0;          // Pa/m^(n-1)
  double bekker_n = 1;           // -
  double cohesion = 0;           // Pa
  double friction_angle = 0;     // rad
  double janosi_k = 0;           // m
  double elastic_stiffness = 0;  // Pa/m
  double damping = 0;            // Pa s/m
  int threads = 0;               // 0: all cores (TBB's limit, which --threads sets)
  bool bulldozing = false;
  double erosion_angle = 0.7;    // rad, steepest slope of the rut's rim
  double flow_factor = 1;        // -, share of the displaced volume moved to the rim
  int erosion_iterations = 3;    // smoothing passes a step
  std::string sinkage_file;      // CSV grid of the touched nodes, "" for none
  std::string sinkage_image;     // PGM image of the sinkage, "" for none
  std::string output_prefix;     // the grid CSV and the images of scm_output.h, "" for none
  int image_max_side = 2048;     // pixels; larger footprints get k x k nodes a pixel
};

std::span<const motive_param> parameter_description();

// Reads and checks every key; throws ConfigError naming the file and the JSON
// pointer of each bad value (all of them together).
Params read_params(const ConfigValue& config);

}  // namespace motive::plugins::scm
