// Visualization meshes into the scene (scene_meshes.h).
#include "scene_meshes.h"

#include "motive/plugin_api/visual_ports.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <unordered_map>

namespace motive::cli {

namespace {

// the subsystems a run holds, composites walked depth first, each once: a
// vehicle's children and the parts a VisualShapesPort names (a track
// assembly's sprocket, wheels and shoes)
void collect(const Subsystem* s, std::vector<const Subsystem*>& out, std::set<const Subsystem*>& seen) {
  if (!s || !seen.insert(s).second) return;
  out.push_back(s);
  if (const auto* v = dynamic_cast<const VehicleSubsystem*>(s))
    for (int i = 0; i < v->num_children(); ++i) collect(v->child(i), out, seen);
  if (const auto* port = dynamic_cast<const VisualShapesPort*>(s))
    for (const Subsystem* part : port->visual_parts()) collect(part, out, seen);
}

std::string key_of(const VisualMesh& m) {
  const std::string where = m.key.to_string();
  return where.empty() ? "\"" + m.name + "\"" : where + " \"" + m.name + "\"";
}

}  // namespace

void decimate_mesh(VisualShape& mesh, int max_triangles) {
  if (static_cast<int>(mesh.triangles.size()) <= max_triangles || mesh.vertices_S.empty()) return;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec3& p : mesh.vertices_S) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double size = std::max((hi - lo).maxCoeff(), 1e-9);
  // start with the cells of a flat square of side `size` that keeps the cap
  // (n^2 cells, 2 n^2 triangles), finer than any closed surface needs, then
  // coarsen by 1.25 until the cap holds
  double cell = size / std::max(2.0, std::sqrt(max_triangles / 2.0));
  const std::vector<Vec3> vertices = mesh.vertices_S;
  const std::vector<std::array<int, 3>> triangles = mesh.triangles;
  for (int pass = 0; pass < 60; ++pass, cell *= 1.25) {
    std::unordered_map<long long, int> index_of;
    std::vector<Vec3> sum;
    std::vector<int> count, remap(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Vec3 c = ((vertices[i] - lo) / cell).array().floor();
      const long long key = (static_cast<long long>(c.x()) * 2097152 + static_cast<long long>(c.y())) * 2097152 +
                            static_cast<long long>(c.z());
      auto [it, fresh] = index_of.emplace(key, static_cast<int>(sum.size()));
      if (fresh) sum.push_back(Vec3::Zero()), count.push_back(0);
      sum[static_cast<std::size_t>(it->second)] += vertices[i];
      ++count[static_cast<std::size_t>(it->second)];
      remap[i] = it->second;
    }
    std::vector<std::array<int, 3>> kept;
    for (const auto& t : triangles) {
      const std::array<int, 3> r{remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])],
                                 remap[static_cast<std::size_t>(t[2])]};
      if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) kept.push_back(r);
    }
    if (static_cast<int>(kept.size()) > max_triangles) continue;
    // each cell's vertex at the mean of the vertices it merged
    mesh.vertices_S.resize(sum.size());
    for (std::size_t k = 0; k < sum.size(); ++k) mesh.vertices_S[k] = sum[k] / count[k];
    mesh.triangles = std::move(kept);
    return;
  }
}

