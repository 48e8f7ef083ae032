#include "generic_wheeled_suspension.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace motive::plugins {

namespace {

using namespace motive::param;
using Gws = GenericWheeledSuspension;

constexpr motive_param kSpindleParams[] = {
    any("Attachment Body", "the body the spindle turns on: a body name, [name, \"Left\"|\"Right\"] or \"Chassis\""),
    number("Mass", "kg", "mass of the spindle").greater_than(0),
    vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    number("Width", "m", "for display only").optional(),
};

constexpr motive_param kBodyParams[] = {
    string("Name", "the body's name, unique in the file"),
    boolean("Mirrored", "true: given for the left side and built on both"),
    vector3("Position", "m", "centre of mass (and body frame origin), suspension frame"),
    quaternion("Rotation", "body axes in the suspension frame [e0, e1, e2, e3]"),
    number("Mass", "kg", "mass of the body").greater_than(0),
    vector3("Moments of Inertia", "kg m^2", "Ixx, Iyy, Izz about the centre, body axes").at_least(0),
    vector3("Products of Inertia", "kg m^2", "Ixy, Ixz, Iyz about the centre, body axes").optional("[0, 0, 0]"),
    any("Visualization", "display only, ignored").optional(),
    any("Contact", "collision shapes, ignored").optional(),
};

constexpr motive_param kJointParams[] = {
    string("Name", "the joint's name"),
    string("Type", "Revolute, Spherical, Universal, Lock, Point Plane or Point Line"),
    boolean("Mirrored", "true: given for the left side and built on both"),
    any("Body1", "first body: a body name, [name, side], \"Chassis\" or \"Steering\""),
    any("Body2", "second body, as Body1"),
    vector3("Position", "m", "joint frame origin, suspension frame"),
    quaternion("Rotation", "joint frame axes in the suspension frame [e0, e1, e2, e3]"),
};

constexpr motive_param kDistanceParams[] = {
    string("Name", "the constraint's name"),
    boolean("Mirrored", "true: given for the left side and built on both"),
    any("Body1", "first body"),
    any("Body2", "second body"),
    vector3("Point1", "m", "point on Body1, suspension frame"),
    vector3("Point2", "m", "point on Body2, suspension frame"),
};

constexpr motive_param kTsdaParams[] = {
    string("Name", "the element's name"),
    boolean("Mirrored", "true: given for the left side and built on both"),
    any("Body1", "first body"),
    any("Body2", "second body"),
    vector3("Point1", "m", "end on Body1, suspension frame"),
    vector3("Point2", "m", "end on Body2, suspension frame"),
    MOTIVE_WISHBONE_TSDA_LAWS,
    number("Degressivity Compression", "s/m", "with both: degressive damper c v / (1 - d_c v) in compression")
        .at_least(0)
        .optional(),
    number("Degressivity Expansion", "s/m", "with both: degressive damper c v / (1 + d_e v) in extension")
        .at_least(0)
        .optional(),
    any("Visualization", "display only, ignored").optional(),
};

constexpr motive_param kRsdaParams[] = {
    string("Name", "the element's name"),
    boolean("Mirrored", "true: given for the left side and built on both"),
    any("Body1", "first body"),
    any("Body2", "second body (its angle about the axis from Body1's, 0 at assembly)"),
    vector3("Position", "m", "a point of the axis, suspension frame"),
    vector3("Axis", "", "rotation axis, suspension frame (normalized)"),
    number("Free Angle", "rad", "angle at which the spring torque is zero").optional("0"),
    number("Spring Coefficient", "N m/rad", "linear stiffness").at_least(0).optional(),
    table("Spring Curve Data", "rad -> N m", "torque vs angle from the free angle").optional(),
    number("Damping Coefficient", "N m s/rad", "linear damping").at_least(0).optional(),
    table("Damping Curve Data", "rad/s -> N m", "torque vs angular rate").optional(),
    number("Preload", "N m", "torque turning Body2 positively about the axis").optional("0"),
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    boolean("Vehicle-Frame Inertia", "only false (inertias in body axes), as Chrono supports").optional("false"),
    boolean("Independent", "true: independent suspension (the file then names its Antiroll Body)"),
    boolean("Steerable", "true: \"Steering\" names the steering link"),
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier"),
    array("Bodies", kBodyParams, "the suspension's bodies").optional("none"),
    array("Joints", kJointParams, "ideal joints between bodies").optional("none"),
    array("Distance Constraints", kDistanceParams, "massless links keeping two points apart").optional("none"),
    array("TSDAs", kTsdaParams, "translational spring-damper-actuators").optional("none"),
    array("RSDAs", kRsdaParams, "rotational spring-damper-actuators").optional("none"),
    any("Antiroll Body", "the body an anti-roll bar's droplink attaches to (\"\": the spindle's attachment body)")
        .optional(),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// Chrono's body identifier: a name, or [name, "Left"|"Right"].
Gws::BodyRef read_ref(const ConfigValue& v) {
  Gws::BodyRef r;
  std::string name;
  if (v.is_string()) {
    name = v.string();
  } else if (v.is_array() && v.elements().size() == 2 && v.elements()[0].is_string() && v.elements()[1].is_string()) {
    name = v.elements()[0].string();
    const std::string& side = v.elements()[1].string();
    if (side == "Left")
      r.side = 0;
    else if (side == "Right")
      r.side = 1;
    else
      throw ConfigError(v.elements()[1].where, "expected \"Left\" or \"Right\", got \"" + side + "\"");
  } else {
    throw ConfigError(v.where, "expected a body name or [name, \"Left\"|\"Right\"], got " + v.describe());
  }
  if (name == "Chassis") {
    r.kind = Gws::BodyRef::Kind::Chassis;
  } else if (name == "Steering") {
    r.kind = Gws::BodyRef::Kind::Steering;
  } else if (name == "Subchassis") {
    r.kind = Gws::BodyRef::Kind::Subchassis;
  } else {
    r.kind = Gws::BodyRef::Kind::Part;
    r.name = name;
  }
  return r;
}

Gws::JointType read_joint_type(const ConfigValue& joint) {
  const ConfigValue& t = require(joint, "Type");
  const std::string& s = t.string();
  if (s == "Revolute") return Gws::JointType::Revolute;
  if (s == "Spherical") return Gws::JointType::Spherical;
  if (s == "Universal") return Gws::JointType::Universal;
  if (s == "Lock") return Gws::JointType::Lock;
  if (s == "Point Plane") return Gws::JointType::PointPlane;
  if (s == "Point Line") return Gws::JointType::PointLine;
  // Chrono turns an unknown type into a lock silently; Motive refuses it
  throw ConfigError(t.where, "unknown joint type: expected Revolute, Spherical, Universal, Lock, Point Plane or "
                             "Point Line, got " + t.describe());
}

// A copy of a TSDA node with its points under the keys the shared TSDA
// readers expect ("Location Chassis" for Point1, "Location Other" for
// Point2), so the laws are read by the same code as DoubleWishbone's.
ConfigValue with_location_keys(const ConfigValue& node) {
  ConfigValue copy = node;
  copy.mutable_members().emplace_back("Location Chassis", require(node, "Point1"));
  copy.mutable_members().emplace_back("Location Other", require(node, "Point2"));
  return copy;
}

const std::vector<ConfigValue>& list(const ConfigValue& config, const char* key) {
  static const std::vector<ConfigValue> none;
  const ConfigValue* v = config.find(key);
  return v && v->is_array() ? v->elements() : none;
}

Mat3 rotation(const ConfigValue& node, const std::string& key) {
  return read_quat(node, key, Quat::Identity()).toRotationMatrix();
}

}  // namespace

std::span<const motive_param> GenericWheeledSuspension::parameters() { return kParams; }

GenericWheeledSuspension::GenericWheeledSuspension(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "generic_wheeled_suspension")) {
  Params& p = params_;
  if (read_bool(config, "Vehicle-Frame Inertia", false))
    throw ConfigError(require(config, "Vehicle-Frame Inertia").where,
                      "only false is supported (Chrono's template reads inertias in body axes)");
  p.steerable = read_bool(config, "Steerable", false);
  p.independent = read_bool(config, "Independent", true);
  constexpr double kDegree = 3.14159265358979323846 / 180;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  const ConfigValue& spindle = require(config, "Spindle");
  p.spindle.mass = read_number(spindle, "Mass");
  p.spindle.p_RBo_R = read_vec3(spindle, "COM");
  p.spindle.inertia = wishbone::read_inertia(spindle, "Inertia", "");
  if (!(p.spindle.p_RBo_R.y() > 0))
    throw ConfigError(require(spindle, "COM").where,
                      "expected a left-side point (y > 0 m), got " + format(p.spindle.p_RBo_R));
  p.spindle_attachment = read_ref(require(spindle, "Attachment Body"));
  if (const ConfigValue* a = config.find("Antiroll Body"); a && !(a->is_string() && a->string().empty()))
    p.antiroll = read_ref(*a);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");

  // bodies: unique names
  std::set<std::string> names;
  for (const ConfigValue& b : list(config, "Bodies")) {
    Part part;
    part.name = read_string(b, "Name", "");
    if (part.name.empty() || part.name == "Chassis" || part.name == "Steering" || part.name == "Subchassis")
      throw ConfigError(require(b, "Name").where, "expected a body name other than \"\", Chassis, Steering or "
                                                  "Subchassis, got \"" + part.name + "\"");
    if (!names.insert(part.name).second)
      throw ConfigError(require(b, "Name").where, "a second body named \"" + part.name + "\"");
    part.mirrored = read_bool(b, "Mirrored", false);
    part.p_R = read_vec3(b, "Position");
    part.R_RB = rotation(b, "Rotation");
    part.mass = read_number(b, "Mass");
    part.inertia = wishbone::read_inertia(b, "Moments of Inertia", "Products of Inertia");
    if (part.mirrored && !(part.p_R.y() > 0))
      throw ConfigError(require(b, "Position").where,
                        "a mirrored body must lie on the left (y > 0 m), got " + format(part.p_R));
    p.parts.push_back(part);
  }

  // every body an element names must exist, and an unmirrored element must
  // say which side of a mirrored body it means
  const auto check_ref = [&](const ConfigValue& element, const char* key, bool mirrored) {
    const ConfigValue& v = require(element, key);
    BodyRef r = read_ref(v);
    if (r.kind != BodyRef::Kind::Part) return r;
    const Part* found = nullptr;
    for (const Part& q : p.parts)
      if (q.name == r.name) found = &q;
    if (!found) {
      std::string known;
      for (const Part& q : p.parts) known += (known.empty() ? "" : ", ") + q.name;
      throw ConfigError(v.where, "unknown body \"" + r.name + "\": expected Chassis, Steering or one of the file's "
                                 "bodies (" + known + ")");
    }
    if (!found->mirrored) r.side = -1;
    if (found->mirrored && r.side < 0 && !mirrored)
      throw ConfigError(v.where, "\"" + r.name + "\" is mirrored: an unmirrored element must name its side, [\"" +
                                     r.name + "\", \"Left\"] or [\"" + r.name + "\", \"Right\"]");
    return r;
  };
  p.spindle_attachment = check_ref(spindle, "Attachment Body", true);
  if (p.antiroll) p.antiroll = check_ref(config, "Antiroll Body", true);

  for (const ConfigValue& j : list(config, "Joints")) {
    Joint joint;
    joint.name = read_string(j, "Name", "joint");
    joint.mirrored = read_bool(j, "Mirrored", false);
    joint.type = read_joint_type(j);
    joint.body1 = check_ref(j, "Body1", joint.mirrored);
    joint.body2 = check_ref(j, "Body2", joint.mirrored);
    joint.p_R = read_vec3(j, "Position");
    joint.R_RJ = rotation(j, "Rotation");
    if (j.find("Bushing Data"))
      throw ConfigError(require(j, "Bushing Data").where, "bushings in GenericWheeledSuspension are not supported yet");
    p.joints.push_back(joint);
  }
  for (const ConfigValue& d : list(config, "Distance Constraints")) {
    Distance dist;
    dist.name = read_string(d, "Name", "distance");
    dist.mirrored = read_bool(d, "Mirrored", false);
    dist.body1 = check_ref(d, "Body1", dist.mirrored);
    dist.body2 = check_ref(d, "Body2", dist.mirrored);
    dist.p1_R = read_vec3(d, "Point1");
    dist.p2_R = read_vec3(d, "Point2");
    // a link needs a length: its direction is undefined otherwise
    if ((dist.p1_R - dist.p2_R).norm() < 1e-6)
      throw ConfigError(require(d, "Point2").where, "coincides with Point1 " + format(dist.p1_R) +
                                                        " m; a distance constraint needs a length");
    p.distances.push_back(dist);
  }
  for (const ConfigValue& t : list(config, "TSDAs")) {
    Tsda tsda;
    tsda.name = read_string(t, "Name", "tsda");
    tsda.mirrored = read_bool(t, "Mirrored", false);
    tsda.body1 = check_ref(t, "Body1", tsda.mirrored);
    tsda.body2 = check_ref(t, "Body2", tsda.mirrored);
    const ConfigValue node = with_location_keys(t);
    if (!t.find("Spring Curve Data") && !t.find("Damping Curve Data") && !t.find("Map Data")) {
      // coefficients: Chrono's linear and degressive functors with its stop
      // table (ReadTSDAFunctorJSON), as the axle templates read them
      if (!t.find("Spring Coefficient") && !t.find("Damping Coefficient"))
        throw ConfigError(t.where, "expected a spring or damping law (\"Spring Coefficient\", \"Spring Curve Data\", "
                                   "\"Damping Coefficient\", \"Damping Curve Data\" or \"Map Data\"), found none");
      tsda.chrono_law = axle::read_chrono_tsda(node, "Location Other", false, false);
      tsda.law.p_chassis_R = tsda.chrono_law->p_chassis_R;
      tsda.law.p_other_R = tsda.chrono_law->p_other_R;
    } else {
      // curves and maps: the laws DoubleWishbone reads (its linear stops)
      tsda.law = wishbone::read_tsda(node, "Location Other", false, false);
    }
    if ((tsda.law.p_chassis_R - tsda.law.p_other_R).norm() < 1e-6)
      throw ConfigError(require(t, "Point2").where, "coincides with Point1 " + format(tsda.law.p_chassis_R) +
                                                        " m; a spring-damper needs a length");
    p.tsdas.push_back(std::move(tsda));
  }
  for (const ConfigValue& r : list(config, "RSDAs")) {
    Rsda rsda;
    rsda.name = read_string(r, "Name", "rsda");
    rsda.mirrored = read_bool(r, "Mirrored", false);
    rsda.body1 = check_ref(r, "Body1", rsda.mirrored);
    rsda.body2 = check_ref(r, "Body2", rsda.mirrored);
    rsda.p_R = read_vec3(r, "Position");
    const Vec3 axis = read_vec3(r, "Axis");
    if (!(axis.norm() > 1e-12)) throw ConfigError(require(r, "Axis").where, "expected a nonzero axis, got " + format(axis));
    rsda.axis_R = axis.normalized();
    rsda.free_angle = read_number(r, "Free Angle", 0);
    rsda.stiffness = read_number(r, "Spring Coefficient", 0);
    rsda.damping = read_number(r, "Damping Coefficient", 0);
    rsda.preload = read_number(r, "Preload", 0);
    if (r.find("Spring Curve Data")) rsda.stiffness_curve = read_table(r, "Spring Curve Data");
    if (r.find("Damping Curve Data")) rsda.damping_curve = read_table(r, "Damping Curve Data");
    p.rsdas.push_back(std::move(rsda));
  }
}

