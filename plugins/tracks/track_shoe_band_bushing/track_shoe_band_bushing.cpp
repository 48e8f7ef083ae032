// TrackShoe TrackShoeBandBushing: Chrono::Vehicle's segmented band-track
// shoe (ChTrackShoeBand, ChTrackShoeBandBushing and TrackShoeBandBushing,
// release 9/10), read from Chrono's files as they are: a rigid tread (with
// its two teeth) and "Number Segments" rigid web segments, joined in a chain
// by 6-DOF bushings of the file's "Bushing Data".
//
// Geometry (Chrono's Construct and Connect): pitch = "Tooth Base Length" t_b
// + web "Length" l_w; the tread spans t_b, each web segment l_w / n.  The
// track assembly gives the shoe frame S at the middle of the pitch
// (plugin_api/subsystem.h: x along the belt towards the next shoe, y
// lateral, z into the loop), so the tread's centre is at x = -l_w/2 and web
// segment i's at x = -p/2 + t_b + (i + 1/2) l_w / n.  Each segment has the
// web's mass / n and, as Chrono (which marks it a to-do), the whole web's
// inertia.  Bushings: tread front (x = +t_b/2) to segment 0, segment i's
// front to segment i + 1, the last segment's front to the next shoe's tread
// (connect()).  Each is Chrono's ChJoint REVOLUTE with bushing data: linear
// "Stiffness/Damping Linear" along all three axes, "Stiffness/Damping
// Rotational" about x and z, the "DOF" rotational entries about the pin (y);
// the "DOF" linear entries have no effect on a revolute bushing (read and
// checked only).  The bushings rest in the assembled pose.  The track
// assembly's own "Bushing Data" / "RSDA Data" do not apply (Chrono's band
// shoes use the shoe file's).
//
// Contact (Chrono's AddShoeContact / AddWebContact): on the tread, the guide
// box ("Guide Pin": Dimensions, Offset along x) on the web's inner face, the
// body box (t_b x "Belt Width" x web thickness) and the tread pad ("Tread":
// Length x Belt Width x Thickness) below the web (ground contact, "Pad
// Material"); the guide ("Guide Material") and body ("Body Material") touch
// the wheels.  Each web segment is a box (l_w / n x Belt Width x web
// thickness, "Body Material") that, as in Chrono, touches both the wheels and
// the ground.  The teeth (two, at y = +-(Belt Width - Tooth Width) / 2,
// standing on the web's inner face) are what the band sprocket engages
// (engagement()), with the "Tooth Material".
#include "../common/contact_material.h"
#include "../common/shoe_shapes.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kTread[] = {
    number("Mass", "kg", "tread mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of the tread, shoe axes").greater_than(0),
    number("Length", "m", "length of the tread pad along the belt").greater_than(0),
    number("Thickness", "m", "thickness of the tread pad").greater_than(0),
    number("Tooth Tip Length", "m", "length of a tooth's tip along the belt").greater_than(0),
    number("Tooth Base Length", "m", "length of a tooth's base; the tread's pin-to-pin length").greater_than(0),
    number("Tooth Width", "m", "lateral width of a tooth").greater_than(0),
    number("Tooth Height", "m", "height of a tooth above the web").greater_than(0),
    number("Tooth Arc Radius", "m", "radius of the teeth's circular flanks").greater_than(0),
};
constexpr motive_param kWeb[] = {
    integer("Number Segments", "rigid web segments between two treads").at_least(1),
    number("Mass", "kg", "mass of the whole web").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, given to each segment (as Chrono)").greater_than(0),
    number("Length", "m", "length of the whole web along the belt").greater_than(0),
    number("Thickness", "m", "web thickness").greater_than(0),
};
constexpr motive_param kGuide[] = {
    vector3("Dimensions", "m", "guide box full lengths").greater_than(0),
    number("Offset", "m", "x of the guide box on the tread"),
};
constexpr motive_param kBushingDof[] = {
    number("Stiffness Linear", "N/m", "a revolute bushing has no free translation: not used").at_least(0),
    number("Damping Linear", "N s/m", "not used").at_least(0),
    number("Stiffness Rotational", "N m/rad", "about the pin").at_least(0),
    number("Damping Rotational", "N m s/rad", "about the pin").at_least(0),
};
constexpr motive_param kBushing[] = {
    number("Stiffness Linear", "N/m", "along each axis").at_least(0),
    number("Damping Linear", "N s/m", "along each axis").at_least(0),
    number("Stiffness Rotational", "N m/rad", "about the axes other than the pin").at_least(0),
    number("Damping Rotational", "N m s/rad", "about the axes other than the pin").at_least(0),
    object("DOF", kBushingDof, "the pin's free direction"),
};
constexpr motive_param kMaterials[] = {
    object("Pad Material", tracks::kContactMaterialParams, "tread pad (ground contact)"),
    object("Body Material", tracks::kContactMaterialParams, "tread body and web (wheel contact)"),
    object("Guide Material", tracks::kContactMaterialParams, "guide box (wheel contact)"),
    object("Tooth Material", tracks::kContactMaterialParams, "teeth (sprocket contact)"),
};
constexpr motive_param kParams[] = {
    number("Belt Width", "m", "lateral width of the band").greater_than(0),
    number("Shoe Height", "m", "thickness across the belt; the pins lie at its middle").greater_than(0),
    object("Tread", kTread, "the tread body and its teeth"),
    object("Web", kWeb, "the web segments"),
    object("Guide Pin", kGuide, "the guide box"),
    object("Bushing Data", kBushing, "the bushings between tread and web segments"),
    object("Contact Materials", kMaterials, "contact materials"),
    any("Visualization", "for display: its \"Mesh\" (Chrono's vehicle data folder, the body's frame) is "
        "drawn when the file exists; \"Primitives\" are not (the contact shapes are)").optional(),
};

