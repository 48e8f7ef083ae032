// The multibody system: rigid bodies and 1-D shafts in one set of equations,
// joined by constraints and loaded by force elements, advanced by an implicit
// integrator.  Build it with the add_* calls, then finalize() once, then step().
//
// Formulation: Cartesian coordinates with Lagrange multipliers.  Each body has
// a position and a unit quaternion and 6 velocity coordinates [v_W, omega_B];
// the mass matrix is constant, diag(m I, J_B).  Constraints enter with their
// Jacobians; see integrator.h for the time stepping.
#pragma once

#include "motive/kernel/contact.h"
#include "motive/kernel/element.h"
#include "motive/kernel/table.h"
#include "motive/kernel/types.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motive {

struct BodySpec {
  std::string name;
  double mass = 1;                          // kg, > 0
  Mat3 inertia_B = Mat3::Identity();        // kg m^2 about the centre of mass, body axes; SPD
  Vec3 position_W = Vec3::Zero();           // centre of mass
  Quat orientation_WB = Quat::Identity();
  Vec3 velocity_W = Vec3::Zero();
  Vec3 angular_velocity_B = Vec3::Zero();
  bool fixed = false;                       // fixed in place (no coordinates)
};

struct ShaftSpec {
  std::string name;
  double inertia = 1;  // kg m^2, > 0
  double angle = 0;    // rad
  double speed = 0;    // rad/s
  bool fixed = false;
};

// A two-body joint frame: the joint's frame as attached to body A and to body
// C, both given in world coordinates at assembly.  For most joints both are
// the same frame; they must then satisfy the joint's equations at assembly
// (finalize() checks it).
struct JointFrames {
  Frame on_A;
  Frame on_C;
  JointFrames(const Frame& both) : on_A(both), on_C(both) {}  // NOLINT: implicit on purpose
  JointFrames(const Frame& a, const Frame& c) : on_A(a), on_C(c) {}
};

// Reaction of a constraint on its second body C (the one on A is opposite),
// at the origin of the joint frame on C, world axes.
struct Reaction {
  Vec3 force_W = Vec3::Zero();
  Vec3 torque_W = Vec3::Zero();
};

struct SpringDamperSpec {
  std::string name;
  BodyId body_A, body_C;
  Vec3 point_A_W, point_C_W;        // attachment points at assembly
  // Force along the line, positive in tension (pulling the points together):
  //   F = k (l - l0) + c dl/dt - preload + stops + actuator(t)
  // with k and c constants, or curves of force vs deflection (l - l0, m) and
  // vs velocity (dl/dt, m/s) when given.
  double stiffness = 0;              // N/m
  double damping = 0;                // N s/m
  Table1D stiffness_curve;           // N vs m, replaces stiffness
  Table1D damping_curve;             // N vs m/s, replaces damping
  std::optional<double> free_length; // m; default: the length at assembly
  double preload = 0;                // N, pushes the points apart
  std::optional<double> min_length;  // m, bump stop engaged below
  std::optional<double> max_length;  // m, rebound stop engaged above
  double stop_stiffness = 1e6;       // N/m, linear stops
  std::optional<TimeFunction> actuator_force;  // N, tension positive
};

struct RotationalSpringDamperSpec {
  std::string name;
  BodyId body_A, body_C;
  Frame frame;                       // z is the axis; the angle is C's x about z from A's x
  double stiffness = 0;              // N m/rad
  double damping = 0;                // N m s/rad
  Table1D stiffness_curve;           // N m vs rad
  Table1D damping_curve;             // N m vs rad/s
  double free_angle = 0;             // rad
  double preload = 0;                // N m
};

// Linear 6-DOF bushing between two bodies: restoring force and torque
// proportional to the relative displacement and small rotation of C's frame
// from A's frame, expressed in A's frame.
struct BushingSpec {
  std::string name;
  BodyId body_A, body_C;
  Frame frame;
  Vec6 stiffness = Vec6::Zero();     // N/m (x y z), N m/rad (rx ry rz)
  Vec6 damping = Vec6::Zero();       // N s/m, N m s/rad
};

