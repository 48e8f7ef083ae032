// Wheel Wheel: Chrono::Vehicle's wheel, a mass and inertia carried by the
// spindle, read from Chrono's files as they are ("Mass", "Inertia": principal
// moments in the spindle's axes, y the spin axis; "Visualization" is for
// display: its "Mesh Filename" is offered to the replay through
// VisualShapesPort).  initialize() adds them to the spindle body
// (System::add_body_mass), as Chrono's ChWheel does: no body of its own, no
// lock joint (which had cost six coordinates and six constraint equations a
// wheel, a sixth of the HMMWV's iteration matrix).
#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

// Chrono::Vehicle Wheel (release 9/10): "Mesh Filename" resolved against the
// vehicle data folder; "Radius" and "Width" size the cylinder Chrono draws
// when there is no mesh (Motive draws the tire's own radius and width).
constexpr motive_param kVisualParams[] = {
    string("Mesh Filename", "Wavefront OBJ file of the rim, in the spindle frame of a left wheel (Chrono's "
                            "vehicle data folder: \"hmmwv/hmmwv_rim.obj\"); display only, skipped with a "
                            "warning when absent").optional(),
    number("Radius", "m", "rim radius, for display").at_least(0).optional(),
    number("Width", "m", "rim width, for display").at_least(0).optional(),
};

constexpr motive_param kParams[] = {
    number("Mass", "kg", "wheel (rim) mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    object("Visualization", kVisualParams, "mesh, radius and width, for display only").optional(),
};

class Wheel final : public WheelSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "Wheel";
  static constexpr const char* kMeaning = "mass and inertia carried by the spindle";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double mass = 1;              // kg
    Vec3 inertia = Vec3::Ones();  // kg m^2, spindle axes
    bool has_mesh = false;        // "Visualization" "Mesh Filename" given
    VisualMesh mesh;              // its file; body and pose per spindle
  };

  Wheel(const ConfigValue& config, const CreateContext& context)
      : WheelSubsystem(read_string(config, "Name", "wheel")) {
    p_.mass = read_number(config, "Mass");
    p_.inertia = read_vec3(config, "Inertia");
    p_.has_mesh = read_visual_mesh(config.find("Visualization"), "Mesh Filename", context.data_path, p_.mesh);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= ctx.system.num_bodies())
        throw std::runtime_error("[Wheel Wheel] '" + name_ +
                                 "' needs a spindle to attach to (BuildContext::attach_to)");
      ctx.system.add_body_mass(ctx.attach_to, p_.mass, p_.inertia.asDiagonal());
      summary_ = {};
      if (p_.has_mesh) {
        // Chrono's ChWheel draws a right wheel's mesh turned half a turn
        // about z, so the rim's outer face looks outward; the side is the
        // spindle's, right when it lies at y < 0 in the vehicle frame
        VisualMesh m = p_.mesh;
        m.body = ctx.attach_to;
        const Vec3 p_V = ctx.X_WV.inverse() * ctx.system.body(ctx.attach_to).p_W;
        if (p_V.y() < 0) m.R_BM = Vec3(-1, -1, 1).asDiagonal();
        meshes_.push_back(m);  // one per spindle (a shared file may serve both sides)
      }
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  double mass() const noexcept override { return p_.mass; }
  Vec3 inertia() const noexcept override { return p_.inertia; }
  std::vector<VisualMesh> visual_meshes() const override { return meshes_; }

 private:
  Params p_;
  BuildSummary summary_;
  std::vector<VisualMesh> meshes_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_wheel", "0.1.0", motive::plugins::Wheel)
