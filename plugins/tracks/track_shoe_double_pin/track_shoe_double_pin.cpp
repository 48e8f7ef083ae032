// TrackShoe TrackShoeDoublePin: Chrono::Vehicle's double-pin track shoe
// (ChTrackShoeDoublePin and TrackShoeDoublePin, release 9/10), read from
// Chrono's files as they are: a shoe body ("Shoe": Length L_s, Width W,
// Height, Mass, Inertia) and its connector(s) ("Connector": Radius, Length
// L_c, Width, Mass, Inertia), pitch L_s + L_c.
//
// Frames (plugin_api/subsystem.h): the track assembly gives the shoe frame S
// at the middle of the pitch, x along the belt towards the next shoe, y
// lateral, z into the loop.  As Chrono's Construct: the shoe body's centre at
// x = -L_c/2, the connector's at x = +L_s/2 (with "Topology": "Two
// Connectors", one at y = +W/2 and one at -W/2).  With "One Connector" the
// single body stands for both: twice the connector's mass and inertia, plus
// 2 m_c (W/2)^2 added to its y moment (Chrono adds it there, although two
// bodies at y = +-W/2 would add it about x and z; kept as Chrono).
//
// connect(next, how): as Chrono's Connect1/Connect2, per connector a pin
// between the shoe's front (x = +L_s/2) and the connector's rear
// (-L_c/2), and one between the connector's front (+L_c/2) and the next
// shoe's rear: ideal revolutes about y, or with the assembly's "Bushing
// Data" 6-DOF bushings soft about the pin; with ideal pins, shoe 0's pins are
// a spherical and a universal joint so a closed loop is not over-constrained
// out of its plane (one connector; two connectors need bushings, as Chrono
// asserts).  "RSDA Data" adds a rotational spring-damper at each pin whose
// torque is zero when the two bodies are aligned (Chrono's TrackBendingFunctor
// assumes a zero rest angle between frames aligned with the bodies), so a
// shoe wrapped on a wheel starts with a bending torque, as in Chrono.
//
// Contact: the "Shoe Shapes" on the shoe body (ground contact: terrain only;
// the others: the wheels only); the connectors carry no kernel shape: their
// pin ends (circles of the connector "Radius" at x = +-L_c/2, as wide as the
// connector) are what the sprocket engages (engagement(), Chrono's
// ChSprocketDoublePin contact), with the "Connector Material".
#include "../common/contact_material.h"
#include "../common/shoe_shapes.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kShoe[] = {
    number("Length", "m", "shoe body length along the belt, pin to pin").greater_than(0),
    number("Width", "m", "lateral distance of the two connectors (Two Connectors), the connector pins' spread")
        .greater_than(0),
    number("Height", "m", "thickness across the belt; the pins lie at its middle").greater_than(0),
    number("Mass", "kg", "shoe body mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, shoe axes").greater_than(0),
};
constexpr motive_param kConnector[] = {
    number("Radius", "m", "radius of the connector's pin ends, which the sprocket engages").greater_than(0),
    number("Length", "m", "connector length along the belt, pin to pin").greater_than(0),
    number("Width", "m", "connector width along the pin").greater_than(0),
    number("Mass", "kg", "mass of one connector").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of one connector").greater_than(0),
};
constexpr motive_param kContact[] = {
    object("Connector Material", tracks::kContactMaterialParams, "the connectors' material against the sprocket"),
    array("Shoe Materials", tracks::kContactMaterialParams, "materials of the shoe's shapes"),
    array("Shoe Shapes", tracks::kShoeShapeParams, "the shoe's contact shapes (pads, guide pin)"),
};
constexpr motive_param kParams[] = {
    string("Topology", "\"One Connector\" or \"Two Connectors\"").optional("Two Connectors"),
    object("Shoe", kShoe, "the shoe body"),
    object("Connector", kConnector, "the connector body"),
    vector3("Guide Pin Center", "m", "guide pin contact point (Chrono's detracking control; not used)").optional(),
    object("Contact", kContact, "contact geometry and materials"),
    any("Visualization", "for display: its \"Mesh\" (Chrono's vehicle data folder, the body's frame) is "
        "drawn when the file exists; \"Primitives\" are not (the contact shapes are)").optional(),
};

