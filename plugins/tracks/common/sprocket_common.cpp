#include "sprocket_common.h"

#include "sprocket_visual.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace motive::plugins::tracks {

SprocketParams read_sprocket_params(const ConfigValue& config, const std::string& context,
                                    const std::vector<std::string>& data_path) {
  SprocketParams p;
  const ConfigValue& teeth = require(config, "Number Teeth");
  const double n = read_number(config, "Number Teeth");
  if (!(n >= 1) || n != std::floor(n) || n > 1000)
    throw ConfigError(teeth.where, "expected an integer >= 1, got " + teeth.describe() + context);
  p.num_teeth = static_cast<int>(n);
  p.gear_mass = read_number(config, "Gear Mass");
  if (!(p.gear_mass > 0))
    throw ConfigError(require(config, "Gear Mass").where,
                      "expected a number > 0 kg, got " + require(config, "Gear Mass").describe() + context);
  p.gear_inertia = read_vec3(config, "Gear Inertia");
  if (!(p.gear_inertia.minCoeff() > 0) || !p.gear_inertia.allFinite())
    throw ConfigError(require(config, "Gear Inertia").where, "expected three principal moments > 0 kg m^2, got " +
                                                                 require(config, "Gear Inertia").describe() + context);
  p.axle_inertia = read_number(config, "Axle Inertia");
  if (!(p.axle_inertia > 0))
    throw ConfigError(require(config, "Axle Inertia").where,
                      "expected a number > 0 kg m^2, got " + require(config, "Axle Inertia").describe() + context);
  p.separation = read_number(config, "Gear Separation");
  if (!(p.separation >= 0))
    throw ConfigError(require(config, "Gear Separation").where,
                      "expected a number >= 0 m, got " + require(config, "Gear Separation").describe() + context);
  p.lateral_backlash = read_number(config, "Lateral Backlash");
  if (!(p.lateral_backlash >= 0))
    throw ConfigError(require(config, "Lateral Backlash").where,
                      "expected a number >= 0 m, got " + require(config, "Lateral Backlash").describe() + context);
  p.material = read_contact_material(require(config, "Contact Material"), context).material;
  p.lateral_contact = read_bool(config, "Lateral Contact", true);
  p.full_profile = read_bool(config, "Full Profile Contact", false);
  if (const ConfigValue* t = config.find("Tangential Displacement Time")) {
    p.tangential_time = read_number(config, "Tangential Displacement Time");
    if (!(p.tangential_time > 0) || !std::isfinite(p.tangential_time))
      throw ConfigError(t->where, "expected a number > 0 s, got " + t->describe() + context);
  }
  const ConfigValue& profile = require(config, "Profile");
  p.assembly_radius = read_number(profile, "Assembly Radius");
  if (!(p.assembly_radius > 0))
    throw ConfigError(require(profile, "Assembly Radius").where,
                      "expected a number > 0 m, got " + require(profile, "Assembly Radius").describe() + context);
  p.addendum_radius = read_number(profile, "Addendum Radius");
  p.has_mesh = read_visual_mesh(config.find("Visualization"), "Mesh", data_path, p.mesh);
  return p;
}

SprocketBase::SprocketBase(std::string name, SprocketParams params, std::shared_ptr<const GearProfile> profile,
                           std::string context)
    : SprocketSubsystem(std::move(name)),
      params_(std::move(params)),
      profile_(std::move(profile)),
      context_(std::move(context)),
      law_time_(std::make_shared<double>(params_.tangential_time)) {}