struct IntegratorSettings {
  // Spectral radius at infinite frequency of the generalized-alpha method
  // (Chung & Hulbert 1993): 1 = no numerical damping, 0 = maximal.
  double rho_infinity = 0.8;
  // Newton iterations per step at most; fast mode does exactly one.
  int max_iterations = 8;
  bool fast_mode = false;
  // Convergence: the scaled Newton correction and the constraint violation.
  double tolerance = 1e-10;
  // Raise SimulationError when the kinetic energy exceeds this (J).
  double max_kinetic_energy = 1e12;
  // Accumulate the wall time of step()'s phases (System::kernel_timings);
  // off by default (the clock reads cost about 0.1 us a step).
  bool collect_timings = false;
  // Threads of step(): the halves of the factorization and of the solves
  // run on a ThreadTeam of this size.  The results are the same for any
  // value; 1 runs everything on the calling thread.
  int threads = 1;
};

// Wall time inside step() by phase, s, accumulated while
// IntegratorSettings::collect_timings is set.
struct KernelTimings {
  double forces = 0;         // force elements, contact, gravity, loads (with Jacobians)
  double constraints = 0;    // constraint values and Jacobians
  double assembly = 0;       // the iteration matrix's values
  double factorization = 0;  // sparse LDL^T
  double solves = 0;         // triangular solves
  long steps = 0;
};

// Size of the linear system the integrator factors each iteration.
struct SolverStatistics {
  int kkt_size = 0;             // coordinates + constraint equations
  long kkt_nonzeros = 0;        // stored upper triangle
  long factor_nonzeros = 0;     // strictly lower part of L
  // Rows of the factorization's two concurrent groups (0 when the model is
  // too small to split, sparse_ldl.h) and the estimated work of its longest
  // path over the whole (1 when not split).
  int parallel_group_rows = 0;
  double parallel_work_fraction = 1;
};

// How the steps went (System::step_statistics), counted since finalize().
struct StepStatistics {
  long steps = 0;              // calls of step()
  long fast_fallbacks = 0;     // fast mode's steps retried with Newton's iterations
  long halvings = 0;           // steps (or parts of steps) taken again as two halves
  long unconverged_steps = 0;  // shortest parts kept although Newton had not converged
};

class SystemImpl;

class System {
 public:
  System();
  ~System();
  System(System&&) noexcept;
  System& operator=(System&&) noexcept;

  // ---- building ---------------------------------------------------------
  void set_gravity(const Vec3& g_W);
  const Vec3& gravity() const;
  BodyId add_body(const BodySpec& spec);
  ShaftId add_shaft(const ShaftSpec& spec);
  // Initial velocities set after a body or shaft was added (a vehicle's
  // initial speed), before finalize(); finalize() then projects them onto
  // the constraints.  Refused for fixed bodies and shafts.
  void set_body_velocity(BodyId b, const Vec3& v_W, const Vec3& w_B);
  void set_shaft_speed(ShaftId s, double speed);
  // Replaces a free shaft's inertia (kg m^2, finite, > 0) before finalize():
  // for a subsystem that models the inertia of a shaft another one made (a
  // transmission whose file gives the crankshaft's inertia as its engine
  // side sees it, Chrono's AutomaticTransmissionShafts "Motorshaft Inertia").
  void set_shaft_inertia(ShaftId s, double inertia);
  // Adds a rigidly attached part's mass and inertia (about the body's centre
  // of mass, body axes; the part's own centre of mass there too) to a free
  // body before finalize(): a wheel or tire carried by its spindle, with no
  // extra body and lock joint (Chrono's ChWheel and ChTire add theirs to the
  // spindle the same way).  mass >= 0, inertia symmetric positive semidefinite.
  void add_body_mass(BodyId b, double mass, const Mat3& inertia_B);

