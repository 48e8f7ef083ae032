// TrackShoe TrackShoeSinglePin: Chrono::Vehicle's single-pin track shoe
// (ChTrackShoeSinglePin and TrackShoeSinglePin, release 9/10), read from
// Chrono's files as they are.
//
// One body of the file's "Shoe" mass and inertia at the pose the track
// assembly gives (plugin_api/subsystem.h: x along the belt towards the next
// shoe, y lateral, z into the loop).  Its pins are at x = +-Pitch/2; the
// front pin joins the next shoe's rear pin (connect): an ideal revolute
// about y, or, with the assembly's "Bushing Data", a 6-DOF bushing that is
// soft about the pin, plus an optional rotational spring-damper about the
// pin ("RSDA Data", the belt's bending stiffness).  As Chrono, shoes 0 and 1
// of a closed chain of ideal pins join with a spherical and a universal
// joint instead, so the loop is not over-constrained out of its plane.
//
// Contact: each "Shoe Shapes" entry becomes a kernel shape; those marked
// "Ground Contact" touch the terrain only, the others the running gear's
// wheels only (contact filters of subsystem.h).  The "Cylinder Shape" pins
// at "Front Offset" and "Rear Offset" are what the sprocket engages
// (engagement()), with the "Cylinder Material".
#include "../common/contact_material.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kShoe[] = {
    number("Height", "m", "thickness across the belt; the pins lie at its middle").greater_than(0),
    number("Pitch", "m", "pin to pin").greater_than(0),
    number("Mass", "kg", "shoe mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, shoe axes (x along the belt, y the pin)")
        .greater_than(0),
};
constexpr motive_param kCylinderShape[] = {
    number("Radius", "m", "radius of the pins the sprocket engages").greater_than(0),
    number("Front Offset", "m", "x of the front pin on the shoe"),
    number("Rear Offset", "m", "x of the rear pin on the shoe"),
};
constexpr motive_param kShape[] = {
    string("Type", "BOX, CYLINDER or SPHERE (HULL and MESH: not supported yet)"),
    boolean("Ground Contact", "touches the terrain (else the wheels only)").optional("false"),
    vector3("Location", "m", "shape centre on the shoe").optional("[0, 0, 0]"),
    quaternion("Orientation", "BOX: rotation on the shoe").optional("[1, 0, 0, 0]"),
    vector3("Dimensions", "m", "BOX: full lengths along its axes").optional(),
    vector3("Axis", "", "CYLINDER: its axis on the shoe").optional(),
    number("Radius", "m", "CYLINDER, SPHERE: radius").optional().greater_than(0),
    number("Length", "m", "CYLINDER: full length").optional().greater_than(0),
    string("Filename", "HULL, MESH: geometry file (not supported yet)").optional(),
    number("Contact Radius", "m", "MESH: contact radius (not supported yet)").optional(),
    integer("Material Index", "index in Shoe Materials").at_least(0),
};
constexpr motive_param kContact[] = {
    object("Cylinder Material", tracks::kContactMaterialParams, "the pins' material against the sprocket"),
    object("Cylinder Shape", kCylinderShape, "the pins the sprocket engages"),
    array("Shoe Materials", tracks::kContactMaterialParams, "materials of the shoe's shapes"),
    array("Shoe Shapes", kShape, "the shoe's contact shapes (pads, guide pin)"),
};
constexpr motive_param kParams[] = {
    object("Shoe", kShoe, "the shoe body"),
    vector3("Guide Pin Center", "m", "guide pin point the sprocket's plates stop sideways (lateral backlash)")
        .optional("none"),
    object("Contact", kContact, "contact geometry and materials"),
    any("Visualization", "for display: its \"Mesh\" (Chrono's vehicle data folder, the body's frame) is "
        "drawn when the file exists; \"Primitives\" are not (the contact shapes are)").optional(),
};

constexpr const char* kContext = " [TrackShoe TrackShoeSinglePin]";

