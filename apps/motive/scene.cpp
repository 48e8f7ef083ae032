// Scene extraction (scene.h): the shapes every body shows, from the kernel's
// contact shapes, the tires' sizes and the bodies' inertia.
#include "scene.h"

#include "scene_meshes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace motive::cli {

namespace {

VisualShape from_contact(const ContactShape& c, VisualRole role) {
  VisualShape v;
  v.role = role;
  v.p_BS = c.p_BS;
  v.R_BS = c.R_BS;
  switch (c.kind) {
    case ShapeKind::Sphere: v.kind = VisualKind::Sphere, v.radius = c.radius; break;
    case ShapeKind::Box: v.kind = VisualKind::Box, v.half_extents = c.half_extents; break;
    case ShapeKind::Cylinder: v.kind = VisualKind::Cylinder, v.radius = c.radius, v.half_length = c.half_length; break;
    case ShapeKind::Capsule: v.kind = VisualKind::Capsule, v.radius = c.radius, v.half_length = c.half_length; break;
    case ShapeKind::ConvexHull: {
      // drawn as the box that bounds the hull's points in S (a hull's faces
      // are not stored; its extent is what the eye needs)
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
      for (const Vec3& p : c.vertices_S) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      if (c.vertices_S.empty()) lo = hi = Vec3::Zero();
      v.kind = VisualKind::Box;
      v.p_BS = c.p_BS + c.R_BS * (0.5 * (lo + hi));
      v.half_extents = 0.5 * (hi - lo);
      break;
    }
    case ShapeKind::Mesh:
      v.kind = VisualKind::Mesh, v.vertices_S = c.vertices_S, v.triangles = c.triangles;
      break;
    case ShapeKind::Plane:
      // a bounded plane is a patch's top face: the box below it
      v.kind = VisualKind::Box;
      v.half_extents = Vec3(c.half_extents.x(), c.half_extents.y(), std::max(c.half_extents.z(), 0.05) / 2);
      v.p_BS = c.p_BS - c.R_BS.col(2) * v.half_extents.z();
      break;
    case ShapeKind::HeightField: {
      v.kind = VisualKind::Mesh;
      const double dx = c.columns > 1 ? 2 * c.half_extents.x() / (c.columns - 1) : 0;
      const double dy = c.rows > 1 ? 2 * c.half_extents.y() / (c.rows - 1) : 0;
      for (int iy = 0; iy < c.rows; ++iy)
        for (int ix = 0; ix < c.columns; ++ix)
          v.vertices_S.emplace_back(-c.half_extents.x() + ix * dx, -c.half_extents.y() + iy * dy,
                                    c.heights[static_cast<std::size_t>(iy * c.columns + ix)]);
      for (int iy = 0; iy + 1 < c.rows; ++iy)
        for (int ix = 0; ix + 1 < c.columns; ++ix) {
          const int n = iy * c.columns + ix;
          v.triangles.push_back({n, n + 1, n + c.columns + 1});
          v.triangles.push_back({n, n + c.columns + 1, n + c.columns});
        }
      break;
    }
  }
  return v;
}

// The shape of a body nothing else describes: an inertia-equivalent solid.
// A body whose two principal moments agree (within 3 %) and differ from the
// third is a solid cylinder about the odd axis (a wheel, sprocket or idler:
// I_axis = m r^2 / 2, I_across = m (3 r^2 + L^2) / 12); any other a box
// (inertia_box_half_extents).
VisualShape inertia_shape(double mass, const Mat3& inertia_B) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia_B);
  const Vec3 I = eig.eigenvalues().cwiseMax(0.0);
  Mat3 R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  VisualShape v;
  v.role = VisualRole::Part;
  const auto close = [](double a, double b) { return std::abs(a - b) <= 0.03 * std::max(a, b); };
  int odd = -1;  // the axis of symmetry, if any
  if (close(I[0], I[1]) && !close(I[1], I[2])) odd = 2;
  if (close(I[1], I[2]) && !close(I[0], I[1])) odd = 0;
  const double across = odd == 0 ? 0.5 * (I[1] + I[2]) : 0.5 * (I[0] + I[1]);
  const double r2 = odd >= 0 && mass > 0 ? 2 * I[odd] / mass : 0, L2 = mass > 0 ? 12 * across / mass - 3 * r2 : 0;
  // a disc thinner than a tenth of its radius is rather a plate (a control
  // arm whose file gives two equal moments): the box below
  if (odd >= 0 && mass > 0 && L2 > 0.01 * r2) {
    const double r = std::sqrt(r2), L = std::sqrt(L2);
    v.kind = VisualKind::Cylinder;
    v.radius = r, v.half_length = 0.5 * L;
    // z_S along the odd axis
    Mat3 R_S;
    const int a = (odd + 1) % 3, b = (odd + 2) % 3;
    R_S.col(0) = R.col(a), R_S.col(1) = R.col(b), R_S.col(2) = R.col(odd);
    v.R_BS = R_S;
    return v;
  }
  v.kind = VisualKind::Box;
  v.half_extents = inertia_box_half_extents(mass, I);
  v.R_BS = R;
  return v;
}

}  // namespace

Vec3 inertia_box_half_extents(double mass, const Vec3& I) {
  if (!(mass > 0)) return Vec3::Constant(0.05);
  // sides^2: a^2 = 6 (Iy + Iz - Ix) / m and its two permutations
  Vec3 s2(6 * (I[1] + I[2] - I[0]) / mass, 6 * (I[0] + I[2] - I[1]) / mass, 6 * (I[0] + I[1] - I[2]) / mass);
  const double largest = std::max(s2.maxCoeff(), 1e-6);
  Vec3 h;
  for (int k = 0; k < 3; ++k) h[k] = 0.5 * std::sqrt(std::max(s2[k], 1e-4 * largest));
  return h;
}

