// The interfaces templates implement, one per category, and the contract they
// all share.
//
// Life of a subsystem (the Synchronize/Advance contract):
//   1. created by its template's factory from a validated config node; it
//      parses its parameters once, into its own Params struct;
//   2. initialize(ctx): builds its bodies, shafts, joints and force elements
//      into ctx.system, placed relative to its own reference frame R, which
//      the vehicle puts at X_VR in the vehicle frame V (the vehicle frame is at
//      X_WV in the world W at assembly).  It keeps the ids it needs;
//   3. every step at time t: synchronize(t, inputs) reads the driver inputs
//      and the kernel state and sets its loads (external forces, clutch
//      modulations, shaft torques) for the step; then the kernel steps the
//      system; then advance(h) integrates whatever internal states the
//      subsystem keeps outside the kernel (a brake temperature, a tire's slip
//      lag) over the same step h.
// Every call returns a Status instead of throwing (nothing thrown crosses the
// library boundary; wrap a body with motive::guarded).
#pragma once

#include "motive/kernel/system.h"
#include "motive/plugin_api/config.h"

#include <Eigen/Geometry>

#include <array>
#include <exception>
#include <limits>
#include <memory>
#include <vector>
#include <string>
#include <utility>

namespace motive {

// Success, or a message naming the subsystem and what went wrong.
struct Status {
  bool ok = true;
  std::string message;
  static Status error(std::string m) { return {false, std::move(m)}; }
};

// Runs f, turning any exception into a Status.
template <class F>
Status guarded(F&& f) noexcept {
  try {
    f();
    return {};
  } catch (const std::exception& e) {
    return Status::error(e.what());
  } catch (...) {
    return Status::error("unknown exception");
  }
}

// Driver commands, all dimensionless.
struct DriverInputs {
  // `gear` when the driver asks for no gear change.
  static constexpr int kKeepGear = std::numeric_limits<int>::min();

  double steering = 0;  // [-1, 1], positive turns left
  double throttle = 0;  // [0, 1]
  double braking = 0;   // [0, 1]
  double clutch = 0;    // [0, 1], 1 disengaged
  // The gear a manual transmission is asked to select: -1 reverse, 0
  // neutral, 1..n forward; kKeepGear keeps the current one.  Automatic
  // transmissions ignore it.
  int gear = kKeepGear;
};

// What a subsystem builds into and where.
struct BuildContext {
  explicit BuildContext(System& s) : system(s) {}

  System& system;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();  // vehicle frame in world, at assembly
  Eigen::Isometry3d X_VR = Eigen::Isometry3d::Identity();  // this subsystem's reference frame in V
  BodyId attach_to = kGround;  // the body it connects to (chassis, spindle...), ground if none
  // A steered suspension's tierods attach to this body (the steering
  // mechanism's link) instead of attach_to; index -1 when not steered.
  BodyId steering_link{-1};

  BodyId tierod_anchor() const { return steering_link.index >= 0 ? steering_link : attach_to; }

  // Ports the vehicle assembly fills for the categories that need them
  // (index -1 / empty when not given):
  BodyId chassis{-1};        // the chassis body, for subsystems that react on it
                             // (steering, driveline, engine block, anti-roll bar)
  BodyId reaction_body{-1};  // brakes: the body the caliper sits on (upright or chassis)
  std::vector<std::array<ShaftId, 2>> driven_axles;  // drivelines: (left, right) axle shafts
                                                     // of each driven axle, front to rear
  ShaftId input_shaft{-1};   // transmissions: the engine's crankshaft
  ShaftId output_shaft{-1};  // transmissions: the driveline's driveshaft
  std::array<BodyId, 2> antiroll_bodies{BodyId{-1}, BodyId{-1}};  // anti-roll bars: the
                             // suspension's (left, right) droplink bodies
  // Suspensions: the (left, right) beams of the subchassis the axle names
  // ("Subchassis Index"), index -1 when none.  The suspension chooses which
  // of its chassis points sit on them (Chrono's ChSuspension::Initialize
  // gets the subchassis; a three-link axle hangs its springs on GetBeam).
  std::array<BodyId, 2> subchassis_beams{BodyId{-1}, BodyId{-1}};

