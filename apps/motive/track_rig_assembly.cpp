#include "track_rig_assembly.h"

#include "motive/kernel/line_force.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace motive::cli::track_rig {

namespace {

void check(const Status& s, const std::string& what) {
  if (!s.ok) throw std::runtime_error(what + ": " + s.message);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The body whose kernel name ends with `tail`, or -1.
BodyId body_ending(const System& sys, const std::string& tail) {
  for (int b = 1; b < sys.num_bodies(); ++b)
    if (ends_with(sys.body_name(BodyId{b}), tail)) return BodyId{b};
  return BodyId{-1};
}

// The lowest point of a contact shape at the current state, m (boxes by
// their corners, round shapes by their radius).
double lowest_z(const System& sys, const ContactShapeSpec& spec) {
  const BodyKinematics& b = sys.body(spec.body);
  const ContactShape& s = spec.shape;
  const Vec3 centre = b.p_W + b.R_WB * s.p_BS;
  if (s.kind != ShapeKind::Box) return centre.z() - s.radius;
  double z = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1 ? 1 : -1) * s.half_extents.x(), (i & 2 ? 1 : -1) * s.half_extents.y(),
                      (i & 4 ? 1 : -1) * s.half_extents.z());
    z = std::min(z, (centre + b.R_WB * s.R_BS * corner).z());
  }
  return z;
}

// The posts' box: long enough to carry about two shoes under a wheel, wider
// than the track.
constexpr double kPostHalfLength = 0.15, kPostHalfWidth = 0.4, kPostHalfHeight = 0.1;  // m

}  // namespace

TrackRig::TrackRig(const TrackRigConfig& config, SubsystemPtr track) : config_(config), track_(std::move(track)) {
  if (std::string(track_->category()) != TrackAssemblySubsystem::kCategory)
    throw std::runtime_error("\"Track Assembly Input File\" does not name a track assembly");
  assembly_ = static_cast<TrackAssemblySubsystem*>(track_.get());
  System& sys = system_;
  sys.set_gravity(Vec3(0, 0, -config.gravity));
  sys.set_integrator(config.integrator);

  // the chassis, locked where it is built (V = W)
  BodySpec chassis;
  chassis.name = "rig_chassis";
  chassis.mass = config.chassis_mass;
  chassis.inertia_B = Mat3::Identity() * config.chassis_mass;
  chassis_ = sys.add_body(chassis);
  lock_ = sys.add_lock("rig_chassis_lock", kGround, chassis_, Frame{Vec3::Zero(), Mat3::Identity()});

  BuildContext ctx(sys);
  ctx.attach_to = chassis_;
  ctx.chassis = chassis_;
  check(track_->initialize(ctx), track_->name());
  for (int b = 1; b < sys.num_bodies(); ++b)
    if (b != chassis_.index) moving_mass_ += sys.body_mass(BodyId{b});

  // the assembly's parts, by the names its parts give their elements
  const std::string& name = track_->name();
  for (int k = 0; k < static_cast<int>(config.stations.size()); ++k) {
    Station st;
    const std::string tag = "[" + name + " station " + std::to_string(k) + "]";
    st.arm = body_ending(sys, " " + tag + "_arm");
    if (st.arm.index < 0) throw std::runtime_error("no arm body of road-wheel station " + std::to_string(k) + " (" + tag + "_arm)");
    const std::string arm_name = sys.body_name(st.arm);
    const std::string base = arm_name.substr(0, arm_name.size() - 4);
    const auto spring = sys.find_force_element(base + "_spring");
    if (!spring) throw std::runtime_error("no torsion spring '" + base + "_spring' of road-wheel station " + std::to_string(k));
    st.spring = *spring;
    st.shock = sys.find_force_element(base + "_shock");
    st.wheel = body_ending(sys, "[" + arm_name + "]_wheel");
    if (st.wheel.index < 0) throw std::runtime_error("no road wheel on '" + arm_name + "'");
    st.wheel0_W = sys.body(st.wheel).p_W;
    st.R_WA0 = sys.body(st.arm).R_WB;
    // a turn about +y moves the wheel by y x r, r from the pivot to the
    // wheel centre (-pivot offset from the file): up when its z is positive
    const StationGeometry& g = config.stations[k];
    if (!std::isnan(g.pivot_dx)) st.up_sign = Vec3::UnitY().cross(Vec3(-g.pivot_dx, 0, -g.pivot_dz)).z() < 0 ? -1 : 1;
    stations_.push_back(st);
  }
  carrier_ = body_ending(sys, " [" + name + "]_carrier");
  if (carrier_.index >= 0) {
    const std::string c = sys.body_name(carrier_);
    tensioner_ = sys.find_force_element(c.substr(0, c.size() - 8) + "_tensioner");
    carrier0_W = sys.body(carrier_).p_W;
  }

  // the shoes' ground pads: which shoe each shape is on
  std::vector<int> body_shoe(sys.num_bodies(), -1);
  for (int i = 0; i < assembly_->num_shoes(); ++i) {
    const BodyId b = assembly_->shoe_body(i);
    if (b.index > 0 && b.index < sys.num_bodies()) body_shoe[b.index] = i;
  }
  shape_shoe_.assign(sys.num_contact_shapes(), -1);
  for (int s = 0; s < sys.num_contact_shapes(); ++s) {
    const ContactShapeSpec& spec = sys.contact_shape(s);
    if (spec.body.index > 0 && spec.mask == kContactMaskShoeGround) shape_shoe_[s] = body_shoe[spec.body.index];
  }

  // the posts' top at the lowest pad under the road wheels (the bottom run)
  post_top_z_ = std::numeric_limits<double>::infinity();
  for (const Station& st : stations_)
    for (int s = 0; s < sys.num_contact_shapes(); ++s)
      if (shape_shoe_[s] >= 0) {
        const ContactShapeSpec& spec = sys.contact_shape(s);
        if (std::abs(sys.body(spec.body).p_W.x() - st.wheel0_W.x()) < kPostHalfLength)
          post_top_z_ = std::min(post_top_z_, lowest_z(sys, spec));
      }
  if (!std::isfinite(post_top_z_)) throw std::runtime_error("no shoe's ground pad lies under a road wheel");
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    Station& st = stations_[k];
    BodySpec post;
    post.name = "rig_post_" + std::to_string(k);
    post.mass = 10;
    post.inertia_B = Mat3::Identity();
    const Vec3 centre(st.wheel0_W.x(), st.wheel0_W.y(), post_top_z_ - kPostHalfHeight);
    post.position_W = centre;
    st.post = sys.add_body(post);
    st.move = std::make_shared<Move>();
    sys.add_linear_actuator("rig_post_drive_" + std::to_string(k), kGround, st.post, Frame{centre, Mat3::Identity()},
                            st.move->function());
    ContactShapeSpec box;
    box.name = "rig_post_box_" + std::to_string(k);
    box.body = st.post;
    box.shape.kind = ShapeKind::Box;
    box.shape.half_extents = Vec3(kPostHalfLength, kPostHalfWidth, kPostHalfHeight);
    // a steel plate; the pair takes the shoe's softer pad and the lower
    // restitution (contact.h), so the track settles without bouncing
    box.material.young_modulus = 2e11;
    box.material.poisson_ratio = 0.3;
    box.material.restitution = 0.1;
    box.material.friction = 0.8;
    box.group = kContactGroupDefault;
    box.mask = kContactGroupTrackShoe;
    box.matrix_coupling = ContactMatrixCoupling::BodyBlocks;
    st.post_shape = sys.add_contact_shape(box);
    shape_shoe_.push_back(-1);
  }
  // the sprocket: turned at the prescribed speed (ramped in over the
  // settling), else held by the brake
  axle_ = assembly_->sprocket_axle();
  if ((!std::isnan(config.sprocket_speed) || !std::isnan(config.sprocket_torque)) && axle_.index < 0)
    throw std::runtime_error("the track assembly gives no sprocket axle to drive");
  if (!std::isnan(config.sprocket_speed)) {
    const ShaftId axle = axle_;
    sprocket_ = {0, 0, 0, 1};
    sys.add_shaft_speed_motor("rig_sprocket_drive", axle, std::nullopt, sprocket_.function());
  }
  sys.finalize();
}

