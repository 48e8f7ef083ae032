// The POV-Ray files (povray_writer.h).
#include "povray_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace motive::cli {

namespace fs = std::filesystem;

std::string prepare_povray_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) return "'" + dir + "' is a file, not a directory";
  fs::create_directories(dir, ec);
  if (ec) return "cannot make the directory '" + dir + "': " + ec.message();
  // can a file be made there?
  const fs::path probe = fs::path(dir) / "scene.inc";
  std::ofstream f(probe, std::ios::app);
  if (!f) return "cannot write in '" + dir + "'";
  return {};
}

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", std::isfinite(v) ? v : 0.0);
  return b;
}

std::string vec(const Vec3& v) { return "<" + num(v.x()) + "," + num(v.y()) + "," + num(v.z()) + ">"; }

// POV-Ray's matrix for x' = R x + p (its rows are R's columns, then p)
std::string matrix(const Mat3& R, const Vec3& p) {
  std::string s = "matrix <";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s += num(R(r, c)) + ",";
  return s + num(p.x()) + "," + num(p.y()) + "," + num(p.z()) + ">";
}

const char* texture_of(VisualRole r) {
  switch (r) {
    case VisualRole::Chassis: return "motive_chassis";
    case VisualRole::Tire: return "motive_tire";
    case VisualRole::Track: return "motive_track";
    case VisualRole::Contact: return "motive_ground";
    case VisualRole::Part: break;
  }
  return "motive_part";
}

void mesh2(std::ostream& o, const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& t) {
  o << "mesh2 { vertex_vectors { " << v.size();
  for (const Vec3& p : v) o << "," << vec(p);
  o << " } face_indices { " << t.size();
  for (const auto& f : t) o << ",<" << f[0] << "," << f[1] << "," << f[2] << ">";
  o << " } ";
}

void shape(std::ostream& o, const VisualShape& s) {
  switch (s.kind) {
    case VisualKind::Box: o << "box { " << vec(-s.half_extents) << ", " << vec(s.half_extents) << " "; break;
    case VisualKind::Sphere: o << "sphere { <0,0,0>, " << num(s.radius) << " "; break;
    case VisualKind::Cylinder:
      o << "cylinder { <0,0," << num(-s.half_length) << ">, <0,0," << num(s.half_length) << ">, " << num(s.radius)
        << " ";
      break;
    case VisualKind::Capsule:
      o << "union { cylinder { <0,0," << num(-s.half_length) << ">, <0,0," << num(s.half_length) << ">, "
        << num(s.radius) << " } sphere { <0,0," << num(-s.half_length) << ">, " << num(s.radius)
        << " } sphere { <0,0," << num(s.half_length) << ">, " << num(s.radius) << " } ";
      break;
    case VisualKind::Mesh: mesh2(o, s.vertices_S, s.triangles); break;
  }
  o << "texture { " << texture_of(s.role) << " } " << matrix(s.R_BS, s.p_BS) << " }\n";
  if (s.kind == VisualKind::Cylinder && s.role == VisualRole::Tire) {
    // a bar across the face, so the spin shows
    const Vec3 h(0.85 * s.radius, 0.06 * s.radius, 1.02 * s.half_length);
    o << "box { " << vec(-h) << ", " << vec(h) << " texture { motive_spoke } " << matrix(s.R_BS, s.p_BS) << " }\n";
  }
}

// The terrain's grid as a mesh, every stride-th node (the include stays
// some megabytes at most).
void terrain(std::ostream& o, const HeightGrid& g) {
  if (g.nx < 2 || g.ny < 2) return;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(double(g.nx) * g.ny / 40000.0))));
  std::vector<Vec3> v;
  const int nx = (g.nx - 1) / stride + 1, ny = (g.ny - 1) / stride + 1;
  float lowest = 0;
  for (const float h : g.heights)
    if (std::isfinite(h)) lowest = std::min(lowest, h);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const float h = g.heights[static_cast<std::size_t>(iy * stride) * g.nx + ix * stride];
      v.emplace_back(g.x0 + ix * stride * g.dx, g.y0 + iy * stride * g.dy, std::isfinite(h) ? h : lowest);
    }
  std::vector<std::array<int, 3>> t;
  for (int iy = 0; iy + 1 < ny; ++iy)
    for (int ix = 0; ix + 1 < nx; ++ix) {
      const int n = iy * nx + ix;
      t.push_back({n, n + 1, n + nx + 1}), t.push_back({n, n + nx + 1, n + nx});
    }
  o << "#declare motive_terrain = ";
  mesh2(o, v, t);
  o << "texture { motive_soil } }\n";
}