struct ShapeParams {
  ContactShape shape;
  int material = 0;
  bool ground = false;
};

struct Params {
  double height = 0.06, pitch = 0.154, mass = 18;  // m, m, kg
  Vec3 inertia = Vec3::Ones();                     // kg m^2
  double pin_radius = 0.015, front_pin = 0.05, rear_pin = -0.05;  // m
  double pin_half_length = 0.1;                    // m, half the shoe's contact width
  bool has_guide = false;
  Vec3 guide_center = Vec3::Zero();                // m, Chrono's lateral contact point
  ContactMaterial pin_material;
  std::vector<ContactMaterial> materials;
  std::vector<ShapeParams> shapes;
};

ConfigError error_at(const ConfigValue& node, const std::string& key, const std::string& message) {
  const ConfigValue* v = node.find(key);
  return ConfigError(v ? v->where : node.where, message + kContext);
}

ShapeParams read_shape(const ConfigValue& s, int num_materials) {
  ShapeParams out;
  const std::string type = read_string(s, "Type", "");
  out.ground = read_bool(s, "Ground Contact", false);
  const Vec3 location = read_vec3(s, "Location", Vec3::Zero());
  const ConfigValue& index = require(s, "Material Index");
  out.material = static_cast<int>(index.number);
  if (!index.integral || out.material < 0 || out.material >= num_materials)
    throw ConfigError(index.where, "expected an index into Shoe Materials (0 to " + std::to_string(num_materials - 1) +
                                       "), got " + index.describe() + kContext);
  auto positive = [&](const std::string& key) {
    if (!s.find(key)) throw error_at(s, key, "a " + type + " shape needs \"" + key + "\"");
    const double x = read_number(s, key);
    if (!(std::isfinite(x) && x > 0)) throw error_at(s, key, "expected a number > 0 m, got " + require(s, key).describe());
    return x;
  };
  if (type == "BOX") {
    if (!s.find("Dimensions")) throw error_at(s, "Type", "a BOX shape needs \"Dimensions\"");
    const Vec3 d = read_vec3(s, "Dimensions");
    if (!(d.minCoeff() > 0) || !d.allFinite())
      throw error_at(s, "Dimensions", "expected three lengths > 0 m, got " + require(s, "Dimensions").describe());
    out.shape = ContactShape::box(d / 2);
    out.shape.R_BS = read_quat(s, "Orientation", Quat::Identity()).toRotationMatrix();
  } else if (type == "CYLINDER") {
    if (!s.find("Axis")) throw error_at(s, "Type", "a CYLINDER shape needs \"Axis\"");
    const Vec3 axis = read_vec3(s, "Axis");
    if (!(axis.norm() > 0) || !axis.allFinite())
      throw error_at(s, "Axis", "expected a non-zero axis, got " + require(s, "Axis").describe());
    out.shape = ContactShape::cylinder(positive("Radius"), positive("Length") / 2);
    // the kernel's cylinder lies along z_S
    out.shape.R_BS = Quat::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
  } else if (type == "SPHERE") {
    out.shape = ContactShape::sphere(positive("Radius"));
  } else if (type == "HULL" || type == "MESH") {
    throw error_at(s, "Type", "shoe shapes of type " + type + " are not supported yet (use BOX, CYLINDER or SPHERE)");
  } else {
    throw error_at(s, "Type", "expected BOX, CYLINDER or SPHERE, got \"" + type + "\"");
  }
  out.shape.p_BS = location;
  return out;
}

// Half the shoe's lateral extent over its shapes: how far along the pin a
// sprocket tooth can meet it.
double lateral_half_extent(const std::vector<ShapeParams>& shapes) {
  double h = 0;
  for (const ShapeParams& s : shapes) {
    const ContactShape& c = s.shape;
    double r = c.radius;
    if (c.kind == ShapeKind::Box) r = (c.R_BS.cwiseAbs() * c.half_extents).y();
    if (c.kind == ShapeKind::Cylinder) r = std::abs(c.R_BS(1, 2)) * c.half_length + c.radius;
    h = std::max(h, std::abs(c.p_BS.y()) + r);
  }
  return h;
}

