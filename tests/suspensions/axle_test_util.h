// Helpers for the solid-axle tests: a rig that holds a suspension on a fixed
// chassis and drives each wheel centre's height (either side may be left
// free, for an axle with one motion), optionally with a steering mechanism
// whose link the axle's draglink attaches to; and an independent solution of
// the SolidAxle linkage from the file's hardpoints.
//
// The reference geometry (SolidAxleGeometry) knows nothing of the plugin: it
// moves the axle tube by a translation and a rotation vector, turns each
// knuckle about its kingpin (upper to lower point, carried by the tube) and
// the bell crank about the tube's z through its axle point, and finds (Newton,
// numerical Jacobian) the nine numbers for which every link, the trackbar,
// the draglink and the tierod keep their lengths, the bell crank's tierod
// point stays in the tierod's plane normal to the rod (the tierod's ends are
// mirror images, so the plane's normal is the rod's axis) and the wheel
// centres are at the requested heights.  Camber and toe follow from the
// rotated spin axes.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "wishbone_test_util.h"

namespace motive::test {

// A fixed chassis at the world origin, the suspension's frame on it (at
// X_VS), and per driven side a slider moved along world z by travel(t)
// carrying a plane the wheel centre stays in.  No gravity.  A steering, when
// given, is built first at X_VR and its link becomes the suspension's
// steering link.
struct AxleRig {
  System system;
  SubsystemPtr subsystem, steering;
  BodyId chassis;
  std::array<std::optional<ConstraintId>, 2> plane;
  Eigen::Isometry3d X_VS = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_VR = Eigen::Isometry3d::Identity();

  SuspensionSubsystem& suspension() const { return static_cast<SuspensionSubsystem&>(*subsystem); }
  const BodyKinematics& spindle(Side s) const { return system.body(suspension().spindle(s)); }
  const BodyKinematics& body(const std::string& name) const {
    const auto b = system.find_body(name);
    if (!b) throw std::runtime_error("test: no body " + name);
    return system.body(*b);
  }

  void build(const LoadedConfig& config, const std::array<std::optional<TimeFunction>, 2>& travel,
             const LoadedConfig* steering_config = nullptr) {
    Diagnostics d;
    subsystem = registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    ASSERT_EQ(d.num_errors(), 0) << d.to_string();
    ASSERT_STREQ(subsystem->category(), "Suspension");
    system.set_gravity(Vec3::Zero());
    BodySpec c;
    c.name = "chassis";
    c.mass = 2000;
    c.inertia_B = Vec3(1000, 3000, 3500).asDiagonal();
    c.fixed = true;
    chassis = system.add_body(c);
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    ctx.chassis = chassis;
    ctx.X_VR = X_VS;
    if (steering_config) {
      steering = registry().instantiate(steering_config->node(), {}, steering_config->data(), d);
      ASSERT_TRUE(steering) << d.to_string();
      BuildContext sc{system};
      sc.attach_to = chassis;
      sc.chassis = chassis;
      sc.X_VR = X_VR;
      const Status st = steering->initialize(sc);
      ASSERT_TRUE(st.ok) << st.message;
      ctx.steering_link = static_cast<SteeringSubsystem&>(*steering).steering_link();
    }
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      if (!travel[i]) continue;
      const Vec3 p = spindle(s).p_W;
      BodySpec b;
      b.name = std::string("slider") + (i ? "_R" : "_L");
      b.position_W = p;
      const BodyId slider = system.add_body(b);
      Frame f;
      f.origin_W = p;
      system.add_linear_actuator(b.name + "_drive", kGround, slider, f, *travel[i]);
      plane[i] = system.add_point_on_plane(b.name + "_plane", slider, suspension().spindle(s), f);
    }
    system.finalize();
  }

  // Steps to t_end, the steering input steering(t) set before each step.
  void run(double t_end, double step, const std::function<double(double)>& steering_input = {}) {
    while (system.time() < t_end - 1e-12) {
      DriverInputs in;
      if (steering_input) in.steering = steering_input(system.time());
      if (steering) {
        ASSERT_TRUE(steering->synchronize(system.time(), in).ok);
      }
      ASSERT_TRUE(subsystem->synchronize(system.time(), in).ok);
      system.step(step);
    }
  }
};