Status SprocketBase::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    System& sys = ctx.system;
    if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
      throw std::runtime_error(context_.substr(1) + " '" + name_ + "' needs a chassis to turn on (BuildContext::attach_to)");
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.linear();
    BodySpec gear;
    gear.name = name_ + "_gear";
    gear.mass = params_.gear_mass;
    gear.inertia_B = params_.gear_inertia.asDiagonal();
    gear.position_W = X_WR.translation();
    gear.orientation_WB = Quat(R_WR);
    gear_ = sys.add_body(gear);
    system_ = &sys;
    // the revolute's z along the gear's y: columns x_R, -z_R, y_R
    Frame f;
    f.origin_W = gear.position_W;
    f.R_WF.col(0) = R_WR.col(0);
    f.R_WF.col(1) = -R_WR.col(2);
    f.R_WF.col(2) = R_WR.col(1);
    sys.add_revolute(name_ + "_revolute", ctx.attach_to, gear_, f);
    ShaftSpec axle;
    axle.name = name_ + "_axle";
    axle.inertia = params_.axle_inertia;
    axle_ = sys.add_shaft(axle);
    sys.add_shaft_body_coupling(name_ + "_axle_to_gear", axle_, gear_, kGround, -R_WR.col(1));
    summary_ = {};
    summary_.bodies = 1;
    summary_.shafts = 1;
    summary_.joints = 2;
  });
}

Status SprocketBase::engage(const std::vector<SprocketEngagement>& shoes, System& system) noexcept {
  return guarded([&] {
    if (gear_.index < 0) throw std::runtime_error(context_.substr(1) + " '" + name_ + "': engage before initialize");
    align_profile(shoes, system);
    // the notches as the band teeth's contact reads them, once (a band gear only)
    std::optional<BandGear2D> notches;
    if (profile_->band_shape()) notches = BandGear2D::from(*profile_);
    const detail::PairMaterial lateral =
        detail::combine(lateral_stop_material(), lateral_stop_material());
    const double m_gear = system.body_mass(gear_);
    for (std::size_t s = 0; s < shoes.size(); ++s) {
      const SprocketEngagement& e = shoes[s];
      if (e.pins.empty() && e.teeth.empty())
        throw std::runtime_error(context_.substr(1) + " '" + name_ + "': shoe " + std::to_string(s) +
                                 " gives neither pins nor teeth to engage");
      // one element per body carrying pins, teeth or the guide
      std::map<int, SprocketContactSpec> by_body;
      auto spec_for = [&](BodyId b) -> SprocketContactSpec& {
        if (b.index <= kGround.index || b.index >= system.num_bodies())
          throw std::runtime_error(context_.substr(1) + " '" + name_ + "': shoe " + std::to_string(s) +
                                   " names no body for its pins, teeth or guide");
        auto [it, fresh] = by_body.try_emplace(b.index);
        SprocketContactSpec& spec = it->second;
        if (fresh) {
          spec.gear = gear_;
          spec.body = b;
          spec.profile = profile_;
          spec.full_profile = params_.full_profile;
          spec.separation = params_.separation;
          spec.material = detail::combine(params_.material, e.material);
          spec.settings = system.contact_settings();
          spec.step = law_time_;
          const double m_body = system.body_mass(b);
          spec.effective_mass = system.body_fixed(b) ? m_gear : m_gear * m_body / (m_gear + m_body);
          spec.backlash = params_.lateral_backlash;
          spec.outer_radius = profile_->outer_radius();
          spec.lateral_material = lateral;
        }
        return spec;
      };
      for (const TrackPin& pin : e.pins) {
        if (!(pin.radius > 0))
          throw std::runtime_error(context_.substr(1) + " '" + name_ + "': shoe " + std::to_string(s) +
                                   " has a pin of radius <= 0");
        spec_for(pin.body).pins.push_back(pin);
      }
      for (const TrackTooth& tooth : e.teeth) {
        BandTooth2D outline;
        try {
          outline = BandTooth2D::from(tooth);
        } catch (const std::invalid_argument&) {
          throw std::runtime_error(context_.substr(1) + " '" + name_ + "': shoe " + std::to_string(s) +
                                   " has a tooth whose flank arcs cannot join its base and tip");
        }
        if (!notches)
          throw std::runtime_error(context_.substr(1) + " '" + name_ + "': shoe " + std::to_string(s) +
                                   " has band teeth, which this gear's profile has no notches for");
        SprocketContactSpec& spec = spec_for(tooth.body);
        spec.band_gear = *notches;
        // two teeth side by side meet the notches at the same points of
        // the 2-D test: Chrono tests the tread once
        if (std::none_of(spec.band_teeth.begin(), spec.band_teeth.end(),
                         [&](const BandTooth2D& t) { return t.same_outline(outline); }))
          spec.band_teeth.push_back(outline);
      }
      if (params_.lateral_contact && e.guide_body.index >= 0) {
        SprocketContactSpec& spec = spec_for(e.guide_body);
        spec.lateral = true;
        spec.guide_point_B = e.guide_point_B;
      }
      for (auto& [index, spec] : by_body) {
        spec.name = name_ + "_contact_" + std::to_string(s) + "_" + system.body_name(spec.body);
        contacts_.push_back(system.add_force_element(std::make_unique<SprocketContact>(std::move(spec))));
        ++summary_.forces;
      }
    }
  });
}