std::map<int, std::vector<VisualShape>> visual_meshes_of(const RunAssembly& a, std::vector<std::string>& warnings,
                                                         int max_triangles) {
  std::vector<const Subsystem*> all;
  std::set<const Subsystem*> seen;
  for (const SubsystemPtr& s : {a.vehicle, a.trailer, a.terrain}) collect(s.get(), all, seen);
  for (const SubsystemPtr& t : a.tires) collect(t.get(), all, seen);

  std::map<int, std::vector<VisualShape>> on_body;
  std::map<std::string, VisualShape> loaded;  // by path
  std::set<std::string> warned;  // one line per file and key (four wheels share one file)
  auto warn = [&](const VisualMesh& m, const std::string& text) {
    if (warned.insert(key_of(m)).second) warnings.push_back(text);
  };
  const auto role_of = [&](BodyId b) {
    return b.index == a.chassis.index || b.index == a.trailer_chassis.index ? VisualRole::Chassis : VisualRole::Part;
  };
  std::vector<std::pair<const Subsystem*, VisualMesh>> uses;
  std::map<std::pair<const Subsystem*, int>, std::string> built;  // what a template built on a body, by name
  for (const Subsystem* s : all) {
    const auto* port = dynamic_cast<const VisualShapesPort*>(s);
    if (!port) continue;
    for (VisualMesh& m : port->visual_meshes()) {
      if (m.body.index < 0 || m.body.index >= a.system.num_bodies()) continue;
      if (m.vertices_M.empty()) {
        uses.emplace_back(s, std::move(m));
        continue;
      }
      // a mesh the template built (a sprocket's gear plates): small, as is
      built.emplace(std::make_pair(s, m.body.index), m.name);
      VisualShape v;
      v.kind = VisualKind::Mesh;
      v.role = role_of(m.body);
      v.vertices_S = std::move(m.vertices_M);
      for (Vec3& p : v.vertices_S) p = m.scale.cwiseProduct(p);
      v.triangles = std::move(m.triangles_M);
      v.p_BS = m.p_BM;
      v.R_BS = m.R_BM;
      on_body[m.body.index].push_back(std::move(v));
    }
    for (const VisualCylinder& c : port->visual_cylinders()) {
      if (c.body.index < 0 || c.body.index >= a.system.num_bodies()) continue;
      VisualShape v;
      v.kind = VisualKind::Cylinder;
      v.role = VisualRole::Track;
      v.p_BS = c.p_BS;
      v.R_BS = c.R_BS;
      v.radius = c.radius;
      v.half_length = c.half_length;
      on_body[c.body.index].push_back(v);
    }
  }
  // the page holds each use's copy: the budget shared among them
  int drawn = 0;
  for (const auto& [s, m] : uses) drawn += !m.path.empty() && std::filesystem::is_regular_file(m.path);
  const int cap = std::min(max_triangles, std::max(kMinMeshTriangles, kMaxSceneMeshTriangles / std::max(drawn, 1)));
  for (const auto& [s, m] : uses) {
    if (m.path.empty() || !std::filesystem::is_regular_file(m.path)) {
      const auto instead = built.find({s, m.body.index});
      warn(m, "the visualization mesh " + key_of(m) + " of " + s->name() + " is not on the data path: " +
                  (instead == built.end() || instead->second.empty() ? std::string("not drawn")
                                                                     : "its " + instead->second + " drawn instead"));
      continue;
    }
    // each file read and decimated once (four wheels share one rim)
    auto cached = loaded.find(m.path);
    if (cached == loaded.end()) {
      VisualShape v;
      try {
        ContactShape obj = read_obj_mesh(m.path);
        v.kind = VisualKind::Mesh;
        v.vertices_S = std::move(obj.vertices_S);
        v.triangles = std::move(obj.triangles);
      } catch (const std::exception& e) {
        warn(m, "the visualization mesh " + key_of(m) + " of " + s->name() + ": " + e.what() + ": not drawn");
        continue;
      }
      const std::size_t before = v.triangles.size();
      decimate_mesh(v, cap);
      if (v.triangles.size() < before)
        warn(m, "the visualization mesh " + m.path + " decimated from " + std::to_string(before) + " to " +
                    std::to_string(v.triangles.size()) + " triangles for the page");
      cached = loaded.emplace(m.path, std::move(v)).first;
    }
    VisualShape v = cached->second;
    for (Vec3& p : v.vertices_S) p = m.scale.cwiseProduct(p);
    v.role = role_of(m.body);
    v.p_BS = m.p_BM;
    v.R_BS = m.R_BM;
    on_body[m.body.index].push_back(std::move(v));
  }
  return on_body;
}

}  // namespace motive::cli