  // The body a suspension's chassis point on `side` attaches to when Chrono
  // puts that point on the subchassis: the beam if given, else attach_to.
  BodyId subchassis_beam_or_chassis(int side) const {
    const BodyId beam = subchassis_beams[side == 0 ? 0 : 1];
    return beam.index >= 0 ? beam : attach_to;
  }

  Eigen::Isometry3d X_WR() const { return X_WV * X_VR; }
};

class Subsystem;

// Builds the subsystems a composite template (a vehicle) refers to.  The
// host implements it; a template must not keep it beyond its own creation.
class SubsystemFactory {
 public:
  virtual ~SubsystemFactory() = default;
  // The subsystem described by the file that `referring_object[key]` names
  // (Chrono's {"Input File": ...} objects, or an axle's "Suspension Input
  // File"), validated against its template first.  Null when it cannot be
  // built; the reason is then already reported with its file and pointer.
  virtual std::shared_ptr<Subsystem> create(const ConfigValue& referring_object, const std::string& key) noexcept = 0;
};

// What a template's factory gets besides its config node.
struct CreateContext {
  std::string type;                   // "Chassis"
  std::string template_name;          // "RigidChassis"
  std::string file;                   // the config file the node comes from
  std::vector<std::string> data_path; // folders that data files resolve against, in order
  SubsystemFactory* factory = nullptr; // children of a composite template; null outside a config tree
};

// Counts of what initialize() added, for `motive validate`.
struct BuildSummary {
  int bodies = 0;
  int shafts = 0;
  int joints = 0;
  int forces = 0;
};

class Subsystem {
 public:
  virtual ~Subsystem() = default;
  // The config "Type" of the subsystem's category ("Chassis", ...).
  virtual const char* category() const noexcept = 0;
  virtual Status initialize(const BuildContext& ctx) noexcept = 0;
  virtual Status synchronize(double time, const DriverInputs& inputs) noexcept = 0;
  virtual Status advance(double step) noexcept = 0;
  virtual BuildSummary built() const noexcept = 0;

  // State the subsystem keeps outside the kernel (a brake temperature, a
  // controller integral), as doubles, so that the vehicle can store it in its
  // state block with the kernel's and a copy is a checkpoint.  Subsystems
  // whose state is all in the kernel keep the defaults.
  virtual int num_states() const noexcept { return 0; }
  virtual void save_state(double* out) const noexcept { (void)out; }
  virtual void restore_state(const double* in) noexcept { (void)in; }

  const std::string& name() const noexcept { return name_; }
  // A composite gives each child a name unique in the vehicle before
  // initialize() (one wheel file serves four wheels); templates name their
  // kernel elements after name().
  void rename(std::string name) noexcept { name_ = std::move(name); }

 protected:
  explicit Subsystem(std::string name) : name_(std::move(name)) {}
  std::string name_;
};

enum class Side { Left = 0, Right = 1 };

// ---- wheeled vehicles -----------------------------------------------------

// A composite: a vehicle made of the subsystems its file refers to, created
// through CreateContext::factory.  The run loop synchronizes and advances the
// vehicle, which does so for its children in the order it built them.
class VehicleSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Vehicle";
  const char* category() const noexcept override { return kCategory; }
  virtual int num_children() const noexcept = 0;
  virtual Subsystem* child(int index) const noexcept = 0;
  virtual BodyId chassis_body() const noexcept = 0;
  // Channels a vehicle adds to a run's output beyond the common ones (a
  // tracked vehicle's sprocket speeds and track tensions): name with its
  // unit, "track_tension_L [N]", and value as of the last step; the same
  // names in the same order every step.
  struct Channel {
    std::string name;
    double value = 0;
  };
  virtual std::vector<Channel> channels() const { return {}; }

 protected:
  using Subsystem::Subsystem;
};

class ChassisSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Chassis";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId body() const noexcept = 0;
  virtual double mass() const noexcept = 0;                        // kg
  virtual Vec3 com_R() const noexcept = 0;                          // centre of mass in R, m
  virtual Eigen::Isometry3d driver_position_R() const noexcept = 0; // driver's eye frame in R
  // Where a rear unit connects (Chrono's "Rear Connector Location"), in R, m.
  virtual Vec3 rear_connector_R() const noexcept { return Vec3::Zero(); }

 protected:
  using Subsystem::Subsystem;
};