class TrackShoeSinglePin final : public TrackShoeSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "TrackShoeSinglePin";
  static constexpr const char* kMeaning = "a rigid shoe joined to the next by one pin";
  static std::span<const motive_param> parameters() { return kParams; }

  TrackShoeSinglePin(const ConfigValue& config, const CreateContext& context)
      : TrackShoeSubsystem(read_string(config, "Name", "track_shoe_single_pin")) {
    has_mesh_ = read_visual_mesh(config.find("Visualization"), "Mesh", context.data_path, mesh_);
    const ConfigValue& shoe = require(config, "Shoe");
    p_.height = read_number(shoe, "Height");
    p_.pitch = read_number(shoe, "Pitch");
    p_.mass = read_number(shoe, "Mass");
    p_.inertia = read_vec3(shoe, "Inertia");
    const ConfigValue& contact = require(config, "Contact");
    p_.pin_material = tracks::read_contact_material(require(contact, "Cylinder Material"), kContext).material;
    const ConfigValue& cyl = require(contact, "Cylinder Shape");
    p_.pin_radius = read_number(cyl, "Radius");
    p_.front_pin = read_number(cyl, "Front Offset");
    p_.rear_pin = read_number(cyl, "Rear Offset");
    if (!(p_.front_pin > p_.rear_pin))
      throw error_at(cyl, "Front Offset", "expected the front pin ahead of the rear pin (Front Offset > Rear Offset = " +
                                              std::to_string(p_.rear_pin) + " m)");
    for (const ConfigValue& m : require(contact, "Shoe Materials").elements())
      p_.materials.push_back(tracks::read_contact_material(m, kContext).material);
    if (p_.materials.empty()) throw error_at(contact, "Shoe Materials", "expected at least one material");
    const ConfigValue& shapes = require(contact, "Shoe Shapes");
    for (const ConfigValue& s : shapes.elements()) p_.shapes.push_back(read_shape(s, static_cast<int>(p_.materials.size())));
    if (p_.shapes.empty()) throw error_at(contact, "Shoe Shapes", "expected at least one shape");
    p_.pin_half_length = lateral_half_extent(p_.shapes);
    if (config.find("Guide Pin Center")) {
      p_.has_guide = true;
      p_.guide_center = read_vec3(config, "Guide Pin Center");
    }
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      const Eigen::Isometry3d X_WS = ctx.X_WR();
      BodySpec b;
      b.name = name_ + "_shoe";
      b.mass = p_.mass;
      b.inertia_B = p_.inertia.asDiagonal();
      b.position_W = X_WS.translation();
      b.orientation_WB = Quat(X_WS.rotation());
      body_ = sys.add_body(b);
      summary_ = {};
      summary_.bodies = 1;
      int k = 0;
      for (const ShapeParams& s : p_.shapes) {
        ContactShapeSpec spec;
        spec.name = name_ + "_shape" + std::to_string(k++);
        spec.body = body_;
        spec.shape = s.shape;
        spec.material = p_.materials[s.material];
        spec.group = kContactGroupTrackShoe;
        spec.mask = s.ground ? kContactMaskShoeGround : kContactMaskShoeWheel;
        sys.add_contact_shape(spec);
      }
    });
  }

  Status connect(const TrackShoeSubsystem& next, const TrackShoeConnection& how, System& sys) noexcept override {
    return guarded([&] {
      if (body_.index < 0) throw std::runtime_error(name_ + ": connect before initialize");
      const BodyId other = next.body();
      if (other.index < 0 || other.index >= sys.num_bodies()) throw std::runtime_error(name_ + ": the next shoe has no body");
      const BodyKinematics& k = sys.body(body_);
      const Vec3 pin_W = k.p_W + k.R_WB * Vec3(p_.pitch / 2, 0, 0);
      const Vec3 axis_W = k.R_WB.col(1);
      const std::string n = name_ + "_pin";
      if (how.bushings) {
        // soft about the pin (Chrono's ChJoint of type REVOLUTE with bushing
        // data: stiff along every axis, the pin's rotation the free one)
        BushingSpec s;
        s.name = n + "_bushing";
        s.body_A = body_;
        s.body_C = other;
        s.frame.origin_W = pin_W;
        s.frame.R_WF = k.R_WB;
        s.stiffness << how.stiffness_linear, how.stiffness_linear, how.stiffness_linear, how.stiffness_rotational,
            how.stiffness_pin, how.stiffness_rotational;
        s.damping << how.damping_linear, how.damping_linear, how.damping_linear, how.damping_rotational,
            how.damping_pin, how.damping_rotational;
        sys.add_bushing(s);
        ++summary_.forces;
      } else if (how.shoe_index == 0) {
        sys.add_spherical(n + "_spherical", body_, other, Frame{pin_W, Mat3::Identity()});
        ++summary_.joints;
      } else if (how.shoe_index == 1) {
        // a cross about the pin and the belt's normal (Chrono's universal)
        Mat3 R;
        R.col(0) = k.R_WB.col(2);
        R.col(1) = axis_W;
        R.col(2) = R.col(0).cross(R.col(1));
        sys.add_universal(n + "_universal", body_, other, Frame{pin_W, R});
        ++summary_.joints;
      } else {
        sys.add_revolute(n, body_, other, frame_from_z_axis(pin_W, axis_W));
        ++summary_.joints;
      }
      if (how.rsda) {
        RotationalSpringDamperSpec r;
        r.name = n + "_rsda";
        r.body_A = body_;
        r.body_C = other;
        r.frame = frame_from_z_axis(pin_W, axis_W);
        r.stiffness = how.rsda_stiffness;
        r.damping = how.rsda_damping;
        // zero torque in the assembled pose (Chrono's default rest angle is
        // that of the frames at initialization)
        const Vec3 x_A = k.R_WB.col(0), x_C = sys.body(other).R_WB.col(0);
        const Vec3 z = r.frame.z_W();
        const Vec3 xa = (x_A - x_A.dot(z) * z).normalized(), xc = (x_C - x_C.dot(z) * z).normalized();
        r.free_angle = std::atan2(xa.cross(xc).dot(z), xa.dot(xc));
        sys.add_rotational_spring_damper(r);
        ++summary_.forces;
      }
    });
  }

  SprocketEngagement engagement() const noexcept override {
    SprocketEngagement e;
    e.material = p_.pin_material;
    if (p_.has_guide) {
      e.guide_body = body_;
      e.guide_point_B = p_.guide_center;
    }
    for (double x : {p_.front_pin, p_.rear_pin}) {
      TrackPin pin;
      pin.body = body_;
      pin.center_B = Vec3(x, 0, 0);
      pin.radius = p_.pin_radius;
      pin.half_length = p_.pin_half_length;
      e.pins.push_back(pin);
    }
    return e;
  }

  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  double pitch() const noexcept override { return p_.pitch; }
  double height() const noexcept override { return p_.height; }
  BodyId body() const noexcept override { return body_; }
  // the file's "Visualization" "Mesh" on the shoe body (Chrono draws it in the
  // body's frame); the replay skips it with a warning when the file is absent
  std::vector<VisualMesh> visual_meshes() const override {
    if (!has_mesh_ || body_.index < 0) return {};
    VisualMesh m = mesh_;
    m.body = body_;
    return {m};
  }

 private:
  Params p_;
  BodyId body_{-1};
  bool has_mesh_ = false;  // "Visualization" names a "Mesh"
  VisualMesh mesh_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_shoe_single_pin", "0.1.0", motive::plugins::TrackShoeSinglePin)