// Camber (positive: top outward) and toe (positive: front inward) of either
// wheel from its spin axis (the spindle's y, pointing to the vehicle's left
// on both sides).
inline double camber(const Vec3& axis, Side s) {
  const double z = axis.z() / axis.norm();
  return s == Side::Left ? std::asin(-z) : std::asin(z);
}
inline double toe(const Vec3& axis, Side s) {
  return s == Side::Left ? std::atan2(axis.x(), axis.y()) : std::atan2(-axis.x(), axis.y());
}
// Roll of a body about x (positive: left side up) from its y axis.
inline double roll(const Mat3& R_WB) { return std::atan2(R_WB(2, 1), R_WB(1, 1)); }

// ---- the reference geometry of a SolidAxle ----------------------------------

inline Vec3 mirrored(const Vec3& p) { return {p.x(), -p.y(), p.z()}; }

struct SolidAxlePoints {
  Vec3 tube_com, kingpin_upper, kingpin_lower, wheel_centre, upper_axle, upper_chassis, lower_axle, lower_chassis,
      tierod_knuckle, draglink_chassis, draglink_crank, crank_tierod, crank_axle;
  std::optional<std::pair<Vec3, Vec3>> trackbar;  // axle, chassis

  static SolidAxlePoints read(const ConfigValue& n) {
    SolidAxlePoints h;
    h.tube_com = vec3(n, "Axle Tube", "COM");
    h.kingpin_upper = vec3(n, "Knuckle", "Location Upper");
    h.kingpin_lower = vec3(n, "Knuckle", "Location Lower");
    h.wheel_centre = vec3(n, "Spindle", "COM");
    h.upper_axle = vec3(n, "Upper Link", "Location Axle");
    h.upper_chassis = vec3(n, "Upper Link", "Location Chassis");
    h.lower_axle = vec3(n, "Lower Link", "Location Axle");
    h.lower_chassis = vec3(n, "Lower Link", "Location Chassis");
    h.tierod_knuckle = vec3(n, "Tierod", "Location Knuckle");
    h.draglink_chassis = vec3(n, "Draglink", "Location Chassis");
    h.draglink_crank = vec3(n, "Draglink", "Location Bell Crank");
    h.crank_tierod = vec3(n, "Bell Crank", "Location Tierod");
    h.crank_axle = vec3(n, "Bell Crank", "Location Axle");
    if (n.find("Trackbar"))
      h.trackbar = std::make_pair(vec3(n, "Trackbar", "Location Axle"), vec3(n, "Trackbar", "Location Chassis"));
    return h;
  }
};

struct SolidAxleState {
  Vec3 translation;  // of the tube's centre
  Mat3 R_tube;
  double steer[2] = {0, 0};  // knuckle angles about the kingpins (upper to lower)
  double crank = 0;          // bell crank angle about the tube's z
  Vec3 wheel_centre[2], spin_axis[2];
};

class SolidAxleGeometry {
 public:
  // `spin_axis0`: the left spindle's design spin axis (camber and toe).
  SolidAxleGeometry(const SolidAxlePoints& h, const Vec3& spin_axis0) : h_(h), axis0_(spin_axis0) {}

  // The points of side s at design (left as given, right mirrored).
  static Vec3 side(const Vec3& p, int s) { return s == 0 ? p : mirrored(p); }

