#include "lugre_tire.h"

#include "tire_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motive::plugins {

namespace {

// A disc of radius r0 in the plane through c_W normal to the spin axis a_W,
// against the terrain plane below c_W (height and normal sampled there).
struct DiscGeometry {
  bool touches = false;
  double penetration = 0;        // m, of the disc's lowest point below the plane, along n
  Vec3 n_W = Vec3::UnitZ();      // terrain normal
  Vec3 point_W = Vec3::Zero();   // the lowest point projected onto the plane
  Mat3 R_WK = Mat3::Identity();  // x_K = a x n, y_K = n x x_K, z_K = n
};

DiscGeometry disc_geometry(const TerrainSubsystem* terrain, const Vec3& c_W, const Vec3& a_W, double r0) {
  DiscGeometry g;
  double h = 0;
  if (terrain) {
    h = terrain->height(c_W.x(), c_W.y());
    g.n_W = terrain->normal(c_W.x(), c_W.y()).normalized();
  }
  const double d = (c_W - Vec3(c_W.x(), c_W.y(), h)).dot(g.n_W);  // centre above the plane
  Vec3 u_W = g.n_W - g.n_W.dot(a_W) * a_W;  // in the disc's plane, towards the normal
  const double un = u_W.norm();
  if (un < 1e-6) return g;  // disc lying flat
  u_W /= un;
  // the disc's point farthest along -n is c - r0 u, at height d - r0 un
  g.penetration = r0 * un - d;
  g.point_W = c_W - r0 * u_W + g.penetration * g.n_W;
  const Vec3 x_W = a_W.cross(g.n_W).normalized();
  g.R_WK.col(0) = x_W;
  g.R_WK.col(1) = g.n_W.cross(x_W);
  g.R_WK.col(2) = g.n_W;
  g.touches = g.penetration > 0;
  return g;
}

// The bristles' damping sigma1 dz/dt grows with the slip speed without
// bound while the bristles are still deflecting, and the tire's load acts
// from the step's start (explicit): at touch-down (0.03 m/s) it drove the
// open differential's counter-rotation mode of the lane change unstable.
// The road gives no more than static friction or the steady sliding force
// (Canudas de Wit et al. 1995: mu_c + sigma2 v_r beyond the Stribeck range),
// so the force per load is bounded by the larger of the two.
double bounded_force_per_load(const lugre::Friction& f, double z, double v_r, double v_roll) {
  const double steady = std::fabs(f.sigma0 * lugre::steady_deflection(f, v_r, v_roll) + f.sigma2 * v_r);
  const double bound = std::max(f.mu_s, steady);
  return std::clamp(lugre::force_per_load(f, z, v_r, v_roll), -bound, bound);
}

}  // namespace

LuGreTire::LuGreTire(const ConfigValue& config, const CreateContext&)
    : TireSubsystem(read_string(config, "Name", "tire")), params_(lugre_tire::read_params(config)) {
  discs_.resize(params_.disc_offsets.size());
}

Status LuGreTire::initialize(const BuildContext& ctx) noexcept {
  system_ = &ctx.system;
  wheel_ = ctx.attach_to;
  return {};
}

Status LuGreTire::synchronize(double time, const DriverInputs&) noexcept {
  report_ = Report{};
  for (Disc& d : discs_) d.in_contact = false, d.normal_force = 0, d.vr_x = d.vr_y = d.v_roll = 0;
  if (!system_ || wheel_.index <= 0) return {};
  return guarded([&] { evaluate(time); });
}