void sample_heights(const TerrainSubsystem& terrain, HeightGrid& g) {
  g.heights.resize(static_cast<std::size_t>(g.nx) * g.ny);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      g.heights[static_cast<std::size_t>(iy) * g.nx + ix] =
          static_cast<float>(terrain.height(g.x0 + ix * g.dx, g.y0 + iy * g.dy));
}

Scene extract_scene(const RunAssembly& a, const std::vector<Vec3>& path_W, const SceneOptions& o) {
  const System& sys = a.system;
  Scene scene;
  scene.path_W = path_W;
  // the contact shapes of each body
  std::map<int, std::vector<const ContactShapeSpec*>> on_body;
  for (int i = 0; i < sys.num_contact_shapes(); ++i) {
    const ContactShapeSpec& s = sys.contact_shape(i);
    on_body[s.body.index].push_back(&s);
  }
  std::map<int, const TireSubsystem*> tire_on;
  for (std::size_t k = 0; k < a.tires.size() && k < a.spindles.size(); ++k)
    tire_on[a.spindles[k].index] = static_cast<const TireSubsystem*>(a.tires[k].get());
  // the templates' visualization meshes (VisualShapesPort), by body
  std::map<int, std::vector<VisualShape>> meshes = visual_meshes_of(a, scene.warnings);

  for (int b = 0; b < sys.num_bodies(); ++b) {
    const BodyId id{b};
    const auto shapes = on_body.find(b);
    if (sys.body_fixed(id)) {
      // static shapes (terrain patches, obstacles) in world coordinates
      if (shapes == on_body.end()) continue;
      const BodyKinematics& k = sys.body(id);
      for (const ContactShapeSpec* s : shapes->second) {
        if (s->shape.kind == ShapeKind::Plane && (s->shape.half_extents.x() <= 0 || s->shape.half_extents.y() <= 0))
          continue;  // an unbounded plane: the height grid shows it
        VisualShape v = from_contact(s->shape, VisualRole::Contact);
        v.p_BS = k.p_W + k.R_WB * v.p_BS;
        v.R_BS = k.R_WB * v.R_BS;
        scene.ground_shapes.push_back(std::move(v));
      }
      continue;
    }
    SceneBody body{id, sys.body_name(id), {}};
    const bool is_chassis = id.index == a.chassis.index;
    if (shapes != on_body.end()) {
      const VisualRole role = is_chassis                ? VisualRole::Chassis
                              : tire_on.count(b) != 0 ? VisualRole::Tire
                                                      : VisualRole::Track;
      for (const ContactShapeSpec* s : shapes->second) body.shapes.push_back(from_contact(s->shape, role));
    } else if (const auto t = tire_on.find(b); t != tire_on.end()) {
      // the tire: spin axis y of the spindle, so z_S = y_B
      VisualShape v;
      v.kind = VisualKind::Cylinder, v.role = VisualRole::Tire;
      v.radius = t->second->unloaded_radius(), v.half_length = 0.5 * t->second->width();
      v.R_BS << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // columns x_S = x_B, y_S = -z_B, z_S = y_B
      body.shapes.push_back(v);
    } else if (meshes.count(b) == 0) {
      VisualShape v = inertia_shape(sys.body_mass(id), sys.body_inertia(id));
      if (is_chassis) v.role = VisualRole::Chassis;
      body.shapes.push_back(std::move(v));
    }
    // a template's meshes: beside its contact shapes and tire, in place of
    // the inertia-equivalent solid
    if (const auto m = meshes.find(b); m != meshes.end())
      for (VisualShape& v : m->second) body.shapes.push_back(std::move(v));
    scene.bodies.push_back(std::move(body));
  }

  // the terrain grid over the start and the path, with a margin; then over
  // only where the terrain is defined (a finite patch, an SCM soil's area),
  // finer if the node budget allows
  const Vec3 start = sys.body(a.chassis).p_W;
  Vec3 lo = start, hi = start;
  for (const Vec3& p : path_W) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double margin = path_W.empty() ? 5 * o.margin : o.margin;
  lo.array() -= margin, hi.array() += margin;
  HeightGrid& g = scene.terrain;
  const auto* terrain = a.terrain ? static_cast<const TerrainSubsystem*>(a.terrain.get()) : nullptr;
  auto grid_over = [&](const Vec3& from, const Vec3& to) {
    double d = o.grid_spacing;
    const double area = (to.x() - from.x()) * (to.y() - from.y());
    if (area / (d * d) > o.max_grid_nodes) d = std::sqrt(area / o.max_grid_nodes);
    g.dx = g.dy = d;
    g.x0 = from.x(), g.y0 = from.y();
    g.nx = static_cast<int>(std::ceil((to.x() - from.x()) / d)) + 1;
    g.ny = static_cast<int>(std::ceil((to.y() - from.y()) / d)) + 1;
    if (terrain) sample_heights(*terrain, g);
  };
  grid_over(lo, hi);
  if (terrain) {
    Vec3 flo = Vec3::Constant(std::numeric_limits<double>::max()), fhi = -flo;
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix)
        if (std::isfinite(g.heights[static_cast<std::size_t>(iy) * g.nx + ix])) {
          const Vec3 p(g.x0 + ix * g.dx, g.y0 + iy * g.dy, 0);
          flo = flo.cwiseMin(p), fhi = fhi.cwiseMax(p);
        }
    if (flo.x() <= fhi.x() && (fhi.x() - flo.x()) * (fhi.y() - flo.y()) < 0.9 * (hi.x() - lo.x()) * (hi.y() - lo.y()))
      grid_over(flo, fhi);
  }
  return scene;
}

}  // namespace motive::cli