constexpr const char* kContext = " [TrackShoe TrackShoeBandBushing]";

struct Params {
  double belt_width = 0.3, height = 0.06;  // m
  double tread_mass = 1.8;                 // kg
  Vec3 tread_inertia = Vec3::Ones();       // kg m^2
  double tread_length = 0.075, tread_thickness = 0.016;
  double tooth_tip = 0.013, tooth_base = 0.055, tooth_width = 0.05, tooth_height = 0.04, tooth_arc = 0.056;
  int segments = 1;
  double web_mass = 0.33, web_length = 0.035, web_thickness = 0.02;
  Vec3 web_inertia = Vec3::Ones();
  Vec3 guide_dimensions = Vec3::Ones();
  double guide_offset = 0;
  Vec6 bushing_stiffness = Vec6::Zero();  // N/m x3, N m/rad about x, y (the pin), z
  Vec6 bushing_damping = Vec6::Zero();
  ContactMaterial pad, body, guide, tooth;
};

class TrackShoeBandBushing final : public TrackShoeSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "TrackShoeBandBushing";
  static constexpr const char* kMeaning = "a rigid tread and web segments joined by bushings (segmented band track)";
  static std::span<const motive_param> parameters() { return kParams; }

  TrackShoeBandBushing(const ConfigValue& config, const CreateContext& context)
      : TrackShoeSubsystem(read_string(config, "Name", "track_shoe_band_bushing")) {
    has_mesh_ = read_visual_mesh(config.find("Visualization"), "Mesh", context.data_path, mesh_);
    p_.belt_width = read_number(config, "Belt Width");
    p_.height = read_number(config, "Shoe Height");
    const ConfigValue& t = require(config, "Tread");
    p_.tread_mass = read_number(t, "Mass");
    p_.tread_inertia = read_vec3(t, "Inertia");
    p_.tread_length = read_number(t, "Length");
    p_.tread_thickness = read_number(t, "Thickness");
    p_.tooth_tip = read_number(t, "Tooth Tip Length");
    p_.tooth_base = read_number(t, "Tooth Base Length");
    p_.tooth_width = read_number(t, "Tooth Width");
    p_.tooth_height = read_number(t, "Tooth Height");
    p_.tooth_arc = read_number(t, "Tooth Arc Radius");
    if (!(p_.tooth_tip <= p_.tooth_base))
      throw ConfigError(require(t, "Tooth Tip Length").where,
                        "expected a tooth tip no longer than its base (" + std::to_string(p_.tooth_base) + " m), got " +
                            require(t, "Tooth Tip Length").describe() + kContext);
    if (!(p_.tooth_width <= 0.5 * p_.belt_width))
      throw ConfigError(require(t, "Tooth Width").where,
                        "expected two teeth side by side within the Belt Width (at most " +
                            std::to_string(0.5 * p_.belt_width) + " m each), got " + require(t, "Tooth Width").describe() +
                            kContext);
    // the flanks are arcs through the base and tip corners: the radius must
    // reach across (Chrono's CalcCircleCenter takes a square root of it)
    const double flank = std::hypot(0.5 * (p_.tooth_base - p_.tooth_tip), p_.tooth_height);
    if (!(p_.tooth_arc >= 0.5 * flank))
      throw ConfigError(require(t, "Tooth Arc Radius").where,
                        "expected at least half the flank's chord (" + std::to_string(0.5 * flank) + " m), got " +
                            require(t, "Tooth Arc Radius").describe() + kContext);
    const ConfigValue& w = require(config, "Web");
    p_.segments = static_cast<int>(read_number(w, "Number Segments"));
    p_.web_mass = read_number(w, "Mass");
    p_.web_inertia = read_vec3(w, "Inertia");
    p_.web_length = read_number(w, "Length");
    p_.web_thickness = read_number(w, "Thickness");
    const ConfigValue& g = require(config, "Guide Pin");
    p_.guide_dimensions = read_vec3(g, "Dimensions");
    p_.guide_offset = read_number(g, "Offset");
    const ConfigValue& b = require(config, "Bushing Data");
    const ConfigValue& dof = require(b, "DOF");
    const double kl = read_number(b, "Stiffness Linear"), dl = read_number(b, "Damping Linear");
    const double kr = read_number(b, "Stiffness Rotational"), dr = read_number(b, "Damping Rotational");
    (void)read_number(dof, "Stiffness Linear"), (void)read_number(dof, "Damping Linear");
    const double kp = read_number(dof, "Stiffness Rotational"), dp = read_number(dof, "Damping Rotational");
    p_.bushing_stiffness << kl, kl, kl, kr, kp, kr;
    p_.bushing_damping << dl, dl, dl, dr, dp, dr;
    const ConfigValue& m = require(config, "Contact Materials");
    p_.pad = tracks::read_contact_material(require(m, "Pad Material"), kContext).material;
    p_.body = tracks::read_contact_material(require(m, "Body Material"), kContext).material;
    p_.guide = tracks::read_contact_material(require(m, "Guide Material"), kContext).material;
    p_.tooth = tracks::read_contact_material(require(m, "Tooth Material"), kContext).material;
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      const Eigen::Isometry3d X_WS = ctx.X_WR();
      const Quat q_WS(X_WS.rotation());
      summary_ = {};
      const double rear = -0.5 * pitch();
      const double seg = p_.web_length / p_.segments;

      BodySpec b;
      b.name = name_ + "_tread";
      b.mass = p_.tread_mass;
      b.inertia_B = p_.tread_inertia.asDiagonal();
      b.position_W = X_WS * Vec3(rear + 0.5 * p_.tooth_base, 0, 0);
      b.orientation_WB = q_WS;
      tread_ = sys.add_body(b);
      ++summary_.bodies;
      const double wt = p_.web_thickness;
      tracks::add_shoe_box(sys, tread_, name_ + "_guide", p_.guide_dimensions,
                           Vec3(p_.guide_offset, 0, 0.5 * wt + 0.5 * p_.guide_dimensions.z()), p_.guide,
                           kContactMaskShoeWheel);
      tracks::add_shoe_box(sys, tread_, name_ + "_body", Vec3(p_.tooth_base, p_.belt_width, wt), Vec3::Zero(), p_.body,
                           kContactMaskShoeWheel);
      tracks::add_shoe_box(sys, tread_, name_ + "_pad", Vec3(p_.tread_length, p_.belt_width, p_.tread_thickness),
                           Vec3(0, 0, -0.5 * (wt + p_.tread_thickness)), p_.pad, kContactMaskShoeGround);

      web_.clear();
      for (int i = 0; i < p_.segments; ++i) {
        BodySpec s;
        s.name = name_ + "_web_" + std::to_string(i);
        s.mass = p_.web_mass / p_.segments;
        s.inertia_B = p_.web_inertia.asDiagonal();
        s.position_W = X_WS * Vec3(rear + p_.tooth_base + (i + 0.5) * seg, 0, 0);
        s.orientation_WB = q_WS;
        web_.push_back(sys.add_body(s));
        ++summary_.bodies;
        tracks::add_shoe_box(sys, web_.back(), s.name + "_box", Vec3(seg, p_.belt_width, wt), Vec3::Zero(), p_.body,
                             kContactMaskShoeGround | kContactMaskShoeWheel);
      }
      // the bushings inside the shoe: tread to segment 0, segment i to i + 1
      add_bushing(sys, name_ + "_bushing_0", tread_, web_[0], 0.5 * p_.tooth_base);
      for (int i = 0; i + 1 < p_.segments; ++i)
        add_bushing(sys, name_ + "_bushing_" + std::to_string(i + 1), web_[i], web_[i + 1], 0.5 * seg);
      summary_.forces += p_.segments;
    });
  }

  Status connect(const TrackShoeSubsystem& next, const TrackShoeConnection&, System& sys) noexcept override {
    return guarded([&] {
      if (tread_.index < 0) throw std::runtime_error(name_ + ": connect before initialize" + kContext);
      const BodyId other = next.body();
      if (other.index < 0 || other.index >= sys.num_bodies())
        throw std::runtime_error(name_ + ": the next shoe has no body" + kContext);
      add_bushing(sys, name_ + "_bushing_" + std::to_string(p_.segments), web_.back(), other,
                  0.5 * p_.web_length / p_.segments);
      ++summary_.forces;
    });
  }

  SprocketEngagement engagement() const noexcept override {
    SprocketEngagement e;
    e.material = p_.tooth;
    for (double side : {0.5, -0.5}) {
      TrackTooth t;
      t.body = tread_;
      t.base_center_B = Vec3(0, side * (p_.belt_width - p_.tooth_width), 0.5 * p_.web_thickness);
      t.base_length = p_.tooth_base;
      t.tip_length = p_.tooth_tip;
      t.height = p_.tooth_height;
      t.width = p_.tooth_width;
      t.arc_radius = p_.tooth_arc;
      // Chrono's band sprocket takes the tip at Tooth Height + Tread
      // Thickness / 2 from the tread's centre (the base is at Web
      // Thickness / 2): ChSprocketBand.cpp, m_tread_tip_height
      t.tip_contact_height = p_.tooth_height + 0.5 * (p_.tread_thickness - p_.web_thickness);
      e.teeth.push_back(t);
    }
    return e;
  }

  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  double pitch() const noexcept override { return p_.tooth_base + p_.web_length; }
  double height() const noexcept override { return p_.height; }
  BodyId body() const noexcept override { return tread_; }
  // the file's "Visualization" "Mesh" on the tread body (Chrono draws it in the
  // body's frame); the replay skips it with a warning when the file is absent
  std::vector<VisualMesh> visual_meshes() const override {
    if (!has_mesh_ || tread_.index < 0) return {};
    VisualMesh m = mesh_;
    m.body = tread_;
    return {m};
  }

 private:
  // A bushing at x_A along a's x axis (a's front pin), in a's axes, resting
  // in the assembled pose.
  void add_bushing(System& sys, const std::string& name, BodyId a, BodyId c, double x_A) const {
    const BodyKinematics& k = sys.body(a);
    BushingSpec s;
    s.name = name;
    s.body_A = a;
    s.body_C = c;
    s.frame = Frame{k.p_W + k.R_WB * Vec3(x_A, 0, 0), k.R_WB};
    s.stiffness = p_.bushing_stiffness;
    s.damping = p_.bushing_damping;
    sys.add_bushing(s);
  }

  Params p_;
  BodyId tread_{-1};
  bool has_mesh_ = false;  // "Visualization" names a "Mesh"
  VisualMesh mesh_;
  std::vector<BodyId> web_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_shoe_band_bushing", "0.1.0", motive::plugins::TrackShoeBandBushing)
