#include "rig_assembly.h"

#include "motive/kernel/line_force.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motive::cli::rig {

namespace {

void check(const Status& s, const std::string& what) {
  if (!s.ok) throw std::runtime_error(what + ": " + s.message);
}

const char* suffix(int side) { return side == 0 ? "_L" : "_R"; }

}  // namespace

Rig::Rig(const RigConfig& config, SubsystemPtr vehicle) : config_(config), vehicle_(std::move(vehicle)) {
  vehicle_sub_ = dynamic_cast<VehicleSubsystem*>(vehicle_.get());
  if (!vehicle_sub_) throw std::runtime_error("\"Vehicle Input File\" does not name a vehicle");
  System& sys = system_;
  sys.set_gravity(Vec3(0, 0, -config.gravity));
  IntegratorSettings in;
  in.rho_infinity = 0.7;
  in.max_iterations = 8;
  in.tolerance = 1e-9;
  sys.set_integrator(in);
  check(vehicle_->initialize(BuildContext(sys)), "vehicle");  // V at the world frame

  // the chassis held where it was built
  const BodyId chassis = vehicle_sub_->chassis_body();
  const BodyKinematics& c = sys.body(chassis);
  sys.add_lock("rig_chassis_lock", kGround, chassis, Frame{c.p_W, c.R_WB});

  // every axle on posts, in axle order (the vehicle's suspension children)
  std::vector<SuspensionSubsystem*> suspensions;
  for (int i = 0; i < vehicle_sub_->num_children(); ++i)
    if (std::string(vehicle_sub_->child(i)->category()) == SuspensionSubsystem::kCategory)
      suspensions.push_back(static_cast<SuspensionSubsystem*>(vehicle_sub_->child(i)));
  std::vector<std::array<Wheel, 2>> all(suspensions.size());
  for (std::size_t a = 0; a < suspensions.size(); ++a)
    for (int side = 0; side < 2; ++side) {
      SuspensionSubsystem& s = *suspensions[a];
      Wheel& w = all[a][side];
      w.spindle = s.spindle(side == 0 ? Side::Left : Side::Right);
      w.upright = s.upright(side == 0 ? Side::Left : Side::Right);
      const std::string tag = s.name() + suffix(side);
      const Vec3 centre = sys.body(w.spindle).p_W;
      BodySpec post;
      post.name = "rig_post_" + tag;
      post.mass = 1;
      post.position_W = centre;
      const BodyId p = sys.add_body(post);
      w.move = std::make_shared<Move>();
      sys.add_linear_actuator("rig_post_drive_" + tag, kGround, p, Frame{centre, Mat3::Identity()},
                              w.move->function());
      w.post = sys.add_point_on_plane("rig_post_contact_" + tag, p, w.spindle, Frame{centre, Mat3::Identity()});
      sys.add_rotational_brake("rig_spin_lock_" + tag, w.upright, w.spindle, sys.body(w.spindle).R_WB.col(1), 1e12);
      // the suspensions' names for them (GenericWheeledSuspension's are its
      // file's "Name"s, Chrono's "Spring" and "Shock")
      auto find = [&](const char* lower, const char* upper) {
        std::optional<ForceId> f = sys.find_force_element(s.name() + lower + suffix(side));
        return f ? f : sys.find_force_element(s.name() + upper + suffix(side));
      };
      w.spring = find("_spring", "_Spring");
      w.shock = find("_shock", "_Shock");
    }
  for (int a : config.axles) {
    if (a >= static_cast<int>(all.size()))
      throw std::runtime_error("tested axle " + std::to_string(a) + " is not among the vehicle's " +
                               std::to_string(all.size()) + " suspension(s)");
    tested_.push_back(all[a]);
  }
  // keep the untested axles' moves alive with the system
  for (std::size_t a = 0; a < all.size(); ++a)
    if (std::find(config.axles.begin(), config.axles.end(), static_cast<int>(a)) == config.axles.end())
      for (Wheel& w : all[a]) tested_idle_.push_back(w.move);
  sys.finalize();

  for (const auto& axle : tested_) {
    std::array<double, 2> g{}, r{}, offset{};
    for (int side = 0; side < 2; ++side) {
      const double z = sys.body(axle[side].spindle).p_W.z();
      // Chrono's ride height: the chassis frame's height above the ground.
      // With a tire radius too, the posts first bring the wheel centres to
      // that radius above that ground (Chrono::Vehicle ChSuspensionTestRig,
      // its displacement offset) and the sweeps run about there
      const bool height = !std::isnan(config.ride_height);
      r[side] = std::isnan(config.tire_radius) ? z + config.ride_height : config.tire_radius;
      g[side] = height ? -config.ride_height : z - r[side];
      offset[side] = g[side] + r[side] - z;
      if (!(r[side] > 0))
        throw std::runtime_error("the wheel centre is " + std::to_string(z) + " m from the chassis frame, so an "
                                 "\"Initial Ride Height\" of " + std::to_string(config.ride_height) +
                                 " m leaves no tire radius; give \"Tire Radius [m]\"");
    }
    ground_z_.push_back(g);
    radius_.push_back(r);
    offset_.push_back(offset);
  }
  steering_.t0 = fx_.t0 = fy_.t0 = mz_.t0 = 0;
}