// The rear unit of an articulated vehicle, or a trailer's chassis.
class ChassisRearSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "ChassisRear";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId body() const noexcept = 0;
  virtual double mass() const noexcept = 0;               // kg
  virtual Vec3 com_R() const noexcept = 0;                // centre of mass in R, m
  virtual Vec3 front_connector_R() const noexcept = 0;    // where it joins the unit in front, m
  virtual Vec3 rear_connector_R() const noexcept { return Vec3::Zero(); }  // where a further unit joins, m

 protected:
  using Subsystem::Subsystem;
};

// The joint between a unit and the rear unit behind it (an articulation, a
// hitch, a torsion joint).  The vehicle builds it with attach_to = the rear
// unit's body, chassis = the front unit's body, and X_VR = the connector
// frame: origin at the rear unit's front connector, axes of the rear unit's
// reference frame (Chrono's ChChassisConnector::Initialize frame).
// synchronize() may read the driver's steering (an articulated vehicle
// steers by its connector).
class ChassisConnectorSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "ChassisConnector";
  const char* category() const noexcept override { return kCategory; }

 protected:
  using Subsystem::Subsystem;
};

// Bodies between a chassis and some axles' suspensions (the walking beams of
// a tandem axle pair).  The vehicle builds it after its chassis, with
// attach_to = chassis = that chassis (Chrono's "Chassis Index") and X_VR =
// its "Subchassis Location" in the chassis's axes (Chrono's ChSubchassis::
// Initialize: the subchassis frame is aligned with the chassis); a
// suspension whose axle names it ("Subchassis Index") gets its beams as
// BuildContext::subchassis_beams.
class SubchassisSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Subchassis";
  const char* category() const noexcept override { return kCategory; }
  // The beam on each side (Chrono's GetBeam(side)).
  virtual BodyId beam(Side side) const noexcept = 0;

 protected:
  using Subsystem::Subsystem;
};

// A suspension builds, per side, a spindle whose y axis is the wheel's spin
// axis, and an axle shaft.  Axle sign (Chrono's convention, so that
// driveline ratios in Chrono's data turn the wheels the right way): the axle
// speed is the spindle's absolute spin about minus its y axis (the shaft is
// coupled to the spindle against the ground), negative when the vehicle
// rolls forward.  Driveline reactions reach the chassis through the
// driveline's own couplings, as in Chrono.
class SuspensionSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Suspension";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId spindle(Side side) const noexcept = 0;
  virtual BodyId upright(Side side) const noexcept = 0;  // the body the spindle turns on
  virtual ShaftId axle(Side side) const noexcept = 0;  // index -1 when not driven
  // The body an anti-roll bar's droplink attaches to (Chrono's
  // GetAntirollBody: a lower control arm, or the upright when the
  // suspension has none).
  virtual BodyId antiroll_body(Side side) const noexcept { return upright(side); }

 protected:
  using Subsystem::Subsystem;
};

class SteeringSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Steering";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId steering_link() const noexcept = 0;

 protected:
  using Subsystem::Subsystem;
};

class DrivelineSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Driveline";
  const char* category() const noexcept override { return kCategory; }
  virtual ShaftId driveshaft() const noexcept = 0;  // input from the transmission

 protected:
  using Subsystem::Subsystem;
};

class WheelSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Wheel";
  const char* category() const noexcept override { return kCategory; }
  virtual double mass() const noexcept = 0;     // kg
  virtual Vec3 inertia() const noexcept = 0;    // kg m^2, principal, spindle axes

 protected:
  using Subsystem::Subsystem;
};

class BrakeSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Brake";
  const char* category() const noexcept override { return kCategory; }
  // Torque the brake applies at the current state, N m, >= 0.
  virtual double torque() const noexcept = 0;

 protected:
  using Subsystem::Subsystem;
};

class AntiRollBarSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Antirollbar";
  const char* category() const noexcept override { return kCategory; }

 protected:
  using Subsystem::Subsystem;
};

class TerrainSubsystem;