std::string GenericWheeledSuspension::element_name(const std::string& name, int side) const {
  return name_ + "_" + name + (side < 0 ? "" : side == 0 ? "_L" : "_R");
}

BodyId GenericWheeledSuspension::resolve(const BuildContext& ctx, const BodyRef& ref, int side) const {
  switch (ref.kind) {
    case BodyRef::Kind::Chassis:
      return ctx.attach_to;
    case BodyRef::Kind::Steering:
      // the steering link when the vehicle gives one, else the chassis (a
      // rig, or a steerable axle with no steering)
      return ctx.tierod_anchor();
    case BodyRef::Kind::Subchassis:
      // the element's side's beam (Chrono's GetBeam(side == 0 ? LEFT :
      // RIGHT)), the chassis when the axle names no subchassis
      return ctx.subchassis_beam_or_chassis(side == 0 ? 0 : 1);
    case BodyRef::Kind::Part:
      break;
  }
  for (std::size_t i = 0; i < params_.parts.size(); ++i) {
    if (params_.parts[i].name != ref.name) continue;
    if (!params_.parts[i].mirrored) return part_ids_[2 * i];
    const int s = ref.side >= 0 ? ref.side : side;
    return part_ids_[2 * i + s];
  }
  return ctx.attach_to;  // unreachable: names are checked when the file is read
}