void TrackRig::step() {
  System& sys = system_;
  const double t = sys.time();
  sys.clear_external_loads();
  DriverInputs in;
  const bool driven = !std::isnan(config_.sprocket_speed) || !std::isnan(config_.sprocket_torque);
  in.braking = driven ? 0.0 : 1.0;
  check(track_->synchronize(t, in), track_->name());
  // the axle turns with the gear about -y (subsystem.h): a forward drive is
  // a negative axle torque (Chrono's rig applies -max torque * throttle);
  // ramped in over the first move, as the speed is
  if (!std::isnan(config_.sprocket_torque))
    sys.add_shaft_torque(axle_, -config_.sprocket_torque * std::min(1.0, t / config_.move_time));
  sys.step(config_.step);
  iterations_ += sys.last_iterations();
  check(track_->advance(config_.step), track_->name());
  ++steps_;
}

void TrackRig::go_to(const std::vector<double>& targets, double move, double hold) {
  const double now = system_.time();
  auto start = [&](Move& m, double to) {
    m.from = m.value(now);
    m.to = to;
    m.t0 = now;
    m.duration = move;
  };
  for (std::size_t k = 0; k < stations_.size(); ++k) start(*stations_[k].move, k < targets.size() ? targets[k] : 0.0);
  // the axle shaft turns with the gear about -y (subsystem.h): a forward
  // drive is a negative axle speed
  if (!std::isnan(config_.sprocket_speed) && sprocket_.to != -config_.sprocket_speed) start(sprocket_, -config_.sprocket_speed);
  const long n = std::lround((move + hold) / config_.step);
  for (long i = 0; i < n; ++i) step();
}

