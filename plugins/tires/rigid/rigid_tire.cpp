#include "rigid_tire.h"

#include <cmath>
#include <numbers>

namespace motive::plugins {

RigidTire::RigidTire(const ConfigValue& config, const CreateContext& context)
    : TireSubsystem(read_string(config, "Name", "rigid_tire")),
      params_(rigid_tire::read_params(config, context.data_path)) {}

Status RigidTire::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    system_ = &ctx.system;
    wheel_ = ctx.attach_to;
    ContactShapeSpec spec;
    spec.name = name_;
    spec.body = wheel_;
    spec.material = params_.material;
    // Chrono's RigidTire lives in a ChSystemSMC, whose default tangential
    // law is the one-step viscous law capped by Coulomb (Chrono
    // ChDefaultContactForceTorqueSMC, release 9/10).  The kernel's
    // regularized Coulomb law (v_s = 0.01 m/s) saturates a 6 kN wheel at a
    // slip angle of about 0.001 rad at 12 m/s, so the front wheels' static
    // toe scrubbed them at full friction and the steering had a dead band.
    spec.material.friction_law = FrictionLaw::SmcOneStep;
    // a vehicle's tires touch the terrain and obstacles, never each other
    spec.group = kContactGroupVehicle;
    spec.mask = ~kContactGroupVehicle;
    if (params_.mesh) {
      spec.shape = *params_.mesh;
      // the Hertz law's curvature at a mesh vertex: the tire's own radius
      spec.shape.contact_radius = params_.radius;
    } else {
      spec.shape = ContactShape::cylinder(params_.radius, params_.width / 2);
      // the cylinder's axis z_S along the spin axis y of the wheel body
      spec.shape.R_BS = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
    }
    system_->add_contact_shape(spec);
  });
}

Status RigidTire::synchronize(double, const DriverInputs&) noexcept {
  report_ = Report{};
  if (!system_ || wheel_.index <= 0) return {};
  return guarded([&] {
    ContactResultant r = system_->contact_resultant(wheel_);
    // on deformable soil the terrain pushes on the wheel itself
    if (r.points == 0 && terrain_) terrain_->load_on(wheel_, r);
    if (r.points == 0) return;
    const BodyKinematics& w = system_->body(wheel_);
    Vec3 z = Vec3::UnitZ();
    if (terrain_) {
      const Vec3 n = terrain_->normal(r.point_W.x(), r.point_W.y());
      if (n.allFinite()) z = n;
    }
    const Vec3 spin = w.R_WB.col(1);
    Vec3 x = spin.cross(z);
    if (x.norm() < 1e-9) x = w.R_WB.col(0);
    x.normalize();
    const Vec3 y = z.cross(x);
    report_.in_contact = true;
    report_.point_W = r.point_W;
    report_.R_WK.col(0) = x, report_.R_WK.col(1) = y, report_.R_WK.col(2) = z;
    report_.force_K = report_.R_WK.transpose() * r.force_W;
    // moment about the contact point: about the centre of mass, moved
    const Vec3 moment_W = r.torque_W - (r.point_W - w.p_W).cross(r.force_W);
    report_.moment_K = report_.R_WK.transpose() * moment_W;
    report_.deflection = r.depth;
    report_.camber = std::asin(std::clamp(spin.dot(z), -1.0, 1.0));
    // slips of the rigid wheel at its contact point
    const Vec3 v = w.v_W;
    const double vx = v.dot(x), vy = v.dot(y);
    const double omega = w.w_W().dot(spin);
    // rolling radius: centre height over the contact point (midway between the surfaces)
    const double v_roll = omega * ((w.p_W - r.point_W).dot(z) - r.depth / 2);
    report_.longitudinal_slip = std::abs(vx) > 0.1 ? (v_roll - vx) / std::abs(vx) : 0.0;
    report_.slip_angle = std::abs(vx) > 0.1 ? std::atan2(vy, std::abs(vx)) : 0.0;
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_tire", "0.1.0", motive::plugins::RigidTire)
