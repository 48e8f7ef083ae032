#include "force_element_tire.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace motive::plugins {

ForceElementTire::ForceElementTire(std::string name, double unloaded_radius, double width, double default_mu,
                                   tire_common::ContactMethod method)
    : TireSubsystem(std::move(name)),
      contact_radius_(unloaded_radius),
      contact_width_(width),
      default_mu_(default_mu),
      method_(method) {}

void ForceElementTire::set_properties(double unloaded_radius, double width, double mass, const Vec3& inertia,
                                      double default_mu, tire_common::ContactMethod method) {
  contact_radius_ = unloaded_radius;
  contact_width_ = width;
  mass_ = mass;
  inertia_ = inertia;
  default_mu_ = default_mu;
  method_ = method;
}

Status ForceElementTire::initialize(const BuildContext& ctx) noexcept {
  system_ = &ctx.system;
  wheel_ = ctx.attach_to;
  return {};
}

Status ForceElementTire::synchronize(double time, const DriverInputs&) noexcept {
  patch_ = tire_common::Patch{};
  report_ = Report{};
  if (!system_ || wheel_.index <= 0) return {};
  return guarded([&] {
    patch_ = tire_common::find_contact(wheel_kinematics(), terrain_, default_mu_, contact_radius_, contact_width_,
                                       method_);
    if (!patch_.in_contact) return;
    const Output out = evaluate(patch_, time);
    if (!out.force_K.allFinite() || !out.moment_K.allFinite())
      throw std::runtime_error("tire " + name_ + ": non-finite force at t = " + std::to_string(time) + " s");
    report_.in_contact = out.force_K.z() > 0;
    report_.point_W = patch_.p_W;
    report_.R_WK = patch_.R_WK;
    report_.force_K = out.force_K;
    report_.moment_K = out.moment_K;
    report_.deflection = patch_.deflection;
    report_.longitudinal_slip = out.kappa;
    report_.slip_angle = out.alpha;
    report_.camber = patch_.camber;
    tire_common::apply(*system_, wheel_, patch_, out.force_K, out.moment_K);
  });
}

Status ForceElementTire::advance(double step) noexcept {
  vehicle_step_ = step;
  if (step <= 0) return {};
  const int n = std::max(1, static_cast<int>(std::ceil(step / step_ - 1e-9)));
  const double h = step / n;
  return guarded([&] {
    if (!find_contact_after_step_) {
      for (int i = 0; i < n; ++i) integrate(patch_, h);
      return;
    }
    tire_common::Patch now;
    if (system_ && wheel_.index > 0)
      now = tire_common::find_contact(wheel_kinematics(), terrain_, default_mu_, contact_radius_, contact_width_,
                                      method_);
    for (int i = 0; i < n; ++i) integrate(now, h);
  });
}

BodyKinematics ForceElementTire::wheel_kinematics() const {
  return tire_common::offset_along_spin_axis(system_->body(wheel_), wheel_offset_);
}

tire_common::ContactMethod read_contact_method(const ConfigValue& config) {
  const std::string m = read_string(config, "Contact Method", "single point");
  if (m == "single point") return tire_common::ContactMethod::SinglePoint;
  if (m == "four point") return tire_common::ContactMethod::FourPoint;
  throw ConfigError(require(config, "Contact Method").where,
                    "\"Contact Method\" is \"" + m + "\"; expected \"single point\" or \"four point\"");
}

}  // namespace motive::plugins
