#include "rigid_terrain.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <utility>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kGeometry[] = {
    vector3("Dimensions", "m", "box patch: length (x), width (y), thickness (below the top face)").greater_than(0)
        .optional(),
    string("Mesh Filename", "mesh patch: Wavefront OBJ file, vertices in the patch frame, m").optional(),
    string("Height Map Filename", "height-map patch: gray-scale BMP (8-bit gray palette or 24-bit gray)").optional(),
    numbers("Size", "m", "height-map patch: [length (x), width (y)]").optional(),
    numbers("Height Range", "m", "height-map patch: [lowest, highest], black to white").optional(),
};

constexpr motive_param kMaterial[] = {
    number("Coefficient of Friction", "-", "Coulomb friction coefficient").at_least(0),
    number("Coefficient of Restitution", "-", "normal restitution").at_least(0).at_most(1).optional("0"),
    any("Properties", "smooth-contact material data (Young Modulus [Pa], Poisson Ratio), default 2e7, 0.3")
        .optional(),
    any("Coefficients", "Chrono SMC contact stiffness and damping; not used").optional(),
};

constexpr motive_param kPatch[] = {
    vector3("Location", "m", "origin of the patch frame T in world (a box: centre of its top face)"),
    quaternion("Orientation", "R_WT, [e0, e1, e2, e3]; a box's top face and a height map's heights along z_T")
        .optional("[1, 0, 0, 0]"),
    object("Geometry", kGeometry, "the patch's shape"),
    object("Contact Material", kMaterial, "friction and restitution of the patch"),
    any("Visualization", "colour and texture; not used").optional(),
};

constexpr motive_param kParams[] = {
    array("Patches", kPatch, "the terrain's patches (any number, at least one)"),
    string("Mesh Contact", "what contact-based tires and bodies touch on a mesh patch: \"mesh\" (its triangles, "
           "exact) or \"height field\" (resampled at half the mean edge: cheaper for mesh tires)")
        .optional("mesh"),
};

struct Problem {
  SourceLocation where;
  std::string message;
};

namespace fs = std::filesystem;

// Two numbers [a, b] of `key`, or a problem.
bool read_pair(const ConfigValue& geometry, const char* key, double& a, double& b, std::vector<Problem>& problems) {
  const ConfigValue* v = geometry.find(key);
  if (!v) {
    problems.push_back({geometry.where, std::string("expected \"") + key + "\": [a, b] in m for a height-map patch"});
    return false;
  }
  if (!v->is_array() || v->elements().size() != 2 || !v->elements()[0].is_number() || !v->elements()[1].is_number()) {
    problems.push_back({v->where, "expected two numbers [a, b] in m, got " + v->describe()});
    return false;
  }
  a = v->elements()[0].number, b = v->elements()[1].number;
  return true;
}

struct Material {
  double friction = 0, restitution = 0, young_modulus = 2e7, poisson_ratio = 0.3;
};

bool read_material(const ConfigValue& node, Material& m, std::vector<Problem>& problems) {
  const ConfigValue& material = require(node, "Contact Material");
  m.friction = read_number(material, "Coefficient of Friction");
  m.restitution = read_number(material, "Coefficient of Restitution", 0);
  // Chrono's SMC material data, used by the kernel's contact (RigidTire)
  if (const ConfigValue* props = material.find("Properties"); props && props->is_object()) {
    m.young_modulus = read_number(*props, "Young Modulus", m.young_modulus);
    m.poisson_ratio = read_number(*props, "Poisson Ratio", m.poisson_ratio);
    if (!(m.young_modulus > 0) || !(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5)) {
      problems.push_back({props->where, "expected \"Young Modulus\" > 0 Pa and \"Poisson Ratio\" in [0, 0.5)"});
      return false;
    }
  }
  return true;
}

template <class Patch>
void set_material(Patch& p, const Material& m) {
  p.friction = m.friction, p.restitution = m.restitution;
  p.young_modulus = m.young_modulus, p.poisson_ratio = m.poisson_ratio;
}

// The file a "... Filename" key names, resolved, or a problem naming the key.
bool find_file(const ConfigValue& v, const std::vector<std::string>& data_path, std::string& path,
               std::vector<Problem>& problems) {
  path = find_data_file(v.string(), data_path);
  if (!path.empty()) return true;
  std::string folders;
  for (const std::string& d : data_path) folders += (folders.empty() ? "" : ", ") + d;
  problems.push_back({v.where, "cannot find the file \"" + v.string() + "\" (searched " + folders + ")"});
  return false;
}

