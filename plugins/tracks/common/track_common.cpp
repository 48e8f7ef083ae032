#include "track_common.h"

#include "track_tooth.h"
#include "track_wrap.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motive::plugins::tracks {

namespace {

using namespace motive::param;

constexpr motive_param kPlaced[] = {
    file("Input File", "the subsystem's file"),
    vector3("Location", "m", "its reference frame origin in the assembly frame R"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kBrakeRef[] = {
    file("Input File", "the brake's file"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kStation[] = {
    file("Input File", "the road-wheel suspension's file"),
    boolean("Has Shock", "whether this station has the file's damper"),
    vector3("Location", "m", "the suspension's reference frame origin in R"),
    boolean("Lock Arm", "Chrono's arm lock for test rigs (not supported yet)").optional("false"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kBushingDof[] = {
    number("Stiffness Linear", "N/m", "along the pin (not used by a revolute bushing)").at_least(0),
    number("Damping Linear", "N s/m", "along the pin (not used)").at_least(0),
    number("Stiffness Rotational", "N m/rad", "about the pin").at_least(0),
    number("Damping Rotational", "N m s/rad", "about the pin").at_least(0),
};
constexpr motive_param kBushing[] = {
    number("Stiffness Linear", "N/m", "of the pin bushings, every direction").at_least(0),
    number("Damping Linear", "N s/m", "of the pin bushings").at_least(0),
    number("Stiffness Rotational", "N m/rad", "about the axes other than the pin's").at_least(0),
    number("Damping Rotational", "N m s/rad", "about the axes other than the pin's").at_least(0),
    object("DOF", kBushingDof, "about the pin (the joint's free direction)").optional("0"),
};
constexpr motive_param kRsda[] = {
    number("Stiffness Rotational", "N m/rad", "bending stiffness of the belt at each pin").at_least(0),
    number("Damping Rotational", "N m s/rad", "bending damping at each pin").at_least(0),
};
constexpr motive_param kShoes[] = {
    file("Input File", "the track shoe's file (one file for every shoe)"),
    integer("Number Shoes", "shoes in the closed chain").at_least(3),
    object("Bushing Data", kBushing, "the pins as bushings instead of ideal joints").optional("ideal pins"),
    object("RSDA Data", kRsda, "a rotational spring-damper at each pin").optional("none"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kParams[] = {
    object("Sprocket", kPlaced, "the drive sprocket"),
    object("Brake", kBrakeRef, "the brake on the sprocket"),
    object("Idler", kPlaced, "the idler with its tensioner"),
    array("Suspension Subsystems", kStation, "the road-wheel stations, front to rear"),
    array("Rollers", kPlaced, "support rollers of the top run").optional("none"),
    object("Track Shoes", kShoes, "the shoes and their connection"),
};

template <class T>
std::shared_ptr<T> as(const std::shared_ptr<Subsystem>& s, const SourceLocation& where, const std::string& context) {
  if (!s) throw std::runtime_error("");  // the factory reported why
  if (std::string(s->category()) != T::kCategory)
    throw ConfigError(where, "expected a " + std::string(T::kCategory) + " file, got a " + s->category() + context);
  return std::static_pointer_cast<T>(s);
}

Eigen::Isometry3d translation(const Vec3& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

void check(const Status& s, const Subsystem& who) {
  if (!s.ok) throw std::runtime_error(who.name() + ": " + s.message);
}

}  // namespace

const std::span<const motive_param> kTrackAssemblyParams{kParams};

SegmentedTrackAssembly::SegmentedTrackAssembly(const ConfigValue& config, const CreateContext& context,
                                               std::string message_context)
    : TrackAssemblySubsystem(read_string(config, "Name", "track_assembly")), context_(std::move(message_context)) {
  if (!context.factory) throw std::runtime_error("a track assembly must be built from a config tree (no subsystem factory)");
  SubsystemFactory& make = *context.factory;
  const ConfigValue& s = require(config, "Sprocket");
  sprocket_ = as<SprocketSubsystem>(make.create(s, "Input File"), s.where, context_);
  sprocket_R_ = read_vec3(s, "Location");
  const ConfigValue& b = require(config, "Brake");
  brake_ = as<TrackBrakeSubsystem>(make.create(b, "Input File"), b.where, context_);
  const ConfigValue& i = require(config, "Idler");
  idler_ = as<IdlerSubsystem>(make.create(i, "Input File"), i.where, context_);
  idler_R_ = read_vec3(i, "Location");
  const ConfigValue& stations = require(config, "Suspension Subsystems");
  if (stations.elements().empty())
    throw ConfigError(stations.where, "a track assembly needs at least one road-wheel station" + context_);
  for (const ConfigValue& st : stations.elements()) {
    if (read_bool(st, "Lock Arm", false))
      throw ConfigError(require(st, "Lock Arm").where, "\"Lock Arm\": true is not supported yet" + context_);
    Station station;
    station.suspension = as<TrackSuspensionSubsystem>(make.create(st, "Input File"), st.where, context_);
    station.suspension->set_has_shock(read_bool(st, "Has Shock", true));
    station.location_R = read_vec3(st, "Location");
    stations_.push_back(std::move(station));
  }
  if (const ConfigValue* rollers = config.find("Rollers"))
    for (const ConfigValue& r : rollers->elements()) {
      Roller roller;
      roller.wheel = as<TrackWheelSubsystem>(make.create(r, "Input File"), r.where, context_);
      roller.location_R = read_vec3(r, "Location");
      rollers_.push_back(std::move(roller));
    }

  const ConfigValue& t = require(config, "Track Shoes");
  const ConfigValue& n = require(t, "Number Shoes");
  number_shoes_at_ = n.where;
  if (!n.integral || n.number < 3)
    throw ConfigError(n.where, "expected a whole number of shoes >= 3, got " + n.describe() + context_);
  const int count = static_cast<int>(n.number);
  for (int k = 0; k < count; ++k) {
    auto shoe = as<TrackShoeSubsystem>(make.create(t, "Input File"), t.where, context_);
    if (k > 0 && shoe->pitch() != shoes_[0]->pitch())
      throw ConfigError(t.where, "the shoes of one track must share a pitch" + context_);
    shoes_.push_back(std::move(shoe));
  }
  if (const ConfigValue* bd = t.find("Bushing Data")) {
    TrackShoeConnection& c = connection_;
    c.bushings = true;
    c.stiffness_linear = read_number(*bd, "Stiffness Linear");
    c.damping_linear = read_number(*bd, "Damping Linear");
    c.stiffness_rotational = read_number(*bd, "Stiffness Rotational");
    c.damping_rotational = read_number(*bd, "Damping Rotational");
    if (const ConfigValue* dof = bd->find("DOF")) {
      c.stiffness_pin = read_number(*dof, "Stiffness Rotational");
      c.damping_pin = read_number(*dof, "Damping Rotational");
    }
  }
  if (const ConfigValue* rsda = t.find("RSDA Data")) {
    connection_.rsda = true;
    connection_.rsda_stiffness = read_number(*rsda, "Stiffness Rotational");
    connection_.rsda_damping = read_number(*rsda, "Damping Rotational");
  }

  order_.push_back(sprocket_.get());
  order_.push_back(brake_.get());
  for (const Station& st : stations_) order_.push_back(st.suspension.get());
  order_.push_back(idler_.get());
  for (const Roller& r : rollers_) order_.push_back(r.wheel.get());
  for (const auto& shoe : shoes_) order_.push_back(shoe.get());
}

namespace {

// A band tooth as the replay draws it: its outline (two chords a flank)
// extruded over its width, closed and facing out.
VisualMesh tooth_mesh(const TrackTooth& t) {
  const std::vector<Vec3> sides = tooth_outline(t, 3);
  // counter-clockwise in (x, z): the +x flank up, the tip's middle, the -x flank down
  const std::size_t half = (sides.size() - 1) / 2;
  std::vector<Vec3> loop(sides.begin(), sides.begin() + half);
  loop.push_back(sides.back());
  for (std::size_t i = 2 * half; i-- > half;) loop.push_back(sides[i]);
  const int n = static_cast<int>(loop.size());
  VisualMesh m;
  m.body = t.body;
  m.name = "band tooth";
  auto ring = [&](double dy) {
    const int first = static_cast<int>(m.vertices_M.size());
    for (const Vec3& p : loop) m.vertices_M.push_back(p + Vec3(0, dy, 0));
    return first;
  };
  auto tri = [&](int a, int b, int c) { m.triangles_M.push_back({a, b, c}); };
  const double w = t.width / 2;
  // counter-clockwise in (x, z) is a turn about -y: the -y face in loop order
  const int lo = ring(-w), hi = ring(w);
  for (int i = 1; i + 1 < n; ++i) tri(lo, lo + i, lo + i + 1), tri(hi, hi + i + 1, hi + i);
  const int sl = ring(-w), sh = ring(w);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    tri(sl + i, sh + j, sl + j), tri(sl + i, sh + i, sh + j);
  }
  return m;
}

}  // namespace

std::vector<VisualMesh> SegmentedTrackAssembly::visual_meshes() const {
  std::vector<VisualMesh> out;
  for (const auto& shoe : shoes_)
    for (const TrackTooth& t : shoe->engagement().teeth)
      if (t.body.index >= 0 && t.width > 0 && t.height > 0) out.push_back(tooth_mesh(t));
  return out;
}

std::vector<VisualCylinder> SegmentedTrackAssembly::visual_cylinders() const {
  std::vector<VisualCylinder> out;
  for (const auto& shoe : shoes_)
    for (const TrackPin& pin : shoe->engagement().pins) {
      if (pin.body.index < 0 || !(pin.radius > 0) || !(pin.half_length > 0)) continue;
      VisualCylinder c;
      c.body = pin.body;
      c.p_BS = pin.center_B;
      c.R_BS << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // z_S = y_B (x_S = x_B, y_S = -z_B)
      c.radius = pin.radius;
      c.half_length = pin.half_length;
      out.push_back(c);
    }
  return out;
}

std::vector<const Subsystem*> SegmentedTrackAssembly::visual_parts() const {
  std::vector<const Subsystem*> out;
  for (const Subsystem* s : order_)
    if (s) out.push_back(s);
  // the wheels the suspensions and the idler own (no child list holds them)
  for (const Station& st : stations_)
    if (const TrackWheelSubsystem* w = st.suspension ? st.suspension->road_wheel() : nullptr) out.push_back(w);
  if (const TrackWheelSubsystem* w = idler_ ? idler_->idler_wheel() : nullptr) out.push_back(w);
  return out;
}

Status SegmentedTrackAssembly::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] { build(ctx); });
}

void SegmentedTrackAssembly::build(const BuildContext& ctx) {
  System& sys = ctx.system;
  if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= sys.num_bodies())
    throw std::runtime_error(context_.substr(1) + " '" + name_ + "' needs the chassis (BuildContext::attach_to)");
  system_ = &sys;
  chassis_ = ctx.attach_to;
  // children carry the assembly's name: the two sides share shoe and
  // suspension files
  const std::string tag = " [" + name_ + "]";
  sprocket_->rename(sprocket_->name() + tag);
  brake_->rename(brake_->name() + tag);
  idler_->rename(idler_->name() + tag);
  for (std::size_t k = 0; k < stations_.size(); ++k)
    stations_[k].suspension->rename(stations_[k].suspension->name() + " [" + name_ + " station " + std::to_string(k) + "]");
  for (std::size_t k = 0; k < rollers_.size(); ++k)
    rollers_[k].wheel->rename(rollers_[k].wheel->name() + " [" + name_ + " roller " + std::to_string(k) + "]");
  for (std::size_t k = 0; k < shoes_.size(); ++k) shoes_[k]->rename(name_ + " shoe " + std::to_string(k));

  // sprocket, brake, road wheels, idler, rollers at their locations
  // (ChTrackAssembly::Initialize's order: the idler after the suspensions)
  auto at = [&](const Vec3& location_R) {
    BuildContext c(sys);
    c.X_WV = ctx.X_WV;
    c.X_VR = ctx.X_VR * translation(location_R);
    c.attach_to = chassis_;
    c.chassis = chassis_;
    return c;
  };
  check(sprocket_->initialize(at(sprocket_R_)), *sprocket_);
  BuildContext bc = at(sprocket_R_);
  bc.attach_to = sprocket_->gear();
  bc.reaction_body = chassis_;
  check(brake_->initialize(bc), *brake_);
  for (Station& st : stations_) check(st.suspension->initialize(at(st.location_R)), *st.suspension);
  // a DistanceIdler pushes on the last road-wheel arm (subsystem.h, Idler)
  BuildContext ic = at(idler_R_);
  ic.reaction_body = stations_.back().suspension->carrier();
  check(idler_->initialize(ic), *idler_);
  for (Roller& r : rollers_) check(r.wheel->initialize(at(r.location_R)), *r.wheel);
  wrap_and_connect(ctx);
}

void SegmentedTrackAssembly::wrap_and_connect(const BuildContext& ctx) {
  System& sys = ctx.system;
  const Eigen::Isometry3d X_RW = ctx.X_WR().inverse();
  auto in_R = [&](BodyId b) {
    const Vec3 p = X_RW * sys.body(b).p_W;
    return Eigen::Vector2d(p.x(), p.z());
  };
  // the pins wrap the wheels half a shoe height out (the pads' inner face
  // on the wheel) and the sprocket at its assembly radius (Chrono's
  // GetAssemblyRadius)
  const double offset = 0.5 * shoes_[0]->height();
  std::vector<WrapCircle> circles;
  const double sprocket_radius = sprocket_->assembly_radius();
  if (!(sprocket_radius > 0))
    throw std::runtime_error(sprocket_->name() + ": the sprocket gives no assembly radius to wrap the shoes on");
  circles.push_back({in_R(sprocket_->gear()), sprocket_radius, WheelRole::Sprocket});
  const TrackWheelSubsystem* idler_wheel = idler_->idler_wheel();
  if (!idler_wheel) throw std::runtime_error(idler_->name() + ": the idler gives no wheel to wrap the shoes on");
  circles.push_back({in_R(idler_->wheel()), idler_wheel->radius() + offset, WheelRole::Idler});
  for (const Station& st : stations_) {
    const TrackWheelSubsystem* w = st.suspension->road_wheel();
    if (!w) throw std::runtime_error(st.suspension->name() + ": the suspension gives no road wheel to wrap the shoes on");
    circles.push_back({in_R(w->wheel()), w->radius() + offset, WheelRole::RoadWheel});
  }
  for (const Roller& r : rollers_) circles.push_back({in_R(r.wheel->wheel()), r.wheel->radius() + offset, WheelRole::Roller});

  const double pitch = shoes_[0]->pitch();
  WrapResult wrap;
  try {
    wrap = wrap_track(circles, num_shoes(), pitch);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(number_shoes_at_, std::string(e.what()) + context_);
  }
  pins_ = wrap.pins;
  hull_perimeter_ = wrap.hull_perimeter;

  // each shoe from its pin to the next: x along the belt, y = y_R, z = x cross y
  const int n = num_shoes();
  ground_shape_shoe_.assign(sys.num_contact_shapes(), -1);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d a = pins_[k], b = pins_[(k + 1) % n];
    const Eigen::Vector2d d = (b - a) / (b - a).norm();
    Eigen::Isometry3d X_RS = Eigen::Isometry3d::Identity();
    Mat3 R;
    R.col(0) = Vec3(d.x(), 0, d.y());
    R.col(1) = Vec3::UnitY();
    R.col(2) = R.col(0).cross(R.col(1));
    X_RS.linear() = R;
    X_RS.translation() = Vec3(0.5 * (a.x() + b.x()), 0, 0.5 * (a.y() + b.y()));
    BuildContext c(sys);
    c.X_WV = ctx.X_WV;
    c.X_VR = ctx.X_VR * X_RS;
    c.attach_to = chassis_;
    c.chassis = chassis_;
    const int before = sys.num_contact_shapes();
    check(shoes_[k]->initialize(c), *shoes_[k]);
    for (int s = before; s < sys.num_contact_shapes(); ++s)
      ground_shape_shoe_.push_back(sys.contact_shape(s).mask == kContactMaskShoeGround ? k : -1);
  }
  for (int k = 0; k < n; ++k) {
    TrackShoeConnection how = connection_;
    how.shoe_index = k;
    check(shoes_[k]->connect(*shoes_[(k + 1) % n], how, sys), *shoes_[k]);
  }
  std::vector<SprocketEngagement> engagement;
  engagement.reserve(n);
  for (const auto& shoe : shoes_) engagement.push_back(shoe->engagement());
  check(sprocket_->engage(engagement, sys), *sprocket_);
}

Status SegmentedTrackAssembly::synchronize(double time, const DriverInputs& inputs) noexcept {
  for (Subsystem* s : order_)
    if (Status st = s->synchronize(time, inputs); !st.ok) return Status::error(s->name() + ": " + st.message);
  return {};
}

Status SegmentedTrackAssembly::advance(double step) noexcept {
  for (Subsystem* s : order_)
    if (Status st = s->advance(step); !st.ok) return Status::error(s->name() + ": " + st.message);
  return {};
}

BuildSummary SegmentedTrackAssembly::built() const noexcept {
  BuildSummary total;
  for (const Subsystem* s : order_) {
    const BuildSummary b = s->built();
    total.bodies += b.bodies;
    total.shafts += b.shafts;
    total.joints += b.joints;
    total.forces += b.forces;
  }
  return total;
}

int SegmentedTrackAssembly::num_states() const noexcept {
  int n = 0;
  for (const Subsystem* s : order_) n += s->num_states();
  return n;
}
void SegmentedTrackAssembly::save_state(double* out) const noexcept {
  for (const Subsystem* s : order_) {
    s->save_state(out);
    out += s->num_states();
  }
}
void SegmentedTrackAssembly::restore_state(const double* in) noexcept {
  for (Subsystem* s : order_) {
    s->restore_state(in);
    in += s->num_states();
  }
}

ShaftId SegmentedTrackAssembly::sprocket_axle() const noexcept { return sprocket_->axle(); }

BodyId SegmentedTrackAssembly::shoe_body(int index) const noexcept {
  return index >= 0 && index < num_shoes() ? shoes_[index]->body() : BodyId{-1};
}

TrackAssemblySubsystem::Report SegmentedTrackAssembly::report() const noexcept {
  Report r;
  if (!system_ || !system_->finalized()) return r;
  try {
    const System& sys = *system_;
    const BodyKinematics& gear = sys.body(sprocket_->gear());
    const BodyKinematics& chassis = sys.body(chassis_);
    const Vec3 axis_W = chassis.R_WB.col(1);
    // spin relative to the chassis about y: positive when the track drives forward
    r.sprocket_speed = (gear.R_WB * gear.w_B - chassis.R_WB * chassis.w_B).dot(axis_W);
    // the shoes' contact torque on the gear about its axis (the sprocket's
    // own elements and any kernel contact), reversed: in a steady run it is
    // what the driveline puts on the sprocket
    r.sprocket_torque =
        -(sprocket_->contact_torque() + sys.contact_resultant(sprocket_->gear()).torque_W.dot(gear.R_WB.col(1)));
    r.idler_tension = idler_->tension();
    std::vector<char> touching(shoes_.size(), 0);
    for (const ContactPoint& c : sys.contacts())
      for (int s : {c.shape_A, c.shape_C})
        if (s >= 0 && s < static_cast<int>(ground_shape_shoe_.size()) && ground_shape_shoe_[s] >= 0 && c.depth > 0)
          touching[ground_shape_shoe_[s]] = 1;
    for (char t : touching) r.shoes_in_ground_contact += t;
  } catch (...) {
  }
  return r;
}

}  // namespace motive::plugins::tracks
