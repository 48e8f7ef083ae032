// The run's scene as the replay (replay_html.h) and POV-Ray (povray_writer.h)
// writers draw it: the bodies with their shapes and the terrain, derived from
// what the kernel and the plugin API already know, so every template shows
// without describing its visuals:
//  - a body's contact shapes (contact.h: spheres, boxes, cylinders, capsules,
//    hulls and meshes) as they are;
//  - a spindle carrying a tire: a cylinder of the tire's unloaded radius and
//    width about the spindle's y axis (TireSubsystem);
//  - a template's visualization meshes (VisualShapesPort: a chassis's,
//    a wheel's, a sprocket's "Visualization" mesh) whose files exist
//    (scene_meshes.h), the meshes a template builds (a sprocket's gear
//    plates from its tooth profile) and the cylinders it names (a track
//    shoe's pins), beside the body's contact shapes and tire;
//  - any other free body: its inertia-equivalent box, the box of the body's
//    mass with the same principal moments (a slender link becomes a thin
//    bar along its axis, a chassis a box of its size);
//  - the terrain: the ground's contact shapes, and the terrain's height()
//    sampled on a grid over the driven region (rigid patches, meshes,
//    height maps and the SCM soil alike), re-sampled while the run goes so a
//    soil's deformation shows (SceneRecorder).
// Frames: W world (ISO 8855: x forward, y left, z up), B body, S shape.
#pragma once

#include "run_assembly.h"

#include <array>
#include <string>
#include <vector>

namespace motive::cli {

enum class VisualKind { Box, Cylinder, Sphere, Capsule, Mesh };

// What a shape shows; the viewers colour by it.
enum class VisualRole { Chassis, Part, Tire, Track, Contact };

struct VisualShape {
  VisualKind kind = VisualKind::Box;
  VisualRole role = VisualRole::Part;
  Vec3 p_BS = Vec3::Zero();
  Mat3 R_BS = Mat3::Identity();
  Vec3 half_extents = Vec3::Zero();  // box, m
  double radius = 0;                 // cylinder, sphere, capsule, m
  double half_length = 0;            // cylinder, capsule: along z_S, m
  std::vector<Vec3> vertices_S;      // mesh (a hull is drawn as its points' triangulation when given)
  std::vector<std::array<int, 3>> triangles;
};

struct SceneBody {
  BodyId body;
  std::string name;
  std::vector<VisualShape> shapes;
};

// Terrain heights on a regular grid: heights[iy * nx + ix] at
// (x0 + ix dx, y0 + iy dy); NaN where the terrain is not defined.
struct HeightGrid {
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  int nx = 0, ny = 0;
  std::vector<float> heights;
};

struct Scene {
  std::vector<SceneBody> bodies;          // the moving ones, in system order
  std::vector<VisualShape> ground_shapes; // static shapes on fixed bodies, in W
  HeightGrid terrain;                     // sampled at the start
  std::vector<Vec3> path_W;               // the driver's path, if any
  std::vector<std::string> warnings;      // meshes skipped (missing files) or decimated
};

// Options of the extraction: the terrain grid's spacing (m) and the margin
// (m) around the vehicle's start and the driver's path it covers.
struct SceneOptions {
  double grid_spacing = 0.25;
  double margin = 10;
  // the spacing grows to stay below: some 50k nodes draw smoothly even in
  // a software-rendered browser and keep the page small
  int max_grid_nodes = 50000;
};

// The scene of an assembled (finalized) run.
Scene extract_scene(const RunAssembly& a, const std::vector<Vec3>& path_W, const SceneOptions& options = {});

// The box of mass m with principal moments I (kg m^2, about its centre):
// I_x = m (b^2 + c^2) / 12 with b, c the box's y and z sides, and so on;
// solved for the sides (half sides returned), a side that would be
// imaginary (moments not satisfying the triangle inequality) set to a
// small fraction of the largest.
Vec3 inertia_box_half_extents(double mass, const Vec3& principal_moments);

// Samples the terrain's height over the grid's nodes (x0, y0, dx, dy, nx,
// ny set), filling heights.
void sample_heights(const TerrainSubsystem& terrain, HeightGrid& grid);

}  // namespace motive::cli