const char* const kPreamble = R"(// Motive's scene for POV-Ray (motive run --povray): the static part.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 0.4 }
background { rgb <0.81, 0.89, 0.95> }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.85,0.9,0.95>] [1 rgb <0.45,0.62,0.85>] } } }
light_source { <600, 1200, 400> color rgb 1.3 parallel point_at <0, 0, 0> }
light_source { <-400, 600, -800> color rgb 0.35 shadowless }
#declare motive_chassis = texture { pigment { rgbf <0.25, 0.44, 0.66, 0.5> } finish { specular 0.3 } }
#declare motive_part = texture { pigment { rgb <0.85, 0.51, 0.17> } finish { specular 0.4 } }
#declare motive_tire = texture { pigment { rgb <0.12, 0.12, 0.12> } finish { roughness 0.1 } }
#declare motive_spoke = texture { pigment { rgb <0.75, 0.75, 0.75> } }
#declare motive_track = texture { pigment { rgb <0.35, 0.35, 0.35> } }
#declare motive_ground = texture { pigment { rgb <0.56, 0.6, 0.48> } }
#declare motive_soil = texture { pigment { checker rgb <0.78, 0.72, 0.55> rgb <0.72, 0.66, 0.5> scale 1 } }
// Motive's axes (x forward, y left, z up) into POV-Ray's (x, y up, z)
#declare motive_axes = transform { matrix <1,0,0, 0,0,1, 0,1,0, 0,0,0> }
)";

}  // namespace

std::string write_povray(const std::string& dir, const Scene& scene, const SceneRecording& rec) {
  const fs::path base(dir);
  {
    std::ofstream inc(base / "scene.inc");
    inc << kPreamble;
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      inc << "// " << scene.bodies[b].name << "\n#declare motive_body_" << b << " = union {\n";
      for (const VisualShape& s : scene.bodies[b].shapes) shape(inc, s);
      // a union needs two members
      inc << "sphere { <0,0,0>, 0 }\n}\n";
    }
    terrain(inc, scene.terrain);
    inc << "#declare motive_static = union {\n";
    if (scene.terrain.nx >= 2 && scene.terrain.ny >= 2) inc << "object { motive_terrain }\n";
    // the patches a little below the terrain's surface, which covers their
    // top faces (the two would flicker in and out of each other)
    inc << "union {\n";
    for (const VisualShape& s : scene.ground_shapes) shape(inc, s);
    inc << "sphere { <0,0,0>, 0 } translate <0,0,-0.01> }\n}\n";
    if (!inc) return "cannot write '" + (base / "scene.inc").string() + "'";
  }
  const std::size_t nb = scene.bodies.size();
  // the chassis: the first body with a chassis shape
  std::size_t chassis = 0;
  for (std::size_t b = 0; b < nb; ++b)
    if (std::any_of(scene.bodies[b].shapes.begin(), scene.bodies[b].shapes.end(),
                    [](const VisualShape& s) { return s.role == VisualRole::Chassis; })) {
      chassis = b;
      break;
    }
  for (std::size_t f = 0; f < rec.times.size(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.pov", f);
    std::ofstream o(base / name);
    o << "// t = " << num(rec.times[f]) << " s\n#include \"scene.inc\"\n";
    auto pose = [&](std::size_t b, Mat3& R, Vec3& p) {
      const float* q = &rec.poses[7 * (f * nb + b)];
      R = Quat(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
      p = Vec3(q[0], q[1], q[2]);
    };
    // the camera behind the chassis, along its heading on the ground
    Mat3 R;
    Vec3 c = Vec3::Zero();
    if (nb) pose(chassis, R, c);
    Vec3 heading = nb ? Vec3(R(0, 0), R(1, 0), 0) : Vec3(1, 0, 0);
    heading = heading.norm() > 1e-6 ? heading.normalized() : Vec3(1, 0, 0);
    const Vec3 eye = c - 11 * heading + Vec3(0, 0, 4);
    auto pov = [](const Vec3& v) { return "<" + num(v.x()) + "," + num(v.z()) + "," + num(v.y()) + ">"; };
    o << "camera { location " << pov(eye) << " look_at " << pov(c)
      << " angle 50 right x*image_width/image_height }\n";
    o << "union {\nobject { motive_static }\n";
    for (std::size_t b = 0; b < nb; ++b) {
      Vec3 p;
      pose(b, R, p);
      o << "object { motive_body_" << b << " " << matrix(R, p) << " }\n";
    }
    o << "transform { motive_axes }\n}\n";
    if (!o) return std::string("cannot write '") + (base / name).string() + "'";
  }
  return {};
}

}  // namespace motive::cli