  SolidAxleState at(const Eigen::Matrix<double, 9, 1>& x) const {
    SolidAxleState st;
    st.translation = x.segment<3>(0);
    const Vec3 r = x.segment<3>(3);
    st.R_tube = r.norm() > 0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() : Mat3::Identity();
    st.steer[0] = x[6], st.steer[1] = x[7], st.crank = x[8];
    for (int s = 0; s < 2; ++s) {
      st.wheel_centre[s] = knuckle_point(st, s, side(h_.wheel_centre, s));
      // the right spindle's y is the mirror image of the left's, reversed
      // (it points to the vehicle's left too)
      const Vec3 a0 = s == 0 ? axis0_ : Vec3(-axis0_.x(), axis0_.y(), -axis0_.z());
      st.spin_axis[s] = knuckle_rotation(st, s) * st.R_tube * a0;
    }
    return st;
  }
  Vec3 tube_point(const SolidAxleState& st, const Vec3& p) const {
    return h_.tube_com + st.translation + st.R_tube * (p - h_.tube_com);
  }
  Mat3 knuckle_rotation(const SolidAxleState& st, int s) const {
    const Vec3 a = st.R_tube * (side(h_.kingpin_lower, s) - side(h_.kingpin_upper, s)).normalized();
    return Eigen::AngleAxisd(st.steer[s], a).toRotationMatrix();
  }
  Vec3 knuckle_point(const SolidAxleState& st, int s, const Vec3& p) const {
    const Vec3 k = tube_point(st, side(h_.kingpin_upper, s));
    return k + knuckle_rotation(st, s) * (tube_point(st, p) - k);
  }
  Vec3 crank_point(const SolidAxleState& st, const Vec3& p) const {
    const Vec3 c = tube_point(st, h_.crank_axle);
    return c + Eigen::AngleAxisd(st.crank, st.R_tube.col(2)) * (tube_point(st, p) - c);
  }

  // heights[s]: the wheel centre's travel (m) from design, or none (free);
  // draglink_shift: how far the draglink's steering end has moved.
  std::vector<double> residual(const Eigen::Matrix<double, 9, 1>& x,
                               const std::array<std::optional<double>, 2>& heights, const Vec3& draglink_shift) const {
    const SolidAxleState st = at(x);
    std::vector<double> r;
    const auto keep = [&](const Vec3& a0, const Vec3& a, const Vec3& c0, const Vec3& c) {
      r.push_back((a - c).norm() - (a0 - c0).norm());
    };
    for (int s = 0; s < 2; ++s) {
      for (const auto& [A, C] :
           {std::pair{h_.upper_axle, h_.upper_chassis}, std::pair{h_.lower_axle, h_.lower_chassis}})
        keep(side(A, s), tube_point(st, side(A, s)), side(C, s), side(C, s));
      if (heights[s]) r.push_back(st.wheel_centre[s].z() - (h_.wheel_centre.z() + *heights[s]));
    }
    if (h_.trackbar)
      keep(h_.trackbar->first, tube_point(st, h_.trackbar->first), h_.trackbar->second, h_.trackbar->second);
    keep(h_.draglink_crank, crank_point(st, h_.draglink_crank), h_.draglink_chassis,
         h_.draglink_chassis + draglink_shift);
    const Vec3 tl0 = h_.tierod_knuckle, tr0 = mirrored(h_.tierod_knuckle);
    const Vec3 tl = knuckle_point(st, 0, tl0), tr = knuckle_point(st, 1, tr0);
    keep(tl0, tl, tr0, tr);
    // the crank's point in the rod's plane normal to the rod
    const double along0 = (h_.crank_tierod - tl0).dot((tr0 - tl0).normalized());
    r.push_back((crank_point(st, h_.crank_tierod) - tl).dot((tr - tl).normalized()) - along0);
    return r;
  }

  SolidAxleState solve(const std::array<std::optional<double>, 2>& heights,
                       const Vec3& draglink_shift = Vec3::Zero()) const {
    using V9 = Eigen::Matrix<double, 9, 1>;
    V9 x = V9::Zero();
    const auto F = [&](const V9& y) {
      const std::vector<double> r = residual(y, heights, draglink_shift);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()));
    };
    Eigen::VectorXd r = F(x);
    EXPECT_EQ(r.size(), 9) << "the reference needs as many conditions as unknowns";
    for (int it = 0; it < 60 && r.norm() > 1e-14; ++it) {
      Eigen::MatrixXd J(r.size(), 9);
      for (int j = 0; j < 9; ++j) {
        V9 dx = V9::Zero();
        dx[j] = 1e-7;
        J.col(j) = (F(x + dx) - F(x - dx)) / 2e-7;
      }
      x -= J.fullPivLu().solve(r);
      r = F(x);
    }
    EXPECT_LT(r.norm(), 1e-11) << "reference geometry did not converge";
    return at(x);
  }

 private:
  SolidAxlePoints h_;
  Vec3 axis0_;
};

}  // namespace motive::test
