// Visual shapes port: an interface a template opts into, beside the
// categories of subsystem.h (which every plugin includes; this is for the
// few that offer it and for the app's replay, so nothing else rebuilds).
//
//   - VisualShapesPort: the visualization meshes a template's file names
//     (Chrono's "Visualization": {"Mesh": ...} of a chassis, sprocket or
//     idler, {"Mesh Filename": ...} of a wheel), each on one of its bodies
//     with its pose in that body's frame.  The replay draws a mesh whose
//     file exists in place of the body's inertia-equivalent box and skips
//     one that does not with a warning naming the file and the key.
//     A template may also give a mesh it builds itself from its numbers (a
//     sprocket's tooth profile extruded: vertices_M, triangles_M), drawn
//     as is; cylinders it knows of that are no contact shape (a track
//     shoe's pins); and the parts whose shapes belong to it (a track
//     assembly's sprocket, wheels and shoes, which no vehicle lists as
//     children), walked like a vehicle's children.
//
// Frames: B the body the mesh rides on, M the mesh file's own frame.
#pragma once

#include "motive/plugin_api/config.h"
#include "motive/kernel/types.h"

#include <array>
#include <string>
#include <vector>

namespace motive {

class Subsystem;

struct VisualMesh {
  BodyId body{-1};     // the body it rides on; -1 before initialize()
  std::string name;    // the file name as the config gives it
  std::string path;    // resolved on the data path (find_data_file); "" when no folder holds it
  SourceLocation key;  // where the config names it, for the warning
  Vec3 p_BM = Vec3::Zero();        // m, the mesh frame's origin in B
  Mat3 R_BM = Mat3::Identity();    // the mesh frame's axes in B
  Vec3 scale = Vec3::Ones();       // per axis of M, applied before the pose
  // A mesh the template built (name says what it is, path ""): drawn as is,
  // never looked for on disk.  Triangles counter-clockwise seen from
  // outside (the replay culls back faces).
  std::vector<Vec3> vertices_M;
  std::vector<std::array<int, 3>> triangles_M;
};

// A solid cylinder about the axis z_S of S, centred at S's origin.
struct VisualCylinder {
  BodyId body{-1};
  Vec3 p_BS = Vec3::Zero();      // m
  Mat3 R_BS = Mat3::Identity();  // z_S: the axis
  double radius = 0;             // m
  double half_length = 0;        // m
};

class VisualShapesPort {
 public:
  virtual ~VisualShapesPort() = default;
  // After initialize(): the meshes, in the order the file names them.
  virtual std::vector<VisualMesh> visual_meshes() const = 0;
  // After initialize(): cylinders to draw that are no contact shape.
  virtual std::vector<VisualCylinder> visual_cylinders() const { return {}; }
  // Subsystems whose visual shapes belong to this one (each walked for its
  // own VisualShapesPort); they outlive the call.
  virtual std::vector<const Subsystem*> visual_parts() const { return {}; }
};

// A mesh a Chrono file names: Chrono resolves a chassis's "Mesh" against its
// data folder (GetChronoDataFile: "vehicle/hmmwv/hmmwv_chassis.obj") and a
// wheel's, sprocket's or idler's against its vehicle data folder
// (GetVehicleDataFile: "hmmwv/hmmwv_rim.obj"); Motive's data roots stand for
// the vehicle data folder, so a leading "vehicle/" is tried with and
// without, then the file name alone.  "" when no folder holds it.
inline std::string find_visual_mesh(const std::string& name, const std::vector<std::string>& folders) {
  std::string path = find_data_file(name, folders);
  const std::string prefix = "vehicle/";
  if (path.empty() && name.rfind(prefix, 0) == 0) path = find_data_file(name.substr(prefix.size()), folders);
  if (path.empty()) path = find_data_file(name, folders, true);
  return path;
}

// The mesh `key` of `visualization` (a "Visualization" object), if it names
// one: its name, resolved path and location; body and pose left to the caller.
inline bool read_visual_mesh(const ConfigValue* visualization, const std::string& key,
                             const std::vector<std::string>& folders, VisualMesh& out) {
  if (!visualization || !visualization->is_object()) return false;
  const ConfigValue* file = visualization->find(key);
  if (!file || !file->is_string() || file->string().empty()) return false;
  out.name = file->string();
  out.path = find_visual_mesh(file->string(), folders);
  out.key = file->where;
  return true;
}

}  // namespace motive