Status GenericWheeledSuspension::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const Mat3 M = Vec3(1, -1, 1).asDiagonal();
    // the right copy of a left-side point, frame and rotation axis
    const auto point = [&](const Vec3& p_R, int side) { return Vec3(X_WR * (side == 1 ? Vec3(M * p_R) : p_R)); };
    const auto axes = [&](const Mat3& R_RF, int side) {
      if (side != 1) return Mat3(R_WR * R_RF);
      const Vec3 u = M * R_RF.col(0), w = M * R_RF.col(2);
      Mat3 R;
      R << u, w.cross(u), w;
      return Mat3(R_WR * R);
    };
    const auto sides = [](bool mirrored) { return mirrored ? std::vector<int>{0, 1} : std::vector<int>{-1}; };

    // bodies
    part_ids_.assign(2 * params_.parts.size(), BodyId{-1});
    for (std::size_t i = 0; i < params_.parts.size(); ++i) {
      const Part& part = params_.parts[i];
      for (int s : sides(part.mirrored)) {
        BodySpec spec;
        spec.name = element_name(part.name, s);
        spec.mass = part.mass;
        spec.inertia_B = part.inertia;
        spec.position_W = point(part.p_R, s);
        spec.orientation_WB = Quat(axes(part.R_RB, s));
        part_ids_[2 * i + std::max(s, 0)] = system.add_body(spec);
        ++summary_.bodies;
      }
    }

    // joints, in the joint frame (the same world frame on both bodies)
    for (const Joint& j : params_.joints) {
      for (int s : sides(j.mirrored)) {
        const BodyId a = resolve(ctx, j.body1, s), c = resolve(ctx, j.body2, s);
        const Frame f = wishbone::make_frame(point(j.p_R, s), axes(j.R_RJ, s));
        const std::string name = element_name(j.name, s);
        switch (j.type) {
          case JointType::Lock: system.add_lock(name, a, c, f); break;
          case JointType::Spherical: system.add_spherical(name, a, c, f); break;
          case JointType::Revolute: system.add_revolute(name, a, c, f); break;
          case JointType::Universal: system.add_universal(name, a, c, f); break;
          case JointType::PointPlane: system.add_point_on_plane(name, a, c, f); break;
          case JointType::PointLine: {
            // on the line along x: in the planes normal to the frame's y and z
            Frame fy = f;
            fy.R_WF << f.z_W(), f.x_W(), f.y_W();
            system.add_point_on_plane(name + "_z", a, c, f);
            system.add_point_on_plane(name + "_y", a, c, fy);
            break;
          }
        }
        ++summary_.joints;
      }
    }

    for (const Distance& d : params_.distances)
      for (int s : sides(d.mirrored)) {
        system.add_distance(element_name(d.name, s), resolve(ctx, d.body1, s), point(d.p1_R, s),
                            resolve(ctx, d.body2, s), point(d.p2_R, s));
        ++summary_.joints;
      }

    // spindles, after the bodies they turn on (Chrono's order)
    for (Side side : wishbone::kSides) {
      const int i = wishbone::index(side);
      const Mat3 R_WS = R_WR * wishbone::R_RS(params_.camber_rad, params_.toe_rad, side);
      BodySpec spec;
      spec.name = element_name("spindle", i);
      spec.mass = params_.spindle.mass;
      spec.inertia_B = params_.spindle.inertia;
      spec.position_W = point(params_.spindle.p_RBo_R, i);
      spec.orientation_WB = Quat(R_WS);
      spindle_[i] = system.add_body(spec);
      ++summary_.bodies;
      upright_[i] = resolve(ctx, params_.spindle_attachment, i);
      antiroll_[i] = params_.antiroll ? resolve(ctx, *params_.antiroll, i) : upright_[i];
      system.add_revolute(element_name("spindle_rev", i), upright_[i], spindle_[i],
                          frame_from_z_axis(spec.position_W, R_WS.col(1)));
      ++summary_.joints;
      // the axle's speed is the spindle's absolute spin about minus its y
      // axis (Chrono's ChShaftBodyRotation with direction (0, -1, 0))
      ShaftSpec axle;
      axle.name = element_name("axle", i);
      axle.inertia = params_.axle_inertia;
      axle_[i] = system.add_shaft(axle);
      system.add_shaft_body_coupling(element_name("axle_to_spindle", i), axle_[i], spindle_[i], kGround,
                                     -R_WS.col(1));
      ++summary_.shafts;
      ++summary_.joints;
    }

    for (const Tsda& t : params_.tsdas)
      for (int s : sides(t.mirrored)) {
        const BodyId a = resolve(ctx, t.body1, s), c = resolve(ctx, t.body2, s);
        const std::string name = element_name(t.name, s);
        if (t.chrono_law) {
          system.add_force_element(axle::make_chrono_tsda(system, name, a, point(t.law.p_chassis_R, s), c,
                                                          point(t.law.p_other_R, s), *t.chrono_law));
          ++summary_.forces;
          continue;
        }
        // add_tsda mirrors its left-side points itself: give it R-frame
        // points on the element's side, with no further mirroring
        wishbone::TsdaParams law = t.law;
        if (s == 1) law.p_chassis_R = M * law.p_chassis_R, law.p_other_R = M * law.p_other_R;
        wishbone::add_tsda(system, name, a, c, X_WR, law, Side::Left, summary_);
      }

    for (const Rsda& r : params_.rsdas)
      for (int s : sides(r.mirrored)) {
        // a rotation axis is an axial vector: its mirror image is (-x, y, -z)
        const Vec3 axis_R = s == 1 ? Vec3(-r.axis_R.x(), r.axis_R.y(), -r.axis_R.z()) : r.axis_R;
        RotationalSpringDamperSpec spec;
        spec.name = element_name(r.name, s);
        spec.body_A = resolve(ctx, r.body1, s);
        spec.body_C = resolve(ctx, r.body2, s);
        spec.frame = frame_from_z_axis(point(r.p_R, s), R_WR * axis_R);
        spec.stiffness = r.stiffness;
        spec.damping = r.damping;
        if (!r.stiffness_curve.empty()) spec.stiffness_curve = Table1D(r.stiffness_curve, spec.name + " spring curve");
        if (!r.damping_curve.empty()) spec.damping_curve = Table1D(r.damping_curve, spec.name + " damping curve");
        spec.free_angle = r.free_angle;
        // Chrono's torque P - k (a - a0) - c w is Motive's restoring torque
        // with the opposite sign, preload for preload
        spec.preload = r.preload;
        system.add_rotational_spring_damper(spec);
        ++summary_.forces;
      }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_generic_wheeled_suspension", "0.1.0", motive::plugins::GenericWheeledSuspension)
