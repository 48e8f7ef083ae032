#include "shoe_shapes.h"

#include <cmath>

namespace motive::plugins::tracks {

namespace {

ConfigError error_at(const ConfigValue& node, const std::string& key, const std::string& message,
                     const std::string& context) {
  const ConfigValue* v = node.find(key);
  return ConfigError(v ? v->where : node.where, message + context);
}

}  // namespace

ShoeShape read_shoe_shape(const ConfigValue& s, int num_materials, const std::string& context) {
  ShoeShape out;
  const std::string type = read_string(s, "Type", "");
  out.ground = read_bool(s, "Ground Contact", false);
  const ConfigValue& index = require(s, "Material Index");
  out.material = static_cast<int>(index.number);
  if (!index.integral || out.material < 0 || out.material >= num_materials)
    throw ConfigError(index.where, "expected an index into Shoe Materials (0 to " + std::to_string(num_materials - 1) +
                                       "), got " + index.describe() + context);
  const auto positive = [&](const std::string& key) {
    if (!s.find(key)) throw error_at(s, "Type", "a " + type + " shape needs \"" + key + "\"", context);
    const double x = read_number(s, key);
    if (!(std::isfinite(x) && x > 0))
      throw error_at(s, key, "expected a number > 0 m, got " + require(s, key).describe(), context);
    return x;
  };
  if (type == "BOX") {
    if (!s.find("Dimensions")) throw error_at(s, "Type", "a BOX shape needs \"Dimensions\"", context);
    const Vec3 d = read_vec3(s, "Dimensions");
    if (!(d.minCoeff() > 0) || !d.allFinite())
      throw error_at(s, "Dimensions", "expected three lengths > 0 m, got " + require(s, "Dimensions").describe(),
                     context);
    out.shape = ContactShape::box(d / 2);
    out.shape.R_BS = read_quat(s, "Orientation", Quat::Identity()).normalized().toRotationMatrix();
  } else if (type == "CYLINDER") {
    if (!s.find("Axis")) throw error_at(s, "Type", "a CYLINDER shape needs \"Axis\"", context);
    const Vec3 axis = read_vec3(s, "Axis");
    if (!(axis.norm() > 0) || !axis.allFinite())
      throw error_at(s, "Axis", "expected a non-zero axis, got " + require(s, "Axis").describe(), context);
    out.shape = ContactShape::cylinder(positive("Radius"), positive("Length") / 2);
    // the kernel's cylinder lies along z_S
    out.shape.R_BS = Quat::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
  } else if (type == "SPHERE") {
    out.shape = ContactShape::sphere(positive("Radius"));
  } else if (type == "HULL" || type == "MESH") {
    throw error_at(s, "Type", "shoe shapes of type " + type + " are not supported yet (use BOX, CYLINDER or SPHERE)",
                   context);
  } else {
    throw error_at(s, "Type", "expected BOX, CYLINDER or SPHERE, got \"" + type + "\"", context);
  }
  out.shape.p_BS = read_vec3(s, "Location", Vec3::Zero());
  return out;
}

int add_shoe_shapes(System& system, BodyId body, const std::string& name, const std::vector<ShoeShape>& shapes,
                    const std::vector<ContactMaterial>& materials) {
  int k = 0;
  for (const ShoeShape& s : shapes) {
    ContactShapeSpec spec;
    spec.name = name + "_shape" + std::to_string(k++);
    spec.body = body;
    spec.shape = s.shape;
    spec.material = materials.at(static_cast<std::size_t>(s.material));
    spec.group = kContactGroupTrackShoe;
    spec.mask = s.ground ? kContactMaskShoeGround : kContactMaskShoeWheel;
    system.add_contact_shape(spec);
  }
  return k;
}

void add_shoe_box(System& system, BodyId body, const std::string& name, const Vec3& dimensions, const Vec3& p_BS,
                  const ContactMaterial& material, std::uint32_t mask) {
  ContactShapeSpec spec;
  spec.name = name;
  spec.body = body;
  spec.shape = ContactShape::box(dimensions / 2);
  spec.shape.p_BS = p_BS;
  spec.material = material;
  spec.group = kContactGroupTrackShoe;
  spec.mask = mask;
  system.add_contact_shape(spec);
}

}  // namespace motive::plugins::tracks
