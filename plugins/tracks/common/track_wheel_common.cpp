#include "track_wheel_common.h"

#include <cmath>
#include <stdexcept>

namespace motive::plugins::tracks {

TrackWheelParams read_track_wheel(const ConfigValue& config, bool double_wheel, const std::string& context) {
  TrackWheelParams p;
  p.double_wheel = double_wheel;
  const ConfigValue& w = require(config, "Wheel");
  auto positive = [&](const std::string& key, const std::string& unit) {
    const double x = read_number(w, key);
    if (!(std::isfinite(x) && x > 0))
      throw ConfigError(require(w, key).where, "expected a number > 0 " + unit + ", got " + require(w, key).describe() + context);
    return x;
  };
  p.radius = positive("Radius", "m");
  p.width = positive("Width", "m");
  p.mass = positive("Mass", "kg");
  p.inertia = read_vec3(w, "Inertia");
  if (!(p.inertia.minCoeff() > 0) || !p.inertia.allFinite())
    throw ConfigError(require(w, "Inertia").where,
                      "expected three principal moments > 0 kg m^2, got " + require(w, "Inertia").describe() + context);
  if (double_wheel) {
    p.gap = read_number(w, "Gap");
    if (!(std::isfinite(p.gap) && p.gap >= 0 && p.gap < p.width))
      throw ConfigError(require(w, "Gap").where, "expected a number in [0, Width = " + std::to_string(p.width) +
                                                     ") m, got " + require(w, "Gap").describe() + context);
  }
  p.material = read_contact_material(require(config, "Contact Material"), context);
  return p;
}

std::vector<ContactShape> track_wheel_cylinders(const TrackWheelParams& p) {
  // kernel cylinders lie along z_S: turn z_S onto the wheel's y (spin) axis
  Mat3 R_BS;
  R_BS << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  std::vector<ContactShape> out;
  if (!p.double_wheel) {
    ContactShape c = ContactShape::cylinder(p.radius, p.width / 2);
    c.R_BS = R_BS;
    out.push_back(c);
    return out;
  }
  const double half_length = (p.width - p.gap) / 4, offset = (p.width + p.gap) / 4;
  for (double side : {+1.0, -1.0}) {
    ContactShape c = ContactShape::cylinder(p.radius, half_length);
    c.R_BS = R_BS;
    c.p_BS = Vec3(0, side * offset, 0);
    out.push_back(c);
  }
  return out;
}

BuiltTrackWheel build_track_wheel(const BuildContext& ctx, const std::string& name, const TrackWheelParams& p,
                                  const std::string& context, BuildSummary& summary) {
  System& sys = ctx.system;
  if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
    throw std::runtime_error(context.substr(1) + " '" + name +
                             "' needs the body it turns on (BuildContext::attach_to: an arm, a carrier, the chassis)");
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  BuiltTrackWheel b;
  BodySpec body;
  body.name = name + "_wheel";
  body.mass = p.mass;
  body.inertia_B = p.inertia.asDiagonal();
  body.position_W = X_WR.translation();
  body.orientation_WB = Quat(X_WR.rotation());
  b.wheel = sys.add_body(body);
  ++summary.bodies;
  // the wheel turns about its y axis on the body it rides on (ChTrackWheel::Initialize)
  b.revolute = sys.add_revolute(name + "_revolute", ctx.attach_to, b.wheel,
                                frame_from_z_axis(X_WR.translation(), X_WR.rotation().col(1)));
  ++summary.joints;
  int k = 0;
  for (const ContactShape& c : track_wheel_cylinders(p)) {
    ContactShapeSpec spec;
    spec.name = name + "_cylinder" + std::to_string(k++);
    spec.body = b.wheel;
    spec.shape = c;
    spec.material = p.material.material;
    spec.group = kContactGroupTrackWheel;
    spec.mask = kContactMaskTrackWheel;
    // a wheel may meet any shoe of its track: keep only each body's own
    // blocks of the contact Jacobian in the iteration matrix, or every
    // wheel-shoe pair would reserve a coupling block (contact.h).  Chrono's
    // SMC system by default leaves contact out of the matrix altogether
    // (ChSystemSMC, stiff contact off).
    spec.matrix_coupling = ContactMatrixCoupling::BodyBlocks;
    sys.add_contact_shape(spec);
  }
  return b;
}

std::shared_ptr<TrackWheelSubsystem> create_owned_wheel(const ConfigValue& config, const std::string& key,
                                                        const CreateContext& context,
                                                        const std::string& template_context) {
  if (!context.factory) return nullptr;
  std::shared_ptr<Subsystem> w = context.factory->create(config, key);
  if (!w) throw std::runtime_error("");  // the factory reported why
  if (std::string(w->category()) != TrackWheelSubsystem::kCategory)
    throw ConfigError(require(config, key).where,
                      "expected a TrackWheel file, got a " + std::string(w->category()) + template_context);
  return std::static_pointer_cast<TrackWheelSubsystem>(w);
}

void build_owned_wheel(TrackWheelSubsystem& wheel, const BuildContext& ctx, BodyId body, BuildSummary& summary) {
  BuildContext wc = ctx;
  wc.attach_to = body;
  // one wheel file serves every station and both sides: the wheel takes
  // the name of what it turns on, unique in the vehicle
  wheel.rename(wheel.name() + " [" + ctx.system.body_name(body) + "]");
  const Status s = wheel.initialize(wc);
  if (!s.ok) throw std::runtime_error(s.message);
  const BuildSummary b = wheel.built();
  summary.bodies += b.bodies, summary.shafts += b.shafts, summary.joints += b.joints, summary.forces += b.forces;
}

}  // namespace motive::plugins::tracks