constexpr const char* kContext = " [TrackShoe TrackShoeDoublePin]";

struct Params {
  bool two_connectors = true;
  double shoe_length = 0.1, shoe_width = 0.28, height = 0.06, shoe_mass = 18;  // m, m, m, kg
  Vec3 shoe_inertia = Vec3::Ones();                                             // kg m^2
  double connector_radius = 0.02, connector_length = 0.05, connector_width = 0.02, connector_mass = 2;
  Vec3 connector_inertia = Vec3::Ones();
  ContactMaterial connector_material;
  std::vector<ContactMaterial> materials;
  std::vector<tracks::ShoeShape> shapes;
};

class TrackShoeDoublePin final : public TrackShoeSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "TrackShoeDoublePin";
  static constexpr const char* kMeaning = "a rigid shoe and one or two connectors, joined by two pins per pitch";
  static std::span<const motive_param> parameters() { return kParams; }

  TrackShoeDoublePin(const ConfigValue& config, const CreateContext& context)
      : TrackShoeSubsystem(read_string(config, "Name", "track_shoe_double_pin")) {
    has_mesh_ = read_visual_mesh(config.find("Visualization"), "Mesh", context.data_path, mesh_);
    if (const ConfigValue* t = config.find("Topology")) {
      if (t->string() == "One Connector")
        p_.two_connectors = false;
      else if (t->string() != "Two Connectors")
        throw ConfigError(t->where, "expected \"One Connector\" or \"Two Connectors\", got " + t->describe() + kContext);
    }
    const ConfigValue& shoe = require(config, "Shoe");
    p_.shoe_length = read_number(shoe, "Length");
    p_.shoe_width = read_number(shoe, "Width");
    p_.height = read_number(shoe, "Height");
    p_.shoe_mass = read_number(shoe, "Mass");
    p_.shoe_inertia = read_vec3(shoe, "Inertia");
    const ConfigValue& c = require(config, "Connector");
    p_.connector_radius = read_number(c, "Radius");
    p_.connector_length = read_number(c, "Length");
    p_.connector_width = read_number(c, "Width");
    p_.connector_mass = read_number(c, "Mass");
    p_.connector_inertia = read_vec3(c, "Inertia");
    const ConfigValue& contact = require(config, "Contact");
    p_.connector_material =
        tracks::read_contact_material(require(contact, "Connector Material"), kContext).material;
    for (const ConfigValue& m : require(contact, "Shoe Materials").elements())
      p_.materials.push_back(tracks::read_contact_material(m, kContext).material);
    if (p_.materials.empty())
      throw ConfigError(require(contact, "Shoe Materials").where, std::string("expected at least one material") + kContext);
    const ConfigValue& shapes = require(contact, "Shoe Shapes");
    for (const ConfigValue& s : shapes.elements())
      p_.shapes.push_back(tracks::read_shoe_shape(s, static_cast<int>(p_.materials.size()), kContext));
    if (p_.shapes.empty()) throw ConfigError(shapes.where, std::string("expected at least one shape") + kContext);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      const Eigen::Isometry3d X_WS = ctx.X_WR();
      const Quat q_WS(X_WS.rotation());
      summary_ = {};
      BodySpec b;
      b.name = name_ + "_shoe";
      b.mass = p_.shoe_mass;
      b.inertia_B = p_.shoe_inertia.asDiagonal();
      b.position_W = X_WS * Vec3(-0.5 * p_.connector_length, 0, 0);
      b.orientation_WB = q_WS;
      shoe_ = sys.add_body(b);
      ++summary_.bodies;
      tracks::add_shoe_shapes(sys, shoe_, name_, p_.shapes, p_.materials);

      connectors_.clear();
      if (p_.two_connectors) {
        for (int side = 0; side < 2; ++side) {
          BodySpec c;
          c.name = name_ + (side == 0 ? "_connector_L" : "_connector_R");
          c.mass = p_.connector_mass;
          c.inertia_B = p_.connector_inertia.asDiagonal();
          c.position_W = X_WS * Vec3(0.5 * p_.shoe_length, (side == 0 ? 0.5 : -0.5) * p_.shoe_width, 0);
          c.orientation_WB = q_WS;
          connectors_.push_back(sys.add_body(c));
        }
      } else {
        // one body for both connectors (Chrono's ONE_CONNECTOR inertia)
        Vec3 inertia = 2 * p_.connector_inertia;
        inertia.y() += 2 * p_.connector_mass * 0.25 * p_.shoe_width * p_.shoe_width;
        BodySpec c;
        c.name = name_ + "_connector";
        c.mass = 2 * p_.connector_mass;
        c.inertia_B = inertia.asDiagonal();
        c.position_W = X_WS * Vec3(0.5 * p_.shoe_length, 0, 0);
        c.orientation_WB = q_WS;
        connectors_.push_back(sys.add_body(c));
      }
      summary_.bodies += static_cast<int>(connectors_.size());
    });
  }

  Status connect(const TrackShoeSubsystem& next, const TrackShoeConnection& how, System& sys) noexcept override {
    return guarded([&] {
      if (shoe_.index < 0) throw std::runtime_error(name_ + ": connect before initialize" + kContext);
      const BodyId other = next.body();
      if (other.index < 0 || other.index >= sys.num_bodies())
        throw std::runtime_error(name_ + ": the next shoe has no body" + kContext);
      if (p_.two_connectors && !how.bushings)
        throw std::runtime_error(name_ + ": \"Two Connectors\" needs the track assembly's \"Bushing Data\" (ideal "
                                 "pins on both sides over-constrain the chain; Chrono asserts it too)" +
                                 kContext);
      const BodyKinematics& s = sys.body(shoe_);
      const bool relaxed = !how.bushings && how.shoe_index == 0;
      for (std::size_t k = 0; k < connectors_.size(); ++k) {
        const std::string tag = connectors_.size() == 1 ? "" : (k == 0 ? "_L" : "_R");
        const double y = connectors_.size() == 1 ? 0.0 : (k == 0 ? 0.5 : -0.5) * p_.shoe_width;
        const BodyKinematics& c = sys.body(connectors_[k]);
        const Vec3 pin_W = s.p_W + s.R_WB * Vec3(0.5 * p_.shoe_length, y, 0);
        const Vec3 cpin_W = c.p_W + c.R_WB * Vec3(0.5 * p_.connector_length, 0, 0);
        // the shoe's front pin
        if (relaxed)
          sys.add_spherical(name_ + "_pin" + tag, shoe_, connectors_[k], Frame{pin_W, Mat3::Identity()});
        else
          add_pin(sys, name_ + "_pin" + tag, shoe_, connectors_[k], pin_W, how);
        // the connector's front pin, on the next shoe
        if (relaxed) {
          Mat3 R;  // a cross about the belt's normal and the pin (Chrono's universal)
          R.col(0) = c.R_WB.col(2);
          R.col(1) = c.R_WB.col(1);
          R.col(2) = R.col(0).cross(R.col(1));
          sys.add_universal(name_ + "_cpin" + tag, connectors_[k], other, Frame{cpin_W, R});
        } else {
          add_pin(sys, name_ + "_cpin" + tag, connectors_[k], other, cpin_W, how);
        }
        if (how.bushings)
          summary_.forces += 2;
        else
          summary_.joints += 2;
        if (how.rsda) {
          add_bending(sys, name_ + "_rsda_pin" + tag, shoe_, connectors_[k], pin_W, how);
          add_bending(sys, name_ + "_rsda_cpin" + tag, connectors_[k], other, cpin_W, how);
          summary_.forces += 2;
        }
      }
    });
  }

  SprocketEngagement engagement() const noexcept override {
    SprocketEngagement e;
    e.material = p_.connector_material;
    for (std::size_t k = 0; k < connectors_.size(); ++k) {
      // one connector body carries both sides' pin ends (Chrono offsets its
      // contact frames by +-W/2)
      const std::vector<double> ys =
          connectors_.size() == 1 ? std::vector<double>{0.5 * p_.shoe_width, -0.5 * p_.shoe_width}
                                  : std::vector<double>{0.0};
      for (double y : ys)
        for (double x : {0.5 * p_.connector_length, -0.5 * p_.connector_length}) {
          TrackPin pin;
          pin.body = connectors_[k];
          pin.center_B = Vec3(x, y, 0);
          pin.radius = p_.connector_radius;
          pin.half_length = 0.5 * p_.connector_width;
          e.pins.push_back(pin);
        }
    }
    return e;
  }

  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  double pitch() const noexcept override { return p_.shoe_length + p_.connector_length; }
  double height() const noexcept override { return p_.height; }
  BodyId body() const noexcept override { return shoe_; }
  // the file's "Visualization" "Mesh" on the shoe body (Chrono draws it in the
  // body's frame); the replay skips it with a warning when the file is absent
  std::vector<VisualMesh> visual_meshes() const override {
    if (!has_mesh_ || shoe_.index < 0) return {};
    VisualMesh m = mesh_;
    m.body = shoe_;
    return {m};
  }

 private:
  // A pin between a (rear) and c (front) at pin_W about a's y axis: an ideal
  // revolute, or a bushing in a's axes (Chrono's ChJoint REVOLUTE with
  // bushing data: linear stiffness on every axis, rotational about x and z,
  // the "DOF" stiffness about the pin).
  static void add_pin(System& sys, const std::string& name, BodyId a, BodyId c, const Vec3& pin_W,
                      const TrackShoeConnection& how) {
    const Mat3& R_WA = sys.body(a).R_WB;
    if (how.bushings) {
      BushingSpec s;
      s.name = name + "_bushing";
      s.body_A = a;
      s.body_C = c;
      s.frame = Frame{pin_W, R_WA};
      s.stiffness << how.stiffness_linear, how.stiffness_linear, how.stiffness_linear, how.stiffness_rotational,
          how.stiffness_pin, how.stiffness_rotational;
      s.damping << how.damping_linear, how.damping_linear, how.damping_linear, how.damping_rotational,
          how.damping_pin, how.damping_rotational;
      sys.add_bushing(s);
    } else {
      sys.add_revolute(name, a, c, frame_from_z_axis(pin_W, R_WA.col(1)));
    }
  }
  // The belt's bending spring about the pin, zero torque with a and c
  // aligned: the kernel measures from the assembled pose, so the free angle
  // is minus the assembled angle of c's x from a's x about the pin.
  static void add_bending(System& sys, const std::string& name, BodyId a, BodyId c, const Vec3& pin_W,
                          const TrackShoeConnection& how) {
    RotationalSpringDamperSpec r;
    r.name = name;
    r.body_A = a;
    r.body_C = c;
    r.frame = frame_from_z_axis(pin_W, sys.body(a).R_WB.col(1));
    r.stiffness = how.rsda_stiffness;
    r.damping = how.rsda_damping;
    const Vec3 z = r.frame.z_W();
    const Vec3 x_A = sys.body(a).R_WB.col(0), x_C = sys.body(c).R_WB.col(0);
    const Vec3 xa = (x_A - x_A.dot(z) * z).normalized(), xc = (x_C - x_C.dot(z) * z).normalized();
    r.free_angle = -std::atan2(xa.cross(xc).dot(z), xa.dot(xc));
    sys.add_rotational_spring_damper(r);
  }

  Params p_;
  BodyId shoe_{-1};
  bool has_mesh_ = false;  // "Visualization" names a "Mesh"
  VisualMesh mesh_;
  std::vector<BodyId> connectors_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_shoe_double_pin", "0.1.0", motive::plugins::TrackShoeDoublePin)
