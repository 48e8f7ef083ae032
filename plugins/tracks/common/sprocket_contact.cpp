#include "sprocket_contact.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins::tracks {

namespace {

using Mat3x12 = Eigen::Matrix<double, 3, 12>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

}  // namespace

ContactMaterial lateral_stop_material() {
  // Chrono's ChSprocket* callbacks: ChContactMaterialData with mu 0, cr 0.1,
  // Y 1e7 (and its default Poisson ratio 0.3), for both sides
  ContactMaterial m;
  m.friction = 0;
  m.restitution = 0.1;
  m.young_modulus = 1e7;
  m.poisson_ratio = 0.3;
  return m;
}

SprocketContact::SprocketContact(SprocketContactSpec spec)
    : ForceElement(spec.name), spec_(std::move(spec)), nodes_{NodeRef::body(spec_.gear), NodeRef::body(spec_.body)} {}

double SprocketContact::accumulate(const KinematicsView& kin, ForceOutput* out,
                                   std::vector<SprocketContactPoint>* points, bool* wrote) const {
  const BodyKinematics& G = kin.bodies[spec_.gear.index];
  const BodyKinematics& S = kin.bodies[spec_.body.index];
  const Mat3& R_WG = G.R_WB;
  double energy = 0;

  // one touching point: normal n_W on the pins' body, depth, at x_W
  auto add = [&](const Vec3& x_W, const Vec3& n_W, double depth, const detail::PairMaterial& mat, bool lateral) {
    const Vec3 s_G = R_WG.transpose() * (x_W - G.p_W);
    const Vec3 s_S = S.R_WB.transpose() * (x_W - S.p_W);
    const Vec3 v_rel = S.point_velocity_W(s_S) - G.point_velocity_W(s_G);
    const double vn = n_W.dot(v_rel);
    const detail::NormalForce nf = detail::normal_force(spec_.settings, mat, spec_.effective_radius,
                                                        spec_.effective_mass, depth, -vn);
    energy += nf.energy;
    if (!(nf.force > 0)) return;
    const Vec3 v_t = v_rel - vn * n_W;
    const detail::FrictionForce ff =
        mat.friction_law == FrictionLaw::SmcOneStep
            ? detail::smc_friction_force(mat.friction, nf.force,
                                         detail::smc_tangential_coefficient(spec_.settings, mat, spec_.effective_radius,
                                                                            spec_.effective_mass, depth,
                                                                            spec_.step ? *spec_.step : 0.0),
                                         v_t, n_W)
            : detail::friction_force(mat.friction, nf.force, v_t, n_W, spec_.settings.slip_speed);
    const Vec3 F = nf.force * n_W + ff.force_W;  // on the pins' body
    if (points) points->push_back({x_W, n_W, depth, F, lateral});
    if (!out) return;
    if (wrote) *wrote = true;
    Mat3x12 J;
    J.leftCols<6>() = -point_jacobian(G, s_G);
    J.rightCols<6>() = point_jacobian(S, s_S);
    Eigen::Map<Vec12> Q(out->force);
    Q += J.transpose() * F;
    const Eigen::Matrix<double, 1, 12> Jn = n_W.transpose() * J;
    if (out->stiffness) Eigen::Map<Eigen::Matrix<double, 12, 12, Eigen::RowMajor>>(out->stiffness) += nf.stiffness * Jn.transpose() * Jn;
    if (out->damping) {
      // J^T D_t J coefficient by coefficient: Eigen sends a 12 x 3 x 12
      // product to its general matrix kernel, whose packing cost more than
      // the 432 products (the same sums, in the same order)
      const Mat12 friction_damping = (J.transpose() * ff.damping).lazyProduct(J);
      Eigen::Map<Eigen::Matrix<double, 12, 12, Eigen::RowMajor>>(out->damping) +=
          nf.damping * Jn.transpose() * Jn + friction_damping;
    }
  };

  // pins against the tooth profile of each gear plate
  ProfileContacts found;
  const double outer = spec_.profile->outer_radius();
  for (const TrackPin& pin : spec_.pins) {
    const Vec3 a_W = S.point_W(pin.center_B) - G.p_W;
    // a pin of finite length touches a plate only with its centre within
    // outer + r + half_length + separation of the gear's centre: the point
    // cut in a plate lies within half_length + separation/2 of the pin's
    // centre, and within outer + r of the axis, separation/2 off the
    // mid-plane (the bound grown by a relative 1e-9 against rounding); most
    // of a track's shoes are beyond it
    if (pin.half_length > 0) {
      const double reach = (outer + pin.radius + pin.half_length + spec_.separation) * (1 + 1e-9) + 1e-9;
      if (a_W.squaredNorm() > reach * reach) continue;
    }
    const Vec3 a_G = R_WG.transpose() * a_W;
    const Vec3 d_G = R_WG.transpose() * S.R_WB.col(1);
    if (std::abs(d_G.y()) < 1e-6) continue;  // the pin lies in the plates' plane: it cannot cut them
    for (double y_plate : {0.5 * spec_.separation, -0.5 * spec_.separation}) {
      const double along = (y_plate - a_G.y()) / d_G.y();  // from the pin's centre to the plate, along its axis
      // a pin engages each plate it comes within half the plates' distance
      // of: a single pin spans both, a connector end at one side meets its own
      if (pin.half_length > 0 && std::abs(along) - pin.half_length > 0.5 * spec_.separation) continue;
      const Vec3 c_G = a_G + along * d_G;
      spec_.profile->contacts(Vec2(c_G.x(), c_G.z()), pin.radius, spec_.full_profile, found);
      for (const ProfileContact& pc : found) {
        const Vec3 n_W = R_WG * Vec3(pc.normal.x(), 0, pc.normal.y());
        const Vec3 on_gear_W = G.p_W + R_WG * Vec3(pc.point.x(), y_plate, pc.point.y());
        // midway between the profile and the pin's deepest point
        add(on_gear_W - 0.5 * pc.depth * n_W, n_W, pc.depth, spec_.material, false);
      }
    }
  }

  // band teeth against the notches, in the gear's mid-plane (y_G = 0)
  if (!spec_.band_teeth.empty()) {
    const Vec3 o_G = R_WG.transpose() * (S.p_W - G.p_W);
    const Mat3 R_GS = R_WG.transpose() * S.R_WB;
    const Vec2 origin(o_G.x(), o_G.z()), x_axis(R_GS(0, 0), R_GS(2, 0)), z_axis(R_GS(0, 2), R_GS(2, 2));
    for (const BandTooth2D& tooth : spec_.band_teeth) {
      band_tooth_contacts(spec_.band_gear, tooth, origin, x_axis, z_axis, found);
      for (const ProfileContact& pc : found) {
        const Vec3 n_W = R_WG * Vec3(pc.normal.x(), 0, pc.normal.y());
        const Vec3 on_gear_W = G.p_W + R_WG * Vec3(pc.point.x(), 0, pc.point.y());
        add(on_gear_W - 0.5 * pc.depth * n_W, n_W, pc.depth, spec_.material, false);
      }
    }
  }

  // the guide against the gear plates' sides (Chrono's CheckPinSprocket)
  if (spec_.lateral) {
    const Vec3 q_W = S.point_W(spec_.guide_point_B);
    const Vec3 q_G = R_WG.transpose() * (q_W - G.p_W);
    const double radial2 = q_G.x() * q_G.x() + q_G.z() * q_G.z();
    const double off = std::abs(q_G.y());
    if (off > spec_.backlash && radial2 <= spec_.outer_radius * spec_.outer_radius) {
      const Vec3 n_W = (q_G.y() < 0 ? 1.0 : -1.0) * R_WG.col(1);  // back towards the mid-plane
      add(q_W, n_W, off - spec_.backlash, spec_.lateral_material, true);
    }
  }
  return energy;
}

void SprocketContact::evaluate(const KinematicsView& kin, ForceOutput& out) const {
  const int n = out.cols;
  const std::array<const double*, 3> blocks{out.force, out.stiffness, out.damping};
  if (blocks != zero_blocks_ || !out.force) {
    std::fill(out.force, out.force + n, 0.0);
    if (out.stiffness) std::fill(out.stiffness, out.stiffness + n * n, 0.0);
    if (out.damping) std::fill(out.damping, out.damping + n * n, 0.0);
  }
  bool wrote = false;
  accumulate(kin, &out, nullptr, &wrote);
  zero_blocks_ = wrote ? std::array<const double*, 3>{} : blocks;
}

double SprocketContact::potential_energy(const KinematicsView& kin) const { return accumulate(kin, nullptr, nullptr); }

std::vector<SprocketContactPoint> SprocketContact::points(const KinematicsView& kin) const {
  std::vector<SprocketContactPoint> out;
  accumulate(kin, nullptr, &out);
  return out;
}

}  // namespace motive::plugins::tracks