void LuGreTire::evaluate(double time) {
  const BodyKinematics& b = system_->body(wheel_);
  const Vec3 c_W = b.p_W;
  const Vec3 a_W = b.R_WB.col(1);
  const Vec3 w_W = b.w_W();
  Vec3 F_W = Vec3::Zero();
  Vec3 M_W = Vec3::Zero();  // about the wheel centre
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    Disc& disc = discs_[i];
    const DiscGeometry g = disc_geometry(terrain_, c_W + params_.disc_offsets[i] * a_W, a_W, params_.radius);
    if (!g.touches) continue;
    // the wheel's material point at the contact
    const Vec3 v_P = b.v_W + w_W.cross(g.point_W - c_W);
    const double rate = -v_P.dot(g.n_W);
    const double Fn = std::max(0.0, params_.normal_stiffness * g.penetration + params_.normal_damping * rate);
    if (Fn <= 0) continue;
    disc.in_contact = true;
    disc.normal_force = Fn;
    disc.point_W = g.point_W;
    disc.vr_x = -v_P.dot(g.R_WK.col(0));
    disc.vr_y = -v_P.dot(g.R_WK.col(1));
    // the tread's speed through the patch: spin times the contact's radius
    disc.v_roll = std::fabs(b.w_B.y()) * (g.point_W - c_W - (g.point_W - c_W).dot(a_W) * a_W).norm();
    const double Fx = Fn * bounded_force_per_load(params_.x, disc.z_x, disc.vr_x, disc.v_roll);
    const double Fy = Fn * bounded_force_per_load(params_.y, disc.z_y, disc.vr_y, disc.v_roll);
    const Vec3 F_i = g.R_WK * Vec3(Fx, Fy, Fn);
    F_W += F_i;
    M_W += (g.point_W - c_W).cross(F_i);
  }
  if (!F_W.allFinite() || !M_W.allFinite())
    throw std::runtime_error("tire " + name_ + ": non-finite force at t = " + std::to_string(time) + " s");

  // the report refers to the point below the wheel centre
  const DiscGeometry k = disc_geometry(terrain_, c_W, a_W, params_.radius);
  if (F_W.isZero(0.0)) return;
  system_->add_external_force(wheel_, F_W, c_W);
  system_->add_external_torque(wheel_, M_W);
  report_.in_contact = true;
  report_.point_W = k.point_W;
  report_.R_WK = k.R_WK;
  report_.force_K = k.R_WK.transpose() * F_W;
  report_.moment_K = k.R_WK.transpose() * (M_W + (c_W - k.point_W).cross(F_W));
  const double un = std::sqrt(std::max(0.0, 1 - std::pow(a_W.dot(k.n_W), 2)));
  report_.deflection = un > 1e-6 ? k.penetration / un : 0;  // radial
  const double vx = b.v_W.dot(k.R_WK.col(0)), vy = b.v_W.dot(k.R_WK.col(1));
  const tire_common::Slips s =
      tire_common::practical_slips(vx, vy, b.w_B.y(), params_.radius - std::max(0.0, report_.deflection));
  report_.longitudinal_slip = s.kappa;
  report_.slip_angle = s.alpha;
  report_.camber = std::asin(std::clamp(a_W.dot(k.n_W), -1.0, 1.0));
}

Status LuGreTire::advance(double step) noexcept {
  if (step <= 0) return {};
  return guarded([&] {
    for (Disc& d : discs_) {
      if (!d.in_contact) {
        // unloaded bristles keep no deflection
        d.z_x = d.z_y = 0;
        continue;
      }
      d.z_x = lugre::bristle_step(params_.x, d.z_x, d.vr_x, step, d.v_roll);
      d.z_y = lugre::bristle_step(params_.y, d.z_y, d.vr_y, step, d.v_roll);
      if (!std::isfinite(d.z_x) || !std::isfinite(d.z_y))
        throw std::runtime_error("tire " + name_ + ": non-finite bristle deflection");
    }
  });
}

void LuGreTire::save_state(double* out) const noexcept {
  for (std::size_t i = 0; i < discs_.size(); ++i) out[2 * i] = discs_[i].z_x, out[2 * i + 1] = discs_[i].z_y;
}

void LuGreTire::restore_state(const double* in) noexcept {
  for (std::size_t i = 0; i < discs_.size(); ++i) discs_[i].z_x = in[2 * i], discs_[i].z_y = in[2 * i + 1];
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_lugre_tire", "0.1.0", motive::plugins::LuGreTire)
