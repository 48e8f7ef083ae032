// A chassis's "Visualization" (shared by RigidChassis and RigidChassisRear):
// Chrono's ReadBodyGeometryJSON reads a "Mesh" (a Wavefront OBJ file in the
// chassis reference frame R, resolved against Chrono's data folder) and
// "Primitives" (spheres, boxes, cylinders for display).  Motive exposes the
// mesh through VisualShapesPort; the primitives are accepted and not drawn.
#pragma once

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

namespace motive::plugins {

inline constexpr motive_param kChassisVisualParams[] = {
    param::string("Mesh", "Wavefront OBJ file drawn in the chassis reference frame (Chrono's data folder: "
                          "\"vehicle/hmmwv/hmmwv_chassis.obj\"); display only, skipped with a warning when absent")
        .optional(),
    param::any("Primitives", "spheres, boxes and cylinders for display; not drawn").optional(),
};

// The chassis mesh, if the node names one; its body and pose in B set by
// chassis_mesh_on() once the body exists.
inline std::vector<VisualMesh> read_chassis_mesh(const ConfigValue& config, const std::vector<std::string>& data_path) {
  VisualMesh m;
  if (!read_visual_mesh(config.find("Visualization"), "Mesh", data_path, m)) return {};
  return {m};
}

// The mesh is in R; B has R's axes with its origin at the centre of mass
// com_R, so p_BM = -com_R.
inline std::vector<VisualMesh> chassis_mesh_on(std::vector<VisualMesh> meshes, BodyId body, const Vec3& com_R) {
  for (VisualMesh& m : meshes) m.body = body, m.p_BM = -com_R, m.R_BM = Mat3::Identity();
  return meshes;
}

}  // namespace motive::plugins