void Rig::step() {
  System& sys = system_;
  const double t = sys.time();
  sys.clear_external_loads();
  DriverInputs in;
  in.steering = steering_.value(t);
  check(vehicle_->synchronize(t, in), "vehicle");
  const Vec3 f(fx_.value(t), fy_.value(t), 0);
  const double mz = mz_.value(t);
  for (std::size_t a = 0; a < tested_.size(); ++a)
    for (int side = 0; side < 2; ++side) {
      const BodyId s = tested_[a][side].spindle;
      const Vec3 contact = sys.body(s).p_W - Vec3(0, 0, radius_[a][side]);
      if (f.squaredNorm() > 0) sys.add_external_force(s, f, contact);
      if (mz != 0) sys.add_external_torque(s, Vec3(0, 0, mz));
    }
  sys.step(config_.step);
  iterations_ += sys.last_iterations();
  check(vehicle_->advance(config_.step), "vehicle");
  ++steps_;
}

void Rig::go_to(const Targets& t, double move, double hold) {
  const double now = system_.time();
  auto start = [&](Move& m, double to) {
    m.from = m.value(now);
    m.to = to;
    m.t0 = now;
    m.duration = move;
  };
  for (std::size_t a = 0; a < tested_.size(); ++a)
    for (int side = 0; side < 2; ++side) start(*tested_[a][side].move, t.travel[side] + offset_[a][side]);
  start(steering_, t.steering);
  start(fx_, t.fx);
  start(fy_, t.fy);
  start(mz_, t.mz);
  const long n = std::lround((move + hold) / config_.step);
  for (long i = 0; i < n; ++i) step();
}

WheelSample Rig::sample(const Wheel& w) const {
  WheelSample s;
  const BodyKinematics& b = system_.body(w.spindle);
  s.pose.centre_W = b.p_W;
  s.pose.R_WS = b.R_WB;
  s.post_force = system_.reaction(w.post).force_W.z();
  const KinematicsView kin = system_.kinematics();
  auto line = [&](const std::optional<ForceId>& f, double& length, double& force) {
    if (!f) return;
    const LineForce* l = as_line_force(system_.force_element(*f));
    if (!l) return;
    const auto p = l->line_points_W(kin);
    length = (p[1] - p[0]).norm();
    force = -l->line_tension(kin);
  };
  line(w.spring, s.spring_length, s.spring_force);
  line(w.shock, s.shock_length, s.shock_force);
  return s;
}

std::vector<std::array<WheelSample, 2>> Rig::sample() const {
  std::vector<std::array<WheelSample, 2>> out;
  for (const auto& axle : tested_) out.push_back({sample(axle[0]), sample(axle[1])});
  return out;
}

}  // namespace motive::cli::rig