void SprocketBase::align_profile(const std::vector<SprocketEngagement>& shoes, const System& system) {
  // the circular mean, over the pitch, of where the pins (band teeth) near
  // the gear sit relative to the gaps' centres
  const BodyKinematics& G = system.body(gear_);
  const double beta = profile_->pitch_angle();
  const double reach = 1.2 * profile_->outer_radius();
  double sx = 0, sy = 0;
  auto vote = [&](BodyId b, const Vec3& p_B) {
    if (b.index < 0 || b.index >= system.num_bodies()) return;
    const Vec3 p_G = G.R_WB.transpose() * (system.body(b).point_W(p_B) - G.p_W);
    if (std::hypot(p_G.x(), p_G.z()) > reach) return;
    const double a = std::atan2(p_G.z(), p_G.x()) - profile_->phase();
    sx += std::cos(2 * std::numbers::pi * a / beta);
    sy += std::sin(2 * std::numbers::pi * a / beta);
  };
  for (const SprocketEngagement& e : shoes) {
    for (const TrackPin& pin : e.pins) vote(pin.body, pin.center_B);
    for (const TrackTooth& t : e.teeth) vote(t.body, t.base_center_B);
  }
  if (!(std::hypot(sx, sy) > 1e-9)) return;  // none near, or evenly spread: keep the file's phase
  alignment_ = beta / (2 * std::numbers::pi) * std::atan2(sy, sx);
  profile_ = std::make_shared<const GearProfile>(profile_->rotated(alignment_));
}

std::vector<VisualMesh> SprocketBase::visual_meshes() const {
  if (gear_.index < 0) return {};
  // engage() turned the profile by alignment_ counter-clockwise in (x, z),
  // a turn about -y: the drawing turns with it, so its teeth sit where the
  // contact's do
  const Mat3 R_GP = Eigen::AngleAxisd(-alignment_, Vec3::UnitY()).toRotationMatrix();
  std::vector<VisualMesh> out;
  if (params_.has_mesh) {
    VisualMesh m = params_.mesh;
    m.body = gear_;
    m.R_BM = R_GP;
    out.push_back(m);
    std::error_code ec;
    if (!m.path.empty() && std::filesystem::is_regular_file(m.path, ec)) return out;
  }
  VisualMesh plates;
  plates.body = gear_;
  plates.name = "tooth profile";
  GearPlateMesh g = gear_plate_mesh(*profile_, params_.separation);
  plates.vertices_M = std::move(g.vertices_G);  // the aligned profile: already in G
  plates.triangles_M = std::move(g.triangles);
  out.push_back(std::move(plates));
  return out;
}

double SprocketBase::contact_torque() const noexcept {
  if (!system_ || !system_->finalized()) return 0;
  try {
    // each element's generalized force on the gear: [F_W, torque_B]; y_B is the gear's axis
    double t = 0;
    for (ForceId f : contacts_) t += system_->force_on_node(f, 0)[4];
    return t;
  } catch (...) {
    return 0;
  }
}

}  // namespace motive::plugins::tracks