// A tire acts on the body the vehicle attaches it to (BuildContext::attach_to,
// the wheel or spindle), whose y axis is the spin axis.  Each step the
// vehicle clears the system's external loads once, then synchronizes every
// tire, which adds its force and torque as external loads.
class TireSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Tire";
  const char* category() const noexcept override { return kCategory; }
  virtual double unloaded_radius() const noexcept = 0;  // m
  virtual double width() const noexcept = 0;            // m
  virtual double mass() const noexcept = 0;             // kg, added to the wheel body by the vehicle
  virtual Vec3 inertia() const noexcept = 0;            // kg m^2, principal, spin axis y

  // The terrain it rolls on (not owned; it outlives the tire).
  virtual void set_terrain(const TerrainSubsystem* terrain) noexcept = 0;
  // The tire's own step size, s: advance(h) integrates its states in
  // substeps of at most this length.
  virtual void set_step(double step) noexcept = 0;

  // What the last synchronize() found, for output channels and checks.
  // K is the contact frame: z_K the terrain normal, x_K the wheel's heading
  // on the terrain (y_spin x z_K), y_K = z_K x x_K.
  struct Report {
    bool in_contact = false;
    Vec3 point_W = Vec3::Zero();          // contact point
    Mat3 R_WK = Mat3::Identity();         // columns x_K, y_K, z_K in W
    Vec3 force_K = Vec3::Zero();          // on the wheel: Fx, Fy, Fz, N
    Vec3 moment_K = Vec3::Zero();         // on the wheel about the contact point: Mx, My, Mz, N m
    double deflection = 0;                // m
    double longitudinal_slip = 0;         // -
    double slip_angle = 0;                // rad
    double camber = 0;                    // rad
  };
  virtual Report report() const noexcept = 0;

 protected:
  using Subsystem::Subsystem;
};

class TerrainSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Terrain";
  const char* category() const noexcept override { return kCategory; }
  // Height (m) along world z, unit normal and friction coefficient below the
  // world point (x, y).
  virtual double height(double x, double y) const noexcept = 0;
  virtual Vec3 normal(double x, double y) const noexcept = 0;
  virtual double friction(double x, double y) const noexcept = 0;
  // The load this terrain itself put on `body` in its last synchronize(), for
  // a terrain that pushes on bodies (deformable soil) rather than leaving
  // contact to the kernel: a contact-based tire reports it as its own.  False,
  // `out` untouched, when it put none (the default: rigid terrains).
  virtual bool load_on(BodyId body, ContactResultant& out) const noexcept {
    (void)body, (void)out;
    return false;
  }

 protected:
  using Subsystem::Subsystem;
};

class EngineSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Engine";
  const char* category() const noexcept override { return kCategory; }
  virtual ShaftId crankshaft() const noexcept = 0;
  virtual double output_torque() const noexcept = 0;  // N m, at the current state

 protected:
  using Subsystem::Subsystem;
};

class TransmissionSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Transmission";
  const char* category() const noexcept override { return kCategory; }
  virtual int current_gear() const noexcept = 0;        // 0 neutral, < 0 reverse
  virtual double current_ratio() const noexcept = 0;    // output speed / input speed

 protected:
  using Subsystem::Subsystem;
};

// What a driver (or any controller) sees of the vehicle each step.
struct VehicleState {
  double time = 0;                                            // s
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();     // chassis reference frame in world
  Vec3 v_WV_W = Vec3::Zero();                                 // velocity of V's origin, world, m/s
  Vec3 w_WV_W = Vec3::Zero();                                 // angular velocity, world, rad/s
  double forward_speed = 0;                                   // along x_V, m/s
  Eigen::Isometry3d X_VD = Eigen::Isometry3d::Identity();     // driver's eye frame in V
  double engine_speed = 0;                                    // rad/s
  int gear = 0;
};

class DriverSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Driver";
  const char* category() const noexcept override { return kCategory; }
  // Called by the loop before synchronize() each step.
  virtual void observe(const VehicleState& state) noexcept = 0;
  // The commands for the current time (set in synchronize), in the ranges of
  // DriverInputs.
  virtual DriverInputs inputs() const noexcept = 0;
  // The path the driver follows, sampled in world coordinates (m), for
  // reports and plots; empty for a driver without one.
  virtual std::vector<Vec3> path_W() const { return {}; }

 protected:
  using Subsystem::Subsystem;
};