// The patch's top face (boxes) or heights (height maps) must face up.
bool faces_up(const ConfigValue& node, const Eigen::Isometry3d& X_WT, std::vector<Problem>& problems) {
  const double nz = X_WT.rotation()(2, 2);
  if (nz > 1e-6) return true;
  const double tilt_deg = std::acos(std::clamp(nz, -1.0, 1.0)) * 180 / std::numbers::pi;
  problems.push_back({require(node, "Orientation").where,
                      "expected the patch to face up (z_T within 90 deg of world z), got a tilt of " +
                          std::to_string(tilt_deg) + " deg"});
  return false;
}

// One patch (number `index` in "Patches"), or the problems that keep it from being one.
void read_patch(const ConfigValue& node, int index, const std::vector<std::string>& data_path,
                RigidTerrain::Params& out, std::vector<Problem>& problems) {
  const ConfigValue& geometry = require(node, "Geometry");
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = read_quat(node, "Orientation", Quat::Identity()).toRotationMatrix();
  X_WT.translation() = read_vec3(node, "Location");
  Material m;
  const ConfigValue* mesh_file = geometry.find("Mesh Filename");
  const ConfigValue* map_file = geometry.find("Height Map Filename");
  const int kinds = (mesh_file != nullptr) + (map_file != nullptr) + (geometry.find("Dimensions") != nullptr);
  if (kinds != 1) {
    problems.push_back({geometry.where, "expected one of \"Dimensions\" (box), \"Mesh Filename\" or \"Height Map "
                                        "Filename\", got " + std::to_string(kinds)});
    return;
  }
  if (mesh_file) {
    std::string path;
    if (!find_file(*mesh_file, data_path, path, problems) || !read_material(node, m, problems)) return;
    try {
      terrain::MeshPatch p = terrain::make_mesh_patch(read_obj_mesh(path), X_WT);
      p.file = path;
      set_material(p, m);
      out.meshes.push_back(std::move(p));
      out.mesh_index.push_back(index);
    } catch (const std::exception& e) {  // the reader names the file and line
      problems.push_back({mesh_file->where, e.what()});
    }
    return;
  }
  if (map_file) {
    std::string path;
    double length = 0, width = 0, h_min = 0, h_max = 0;
    const bool sized = read_pair(geometry, "Size", length, width, problems);
    const bool ranged = read_pair(geometry, "Height Range", h_min, h_max, problems);
    if (!sized || !ranged) return;
    if (!(length > 0 && width > 0)) {
      problems.push_back({require(geometry, "Size").where, "expected a length and width > 0 m, got " +
                                                               require(geometry, "Size").describe()});
      return;
    }
    if (!(h_max >= h_min)) {
      problems.push_back({require(geometry, "Height Range").where,
                          "expected [lowest, highest] with lowest <= highest, got " +
                              require(geometry, "Height Range").describe()});
      return;
    }
    if (!faces_up(node, X_WT, problems) || !find_file(*map_file, data_path, path, problems) ||
        !read_material(node, m, problems))
      return;
    try {
      terrain::HeightMapPatch p =
          terrain::make_height_map_patch(terrain::read_gray_bmp(path), length, width, h_min, h_max, X_WT);
      set_material(p, m);
      out.height_maps.push_back(std::move(p));
      out.height_map_index.push_back(index);
    } catch (const std::exception& e) {  // BmpError names the file
      problems.push_back({map_file->where, e.what()});
    }
    return;
  }
  terrain::BoxPatch p;
  const Vec3 size = read_vec3(geometry, "Dimensions");
  p.length = size.x(), p.width = size.y(), p.thickness = size.z();
  p.X_WT = X_WT;
  if (!faces_up(node, X_WT, problems) || !read_material(node, m, problems)) return;
  set_material(p, m);
  out.patches.push_back(p);
  out.patch_index.push_back(index);
}

}  // namespace

std::span<const motive_param> RigidTerrain::parameters() { return kParams; }

// The highest surface over all patches; ties go to the patch listed first.
terrain::SurfacePoint RigidTerrain::query(double x, double y) const noexcept {
  terrain::SurfacePoint best;
  auto consider = [&](terrain::SurfacePoint s, int index) {
    if (!s.found()) return;
    s.patch = index;
    if (!best.found() || s.height > best.height || (s.height == best.height && index < best.patch)) best = s;
  };
  for (std::size_t i = 0; i < params_.patches.size(); ++i)
    consider(terrain::surface_of(params_.patches[i], x, y), params_.patch_index[i]);
  for (std::size_t i = 0; i < params_.meshes.size(); ++i)
    consider(terrain::surface_of(params_.meshes[i], x, y, 0), params_.mesh_index[i]);
  for (std::size_t i = 0; i < params_.height_maps.size(); ++i)
    consider(terrain::surface_of(params_.height_maps[i], x, y, 0), params_.height_map_index[i]);
  return best;
}