  // Joints (position-level constraints) between body A and body C.
  ConstraintId add_lock(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  ConstraintId add_spherical(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // Rotation about the frame's z axis.
  ConstraintId add_revolute(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // Translation along the frame's z axis, no rotation.
  ConstraintId add_prismatic(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // Translation along and rotation about the frame's z axis.
  ConstraintId add_cylindrical(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // Cross: rotation about A's frame x axis and C's frame y axis (which must be
  // perpendicular at assembly).
  ConstraintId add_universal(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // The origin of C's frame stays in the plane through A's origin normal to A's z.
  ConstraintId add_point_on_plane(const std::string& name, BodyId a, BodyId c, const JointFrames& f);
  // Constant distance between a point on A and a point on C (default: the
  // distance at assembly).
  ConstraintId add_distance(const std::string& name, BodyId a, const Vec3& point_A_W, BodyId c,
                            const Vec3& point_C_W, std::optional<double> distance = std::nullopt);
  // A massless link, revolute on A about axis_A_W through point_A_W and
  // spherical on C at point_C_W: the link stays normal to the axis and keeps
  // its length.
  ConstraintId add_revolute_spherical(const std::string& name, BodyId a, const Vec3& point_A_W,
                                      const Vec3& axis_A_W, BodyId c, const Vec3& point_C_W);
  // A massless link, revolute on A about axis_A_W through point_A_W, sliding
  // on C along slide_C_W through point_C_W (axis and slide perpendicular);
  // the link keeps the offset of the two lines.
  ConstraintId add_revolute_translational(const std::string& name, BodyId a, const Vec3& point_A_W,
                                          const Vec3& axis_A_W, BodyId c, const Vec3& point_C_W,
                                          const Vec3& slide_C_W);

  // Prescribed motions for test rigs: a revolute about the frame's z axis
  // whose angle (C's x from A's x) follows angle(t), or whose relative speed
  // follows speed(t); a prismatic along z whose displacement follows
  // displacement(t) (measured from assembly).
  ConstraintId add_rotation_actuator(const std::string& name, BodyId a, BodyId c, const Frame& f,
                                     TimeFunction angle);
  ConstraintId add_rotation_speed_actuator(const std::string& name, BodyId a, BodyId c,
                                           const Frame& f, TimeFunction speed);
  ConstraintId add_linear_actuator(const std::string& name, BodyId a, BodyId c, const Frame& f,
                                   TimeFunction displacement);

  // Force elements.
  ForceId add_spring_damper(const SpringDamperSpec& spec);
  ForceId add_rotational_spring_damper(const RotationalSpringDamperSpec& spec);
  ForceId add_bushing(const BushingSpec& spec);

  // Shaft couplings (velocity-level constraints).
  // speed(out) = ratio * speed(in).
  ConstraintId add_gear(const std::string& name, ShaftId in, ShaftId out, double ratio);
  // r1 w1 + r2 w2 + r3 w3 = 0.  An open differential with carrier c and
  // outputs l, r is (l, r, c) with (1, 1, -2).
  ConstraintId add_planetary(const std::string& name, ShaftId s1, ShaftId s2, ShaftId s3, double r1,
                             double r2, double r3);
  // Locks the two shafts' speeds while the transmitted torque stays within
  // max_torque times the modulation (set_clutch_modulation, default 1); slips
  // at that torque otherwise.
  ConstraintId add_clutch(const std::string& name, ShaftId s1, ShaftId s2, double max_torque);
  void set_clutch_modulation(ConstraintId clutch, double modulation);
  // A friction brake between two bodies about axis_W (fixed in A): locks
  // their relative spin while the torque stays within max_torque times the
  // modulation, slips at that torque otherwise, so a braked wheel holds at
  // rest without creep or chatter.  set_clutch_modulation() sets the
  // modulation (the brake pedal) as for a clutch.
  ConstraintId add_rotational_brake(const std::string& name, BodyId a, BodyId c, const Vec3& axis_W,
                                    double max_torque);
  // speed(shaft) - speed(reference) = speed(t); reference may be omitted.
  ConstraintId add_shaft_speed_motor(const std::string& name, ShaftId shaft,
                                     std::optional<ShaftId> reference, TimeFunction speed);
  // The shaft turns with body A relative to body C about axis_W (fixed in A):
  // speed = axis . (omega_A - omega_C).  The shaft's torque acts on A about the
  // axis and its reaction on C (an axle shaft on a spindle, an engine shaft
  // against the chassis).
  ConstraintId add_shaft_body_coupling(const std::string& name, ShaftId shaft, BodyId a, BodyId c,
                                       const Vec3& axis_W);
  // A torsional spring-damper between two shafts (or a shaft and the ground
  // when `other` is omitted).
  ForceId add_shaft_torsion(const std::string& name, ShaftId shaft, std::optional<ShaftId> other,
                            double stiffness, double damping);

  // Any element written outside the kernel (a tire, a contact model).
  ConstraintId add_constraint(std::unique_ptr<Constraint> c);
  ForceId add_force_element(std::unique_ptr<ForceElement> f);

  // Contact (contact.h): collision shapes on bodies, static terrain on a
  // fixed body.  Returns the shape's index.  The settings apply to all
  // pairs; set them before finalize().
  int add_contact_shape(const ContactShapeSpec& spec);
  void set_contact_settings(const ContactSettings& s);
  ContactSettings contact_settings() const;
  int num_contact_shapes() const;
  // The shape added with that index (0 <= index < num_contact_shapes()), as
  // given to add_contact_shape; read-only (the SCM soil casts rays against it).
  const ContactShapeSpec& contact_shape(int index) const;
  int num_contact_pairs() const;  // candidate pairs, after finalize()

  // Loads set by outside systems each step (tires, aerodynamics, a
  // powertrain): accumulated until clear_external_loads().  Loads present at
  // finalize() enter the initial accelerations; a load that changes between
  // steps acts from the end of the step it was set for (the trapezoidal rule
  // spreads a jump over that step).
  void add_external_force(BodyId b, const Vec3& force_W, const Vec3& point_W);
  void add_external_torque(BodyId b, const Vec3& torque_W);
  void add_shaft_torque(ShaftId s, double torque);
  void clear_external_loads();

  // ---- running ----------------------------------------------------------
  void set_integrator(const IntegratorSettings& s);
  const IntegratorSettings& integrator() const;
  // Checks the model, builds the sparse structure, computes consistent initial
  // accelerations.  Throws ModelError naming the first bad element.
  void finalize();
  bool finalized() const;
  // One step of size h (s).  A step whose Newton iteration ends unconverged
  // with a correction above a millimetre (or, in fast mode, whose one
  // iteration corrects by more than a centimetre: the linearization was
  // poor) is taken again, with Newton's iterations, then as two halves, down
  // to h/64; StepStatistics counts it.
  // Throws SimulationError on divergence.
  void step(double h);
  double time() const;

  // ---- state ------------------------------------------------------------
  int num_bodies() const;  // including ground
  int num_shafts() const;
  int num_constraints() const;
  int num_constraint_equations() const;
  int num_force_elements() const;
  int num_coordinates() const;  // velocity coordinates (6 per free body + 1 per free shaft)

  const BodyKinematics& body(BodyId b) const;
  const std::string& body_name(BodyId b) const;
  double body_mass(BodyId b) const;
  bool body_fixed(BodyId b) const;
  const Mat3& body_inertia(BodyId b) const;
  Vec3 body_acceleration_W(BodyId b) const;
  Vec3 body_angular_acceleration_B(BodyId b) const;
  const ShaftKinematics& shaft(ShaftId s) const;
  double shaft_acceleration(ShaftId s) const;
  const std::string& shaft_name(ShaftId s) const;

  const Constraint& constraint(ConstraintId c) const;
  const ForceElement& force_element(ForceId f) const;
  Reaction reaction(ConstraintId c) const;
  // Multipliers of a constraint's equations (for shaft couplings, the
  // transmitted torque).
  std::vector<double> multipliers(ConstraintId c) const;
  // Generalized force of a force element on one of its nodes at the current
  // state: [F_W, torque_B] for a body, a torque for a shaft.
  Eigen::VectorXd force_on_node(ForceId f, int node) const;

  std::optional<BodyId> find_body(const std::string& name) const;
  std::optional<ShaftId> find_shaft(const std::string& name) const;
  std::optional<ConstraintId> find_constraint(const std::string& name) const;
  std::optional<ForceId> find_force_element(const std::string& name) const;

  double kinetic_energy() const;
  double gravity_potential_energy() const;  // -sum m g.p
  double elastic_potential_energy() const;  // force elements
  double total_energy() const { return kinetic_energy() + gravity_potential_energy() + elastic_potential_energy(); }
  Vec3 linear_momentum_W() const;
  Vec3 angular_momentum_W(const Vec3& about_W = Vec3::Zero()) const;
  // Euclidean norms of the position-level violations and of the velocity-level
  // violations (J v - rhs over all equations) at the current state.
  double position_violation() const;
  double velocity_violation() const;
  int last_iterations() const;  // Newton iterations of the last step
  StepStatistics step_statistics() const;
  SolverStatistics solver_statistics() const;
  KernelTimings kernel_timings() const;

  // The whole mutable state (positions, velocities, accelerations,
  // multipliers, clutch modes, time) as a flat vector: a checkpoint.
  std::vector<double> save_state() const;
  void restore_state(const std::vector<double>& state);

  KinematicsView kinematics() const;

  // Contact points and per-body resultants as of the last force evaluation
  // (the last Newton iteration of the last step, or finalize()).
  std::span<const ContactPoint> contacts() const;
  ContactResultant contact_resultant(BodyId b) const;

 private:
  std::unique_ptr<SystemImpl> impl_;
};

}  // namespace motive