// ---- tracked vehicles ------------------------------------------------------
//
// How a tracked vehicle is put together (Chrono::Vehicle's ChTrackedVehicle
// and ChTrackAssembly, release 9/10, for the topology and the meaning of the
// files' keys):
//   - the vehicle builds its chassis, then each track assembly with
//     attach_to = chassis and X_VR = the assembly's frame (Chrono's
//     "Offset" along y_V), then the track driveline with driven_axles =
//     {{left sprocket axle, right sprocket axle}} and chassis;
//   - a track assembly builds, in its own frame, the sprocket, the idler,
//     each road-wheel suspension and each roller at its "Location"
//     (attach_to = the chassis), its brake (attach_to = the sprocket's gear,
//     reaction_body = the chassis), then the shoes wrapped around the wheel
//     circles (each shoe's initialize() gets X_VR = its pose), joins each
//     shoe to the next (TrackShoeSubsystem::connect), and last hands the
//     shoes' engagement features to the sprocket (SprocketSubsystem::engage);
//   - each step the vehicle asks the driveline how the driver's braking and
//     steering split between the sides (TrackDrivelineSubsystem::
//     brake_inputs) and synchronizes each assembly with its side's braking.
//
// Contact filters of the running gear (the kernel's group/mask convention,
// contact.h): a shoe's ground-contact shapes collide with the terrain only, its
// wheel-contact shapes (pad top, guide pin) with the running gear's wheels
// only, and wheels with shoes only; shoes never collide with each other.
inline constexpr std::uint32_t kContactGroupTrackShoe = 4u;
inline constexpr std::uint32_t kContactGroupTrackWheel = 8u;
inline constexpr std::uint32_t kContactMaskShoeGround = kContactGroupDefault;
inline constexpr std::uint32_t kContactMaskShoeWheel = kContactGroupTrackWheel;
inline constexpr std::uint32_t kContactMaskTrackWheel = kContactGroupTrackShoe;

// A pin a sprocket's teeth engage: a cylinder along its body's y axis.
struct TrackPin {
  BodyId body{-1};
  Vec3 center_B = Vec3::Zero();  // m, on the axis, in the body's frame
  double radius = 0;             // m
  double half_length = 0;        // m, along y_B
};

// A tooth of a band track's tread that a band sprocket engages: a trapezoid
// in the body's x-z plane standing on the tread's inner face, with circular
// flanks (Chrono's ChTrackShoeBand tooth: tip and base lengths, height, arc
// radius of the flanks).
struct TrackTooth {
  BodyId body{-1};
  Vec3 base_center_B = Vec3::Zero();  // m, middle of the tooth's base
  double base_length = 0;             // m, along x_B
  double tip_length = 0;              // m
  double height = 0;                  // m, along z_B (into the loop)
  double width = 0;                   // m, along y_B
  double arc_radius = 0;              // m, of the flanks
  // m above the base, where a band sprocket's contact takes the tip's edge:
  // Chrono's SprocketBandContactCB puts it at "Tooth Height" + "Tread
  // Thickness" / 2 from the tread's centre, while the flanks end at "Tooth
  // Height" + "Web Thickness" / 2; < 0: where the flanks end (`height`)
  double tip_contact_height = -1;
};

// What of one shoe a sprocket engages, and with which material.
struct SprocketEngagement {
  std::vector<TrackPin> pins;
  std::vector<TrackTooth> teeth;
  ContactMaterial material;
  // The point on the shoe that the gear plates stop sideways once it moves
  // more than the sprocket's "Lateral Backlash" off the gear's mid-plane
  // (Chrono's ChTrackShoe::GetLateralContactPoint, the shoe file's "Guide
  // Pin Center"), in guide_body's frame; guide_body -1 when the shoe has
  // none (then no lateral contact).
  BodyId guide_body{-1};
  Vec3 guide_point_B = Vec3::Zero();
};