RigSample TrackRig::sample_mean(double window) {
  const long n = std::max(1L, std::lround(window / config_.step));
  RigSample mean = sample();
  auto add = [](RigSample& m, const RigSample& s, double w) {
    auto mix = [w](double& a, double b) { a = (1 - w) * a + w * b; };
    mix(m.time, s.time);
    for (std::size_t k = 0; k < m.stations.size(); ++k) {
      StationSample& a = m.stations[k];
      const StationSample& b = s.stations[k];
      for (auto [x, y] : {std::pair{&a.post_displacement, b.post_displacement}, {&a.post_force, b.post_force}, {&a.post_drag, b.post_drag},
                          {&a.wheel_travel, b.wheel_travel}, {&a.wheel_x, b.wheel_x}, {&a.arm_angle, b.arm_angle},
                          {&a.spring_torque, b.spring_torque}, {&a.damper_force, b.damper_force}})
        mix(*x, y);
      a.shoes_on_post = b.shoes_on_post;
    }
    for (auto [x, y] : {std::pair{&m.idler_tension, s.idler_tension}, {&m.idler_travel, s.idler_travel},
                        {&m.tensioner_length, s.tensioner_length}, {&m.sprocket_speed, s.sprocket_speed},
                        {&m.sprocket_torque, s.sprocket_torque}, {&m.chassis_support, s.chassis_support},
                        {&m.post_total, s.post_total}, {&m.kinetic_energy, s.kinetic_energy},
                        {&m.momentum_rate_z, s.momentum_rate_z}})
      mix(*x, y);
  };
  for (long i = 1; i <= n; ++i) {
    step();
    add(mean, sample(), 1.0 / static_cast<double>(i + 1));
  }
  return mean;
}

RigSample TrackRig::sample() const {
  const System& sys = system_;
  RigSample r;
  r.time = sys.time();
  const KinematicsView kin = sys.kinematics();
  std::vector<std::set<int>> on_post(stations_.size());
  for (const ContactPoint& c : sys.contacts()) {
    if (!(c.depth > 0)) continue;
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      const int p = stations_[k].post_shape;
      const int other = c.shape_A == p ? c.shape_C : c.shape_C == p ? c.shape_A : -1;
      if (other >= 0 && other < static_cast<int>(shape_shoe_.size()) && shape_shoe_[other] >= 0)
        on_post[k].insert(shape_shoe_[other]);
    }
  }
  const Mat3 R_WV = sys.body(chassis_).R_WB;
  const Vec3 y_W = R_WV.col(1);
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    const Station& st = stations_[k];
    StationSample s;
    s.post_displacement = st.move->value(r.time);
    const ContactResultant resultant = sys.contact_resultant(st.post);
    s.post_force = -resultant.force_W.z();
    s.post_drag = resultant.force_W.x();
    s.shoes_on_post = static_cast<int>(on_post[k].size());
    const Vec3 d = sys.body(st.wheel).p_W - st.wheel0_W;
    s.wheel_travel = d.z();
    s.wheel_x = d.x();
    // the arm's turn about y from assembly (a rotation about y has
    // R(0,2) = sin, R(0,0) = cos)
    const BodyKinematics& arm = sys.body(st.arm);
    const Mat3 R = arm.R_WB * st.R_WA0.transpose();
    s.arm_angle = st.up_sign * std::atan2(R(0, 2), R(0, 0));
    // the spring's torque on the arm (node 1), body axes, about the pivot's y
    const Eigen::VectorXd q = sys.force_on_node(st.spring, 1);
    s.spring_torque = Vec3(q.segment<3>(3)).dot(arm.R_WB.transpose() * y_W);
    if (st.shock)
      if (const LineForce* l = as_line_force(sys.force_element(*st.shock))) s.damper_force = -l->line_tension(kin);
    r.post_total += s.post_force;
    r.stations.push_back(s);
  }
  const TrackAssemblySubsystem::Report rep = assembly_->report();
  r.idler_tension = rep.idler_tension;
  r.sprocket_speed = rep.sprocket_speed;
  r.sprocket_torque = rep.sprocket_torque;
  if (carrier_.index >= 0) r.idler_travel = (sys.body(carrier_).p_W - carrier0_W).dot(R_WV.col(0));
  if (tensioner_)
    if (const LineForce* l = as_line_force(sys.force_element(*tensioner_))) {
      const auto p = l->line_points_W(kin);
      r.tensioner_length = (p[1] - p[0]).norm();
    }
  r.chassis_support = sys.reaction(lock_).force_W.z();
  r.kinetic_energy = sys.kinetic_energy();
  for (int b = 1; b < sys.num_bodies(); ++b)
    if (std::none_of(stations_.begin(), stations_.end(), [b](const Station& st) { return st.post.index == b; }))
      r.momentum_rate_z += sys.body_mass(BodyId{b}) * sys.body_acceleration_W(BodyId{b}).z();
  return r;
}

}  // namespace motive::cli::track_rig
