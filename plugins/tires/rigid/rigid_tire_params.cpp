#include "rigid_tire_params.h"

#include "motive/plugin_api/params.h"

#include <filesystem>

namespace motive::plugins::rigid_tire {

namespace {

using namespace motive::param;
namespace fs = std::filesystem;

constexpr const char* kContext = " [Tire RigidTire]";

constexpr motive_param kProperties[] = {
    number("Young Modulus", "Pa", "Young's modulus of the tread").greater_than(0).optional("2e7"),
    number("Poisson Ratio", "-", "Poisson's ratio").at_least(0).less_than(0.5).optional("0.3"),
};
constexpr motive_param kMaterial[] = {
    number("Coefficient of Friction", "-", "Coulomb friction coefficient").at_least(0),
    number("Coefficient of Restitution", "-", "normal restitution").at_least(0).at_most(1).optional("0.1"),
    object("Properties", kProperties, "material data of the smooth contact").optional(),
    any("Coefficients", "Chrono's explicit SMC stiffness and damping; not used (Motive derives them from Properties)")
        .optional(),
};
constexpr motive_param kMesh[] = {
    file("Mesh Filename", "Wavefront OBJ of the tire's contact surface, wheel frame, spin axis y"),
    number("Sweep Sphere Radius", "m", "Chrono's collision envelope; read, not used").at_least(0).optional("0"),
};
constexpr motive_param kParams[] = {
    number("Radius", "m", "radius of the rigid tire").greater_than(0),
    number("Width", "m", "width of the rigid tire").greater_than(0),
    number("Mass", "kg", "tire mass, added to the wheel body").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spin axis y"),
    object("Contact Material", kMaterial, "friction, restitution and elastic properties"),
    object("Contact Mesh", kMesh, "a mesh instead of the cylinder").optional(),
    any("Visualization", "meshes for display; not used").optional(),
};

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_params(const ConfigValue& config, const std::vector<std::string>& data_path) {
  Params p;
  p.radius = read_number(config, "Radius");
  p.width = read_number(config, "Width");
  p.mass = read_number(config, "Mass");
  p.inertia = read_vec3(config, "Inertia");
  for (int i = 0; i < 3; ++i)
    if (!(p.inertia[i] > 0))
      throw ConfigError(require(config, "Inertia").where,
                        "expected three principal moments > 0 kg m^2, got " + require(config, "Inertia").describe() +
                            kContext);
  const ConfigValue& material = require(config, "Contact Material");
  p.material.friction = read_number(material, "Coefficient of Friction");
  p.material.restitution = read_number(material, "Coefficient of Restitution", 0.1);
  if (const ConfigValue* props = material.find("Properties")) {
    p.material.young_modulus = read_number(*props, "Young Modulus", 2e7);
    p.material.poisson_ratio = read_number(*props, "Poisson Ratio", 0.3);
    if (!(p.material.young_modulus > 0))
      throw ConfigError(require(*props, "Young Modulus").where,
                        "expected a number > 0 Pa, got " + require(*props, "Young Modulus").describe() + kContext);
    if (!(p.material.poisson_ratio >= 0 && p.material.poisson_ratio < 0.5))
      throw ConfigError(require(*props, "Poisson Ratio").where,
                        "expected a number in [0, 0.5), got " + require(*props, "Poisson Ratio").describe() + kContext);
  }
  if (const ConfigValue* mesh = config.find("Contact Mesh")) {
    const ConfigValue& file = require(*mesh, "Mesh Filename");
    if (!file.is_string()) throw ConfigError(file.where, "expected a file name, got " + file.describe() + kContext);
    p.mesh_file = find_data_file(file.string(), data_path, true);
    if (p.mesh_file.empty()) {
      std::string folders;
      for (const std::string& d : data_path) folders += (folders.empty() ? "" : ", ") + d;
      throw ConfigError(file.where, "cannot find the mesh file \"" + file.string() + "\" (searched " + folders + ")" +
                                        kContext);
    }
    try {
      p.mesh = read_obj_mesh(p.mesh_file);
    } catch (const ModelError& e) {
      throw ConfigError(file.where, std::string(e.what()) + kContext);
    }
    p.sweep_radius = read_number(*mesh, "Sweep Sphere Radius", 0);
  }
  return p;
}

}  // namespace motive::plugins::rigid_tire