// How consecutive shoes join, from the track assembly's "Track Shoes" object
// (Chrono's "Bushing Data" and "RSDA Data"): pins are ideal joints unless
// bushings are given.
struct TrackShoeConnection {
  bool bushings = false;
  double stiffness_linear = 0;      // N/m
  double damping_linear = 0;        // N s/m
  double stiffness_rotational = 0;  // N m/rad, about the axes other than the pin's
  double damping_rotational = 0;    // N m s/rad
  double stiffness_pin = 0;         // N m/rad, about the pin (the bushing's free DOF)
  double damping_pin = 0;           // N m s/rad
  bool rsda = false;                // a rotational spring-damper about each pin
  double rsda_stiffness = 0;        // N m/rad
  double rsda_damping = 0;          // N m s/rad
  // The connecting shoe's index along the belt (-1 unknown).  A closed chain
  // of ideal pins is over-constrained out of its plane; Chrono relaxes the
  // pins of shoes 0 and 1 to a spherical and a universal joint
  // (ChTrackShoeSinglePin::Connect, release 9/10), and so may a shoe here.
  int shoe_index = -1;
};

class TrackAssemblySubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackAssembly";
  const char* category() const noexcept override { return kCategory; }
  virtual int num_shoes() const noexcept = 0;
  virtual ShaftId sprocket_axle() const noexcept { return ShaftId{-1}; }  // what the driveline drives
  virtual BodyId shoe_body(int index) const noexcept { (void)index; return BodyId{-1}; }  // 0 <= index < num_shoes()
  // What the run's output reports per side, as of the last step.
  struct Report {
    double sprocket_speed = 0;    // rad/s, of the gear relative to the chassis, positive driving forward
    double sprocket_torque = 0;   // N m, the driveline's on the sprocket axle
    double idler_tension = 0;     // N, the tensioner's force
    int shoes_in_ground_contact = 0;
  };
  virtual Report report() const noexcept { return {}; }

 protected:
  using Subsystem::Subsystem;
};

// One shoe (or shoe with its connectors, or tread with its web segments).
// initialize(ctx): ctx.X_VR is the shoe's frame at assembly in V: x along
// the belt towards the next shoe, y the track's lateral axis (y_V), z normal
// to the belt into the loop (towards the wheels; up on the bottom run).
class TrackShoeSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackShoe";
  const char* category() const noexcept override { return kCategory; }
  virtual double pitch() const noexcept = 0;  // m, pin to pin
  // m, the shoe's thickness across the belt (Chrono's GetHeight); its pins
  // lie half of it from the faces, so a shoe wraps a wheel with its pins at
  // the wheel's radius + height / 2.
  virtual double height() const noexcept { return 0; }
  virtual BodyId body() const noexcept { return BodyId{-1}; }  // the shoe (tread) body
  // Joins this shoe to the next one along the belt (built after both).
  virtual Status connect(const TrackShoeSubsystem& next, const TrackShoeConnection& how, System& system) noexcept {
    (void)next, (void)how, (void)system;
    return Status::error(name_ + ": this track shoe cannot be connected");
  }
  virtual SprocketEngagement engagement() const noexcept { return {}; }

 protected:
  using Subsystem::Subsystem;
};

// The drive sprocket: the gear body, turning on the chassis, and its axle
// shaft (the driveline's output; axle sign as a wheeled axle's: the shaft
// turns with the gear about minus y).
class SprocketSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Sprocket";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId gear() const noexcept = 0;
  virtual ShaftId axle() const noexcept = 0;
  virtual int num_teeth() const noexcept { return 0; }
  virtual double assembly_radius() const noexcept { return 0; }  // m, where the pins sit when wrapped
  // Contact between the gear's tooth profile and these shoes' pins or teeth;
  // called once, after every shoe is built and connected.
  virtual Status engage(const std::vector<SprocketEngagement>& shoes, System& system) noexcept {
    (void)shoes, (void)system;
    return Status::error(name_ + ": this sprocket has no contact with shoes");
  }
  // The moment of the shoes' contact forces on the gear about its y axis at
  // the current state, N m (a sprocket's own contact elements are not the
  // kernel's contact stage, so System::contact_resultant does not see them).
  virtual double contact_torque() const noexcept { return 0; }

 protected:
  using Subsystem::Subsystem;
};