namespace {

template <class Patch>
ContactShapeSpec ground_spec(const std::string& name, const Patch& p, ContactShape shape) {
  ContactShapeSpec spec;
  spec.name = name;
  spec.body = kGround;
  spec.shape = std::move(shape);
  spec.material.friction = p.friction;
  spec.material.restitution = p.restitution;
  spec.material.young_modulus = p.young_modulus;
  spec.material.poisson_ratio = p.poisson_ratio;
  return spec;
}

// Node spacing of a mesh's resampled height field: half its mean edge
// length in x-y, so the field follows the mesh's features.
double resampling_spacing(const terrain::MeshPatch& m) {
  double sum = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) sum += (m.vertices_W[t[k]] - m.vertices_W[t[(k + 1) % 3]]).head<2>().norm();
  const double mean = sum / (3.0 * static_cast<double>(m.triangles.size()));
  return mean > 0 ? 0.5 * mean : 1.0;
}

}  // namespace

// Each patch becomes static contact geometry on the ground: a box's top face
// as a plane bounded to the face and to the box's thickness below it, a height
// map as the kernel's height field, a mesh as the kernel's mesh (its
// triangles, through FCL's bounding volumes: a wheel cylinder costs 0.3-3 us
// a query on 2 to 20 000 triangles, a 1586-vertex mesh tire 70-300 us) or,
// with "Mesh Contact": "height field", as a height field resampled from it
// (mesh_patch.h).  Only bodies with contact shapes (a RigidTire) touch it;
// with none, the kernel builds no contact pair and the shapes cost nothing.
Status RigidTerrain::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    for (std::size_t i = 0; i < params_.patches.size(); ++i) {
      const terrain::BoxPatch& p = params_.patches[i];
      ContactShape shape = ContactShape::plane();
      shape.p_BS = p.X_WT.translation();
      shape.R_BS = p.X_WT.rotation();
      shape.half_extents = Vec3(p.length / 2, p.width / 2, p.thickness);
      ctx.system.add_contact_shape(ground_spec(name_ + " patch " + std::to_string(params_.patch_index[i]), p, shape));
    }
    for (std::size_t i = 0; i < params_.meshes.size(); ++i) {
      const terrain::MeshPatch& p = params_.meshes[i];
      const std::string label = name_ + " patch " + std::to_string(params_.mesh_index[i]);
      if (params_.mesh_as_height_field)
        ctx.system.add_contact_shape(ground_spec(label, p, terrain::mesh_as_height_field(p, resampling_spacing(p))));
      else
        ctx.system.add_contact_shape(ground_spec(label, p, ContactShape::mesh(p.vertices_W, p.triangles)));
    }
    for (std::size_t i = 0; i < params_.height_maps.size(); ++i) {
      const terrain::HeightMapPatch& p = params_.height_maps[i];
      ctx.system.add_contact_shape(ground_spec(name_ + " patch " + std::to_string(params_.height_map_index[i]), p,
                                               terrain::height_map_as_height_field(p)));
    }
  });
}

RigidTerrain::RigidTerrain(const ConfigValue& config, const CreateContext& context)
    : TerrainSubsystem(read_string(config, "Name", "rigid_terrain")) {
  const ConfigValue& patches = require(config, "Patches");
  if (!patches.is_array() || patches.elements().empty())
    throw ConfigError(patches.where, "expected an array of at least one patch, got " + patches.describe());
  // every patch's problems, reported together
  std::vector<Problem> problems;
  for (std::size_t i = 0; i < patches.elements().size(); ++i)
    read_patch(patches.elements()[i], static_cast<int>(i), context.data_path, params_, problems);
  if (!problems.empty()) {
    std::string message = problems.front().message;
    for (std::size_t i = 1; i < problems.size(); ++i) {
      message += '\n';
      message += problems[i].where.to_string();
      message += ": ";
      message += problems[i].message;
    }
    throw ConfigError(problems.front().where, message);
  }
  if (const ConfigValue* contact = config.find("Mesh Contact")) {
    const std::string kind = contact->is_string() ? contact->string() : std::string{};
    if (kind != "mesh" && kind != "height field")
      throw ConfigError(contact->where, "expected \"mesh\" or \"height field\", got " + contact->describe());
    params_.mesh_as_height_field = kind == "height field";
  }
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_terrain", "0.1.0", motive::plugins::RigidTerrain)
