// The visualization meshes of a run's templates (VisualShapesPort,
// plugin_api/visual_ports.h) as scene shapes: each file that exists read
// with the kernel's OBJ reader (read_obj_mesh, the one RigidTire's and the
// terrain's meshes use), scaled and placed in its body's frame, and
// decimated by vertex clustering when it has more triangles than the cap,
// so the replay page stays small.  A file that is missing or unreadable is
// skipped with a warning naming it and the config key.
#pragma once

#include "scene.h"

#include <map>
#include <string>
#include <vector>

namespace motive::cli {

// Above this many triangles a mesh is decimated: 16 bytes a triangle and
// about as many a vertex in the page's base64, some 2.5 MB for the largest.
// The page holds a copy per use (four wheels, four rims; a tracked
// vehicle's some 250 shoes), so the scene's uses share
// kMaxSceneMeshTriangles (some 5 MB), each keeping at least
// kMinMeshTriangles (the floor binds only past 400 uses).
inline constexpr int kMaxMeshTriangles = 100000;
inline constexpr int kMaxSceneMeshTriangles = 200000;
inline constexpr int kMinMeshTriangles = 500;

// Every mesh of the subsystems of `a` (the vehicle and its children, the
// trailer's, the tires, the terrain), by body index; warnings appended.
// Each use is capped at max_triangles and its share of the scene's budget.
std::map<int, std::vector<VisualShape>> visual_meshes_of(const RunAssembly& a, std::vector<std::string>& warnings,
                                                         int max_triangles = kMaxMeshTriangles);

// Merges the vertices of `mesh` that share a cell of a cubic grid and drops
// the triangles that collapse, growing the cell until at most
// `max_triangles` remain (Rossignac and Borrel, "Multi-resolution 3D
// approximations for rendering complex scenes", 1993).
void decimate_mesh(VisualShape& mesh, int max_triangles);

}  // namespace motive::cli