// A wheel of the running gear (road wheel, idler wheel, roller).
// initialize(ctx): attach_to = the body it turns on (an arm, a carrier, the
// chassis), X_VR = its centre, y its spin axis.  It adds its own contact
// shapes (group kContactGroupTrackWheel, mask kContactMaskTrackWheel).
class TrackWheelSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackWheel";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId wheel() const noexcept = 0;
  virtual double radius() const noexcept { return 0; }  // m, the rolling circle the shoes wrap
  virtual double width() const noexcept { return 0; }   // m

 protected:
  using Subsystem::Subsystem;
};

// The idler: a carrier on the chassis, its wheel (a TrackWheel it creates
// from its file), and the tensioner.  initialize(ctx): attach_to = the
// chassis, X_VR = the idler's location (chassis axes), reaction_body = the
// carrier() of the track's last road-wheel suspension, which a
// DistanceIdler's actuator pushes on (Chrono's ChDistanceIdler; built after
// the suspensions, as ChTrackAssembly::Initialize does; -1: the chassis).
class IdlerSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Idler";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId wheel() const noexcept = 0;
  virtual BodyId carrier() const noexcept { return BodyId{-1}; }
  virtual const TrackWheelSubsystem* idler_wheel() const noexcept { return nullptr; }
  // N, the tensioner's force as of the last step, positive pushing its ends
  // apart
  virtual double tension() const noexcept { return 0; }

 protected:
  using Subsystem::Subsystem;
};

// A road-wheel suspension: an arm on the chassis carrying a road wheel (a
// TrackWheel it creates from its file).
class TrackSuspensionSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackSuspension";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId carrier() const noexcept = 0;  // the arm the road wheel turns on
  virtual const TrackWheelSubsystem* road_wheel() const noexcept { return nullptr; }
  // The track assembly's "Has Shock" for this station; before initialize().
  virtual void set_has_shock(bool has_shock) noexcept { (void)has_shock; }
  struct Report {
    double arm_angle = 0;       // rad, from the design position, positive wheel up
    double spring_torque = 0;   // N m, on the arm about the pivot's +y (Chrono's ChLinkRSDA torque)
    double damper_force = 0;    // N, positive pushing the ends apart (Chrono's ChLinkTSDA force)
  };
  virtual Report report() const noexcept { return {}; }

 protected:
  using Subsystem::Subsystem;
};

// Kept for plugins written against earlier versions; Chrono's current files
// describe rollers as TrackWheel templates.
class RollerSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "Roller";
  const char* category() const noexcept override { return kCategory; }
  virtual BodyId wheel() const noexcept = 0;

 protected:
  using Subsystem::Subsystem;
};

class TrackDrivelineSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackDriveline";
  const char* category() const noexcept override { return kCategory; }
  virtual ShaftId driveshaft() const noexcept = 0;
  // The braking each side's brake gets, in [0, 1], from the driver's braking
  // and steering (Chrono's ChTrackDriveline::CombineDriverInputs: a
  // driveline that steers by braking brakes the inner side).
  virtual std::array<double, 2> brake_inputs(const DriverInputs& inputs) const noexcept {
    return {inputs.braking, inputs.braking};
  }

 protected:
  using Subsystem::Subsystem;
};

// initialize(ctx): attach_to = the sprocket's gear, reaction_body = the
// chassis.
class TrackBrakeSubsystem : public Subsystem {
 public:
  static constexpr const char* kCategory = "TrackBrake";
  const char* category() const noexcept override { return kCategory; }
  virtual double torque() const noexcept = 0;  // N m, >= 0

 protected:
  using Subsystem::Subsystem;
};

// The config "Type" of every category above, in declaration order.
inline constexpr const char* kCategories[] = {
    "Vehicle",       "Chassis",       "ChassisRear", "ChassisConnector", "Subchassis", "Suspension", "Steering", "Driveline",    "Wheel",      "Brake",
    "Antirollbar",   "Tire",       "Terrain",  "Engine",       "Transmission", "Driver",
    "TrackAssembly", "TrackShoe",  "Sprocket", "Idler",        "TrackWheel", "TrackSuspension",
    "Roller",        "TrackDriveline", "TrackBrake"};

}  // namespace motive
