// Internal data of System: the model (immutable after finalize), the state
// block, and the preallocated buffers of the integrator.
#pragma once

#include "elements_internal.h"
#include "kkt_structure.h"
#include "motive/kernel/system.h"
#include "sparse_ldl.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace motive {

namespace detail {
class ContactStage;
}

struct BodyModel {
  std::string name;
  double mass = 0;
  Mat3 inertia = Mat3::Identity();
  bool fixed = false;
  int offset = -1;  // first velocity coordinate, -1 when fixed
};

struct ShaftModel {
  std::string name;
  double inertia = 0;
  bool fixed = false;
  int offset = -1;
};

// Per element: where its local columns go and where its local blocks live.
struct ElementMap {
  std::vector<int> coord;     // local column -> global coordinate, -1 for a fixed body's
  int cols = 0;
  int first_equation = 0;     // constraints: index of the first equation
  int rows = 0;               // constraints: number of equations
  std::size_t data = 0;       // offset of the element's blocks in the arena
  std::vector<int> slots;     // constraints: rows*cols Jacobian slots; forces: cols*cols matrix slots
  int entries_begin = 0, entries_end = 0;  // forces: range in SystemImpl::matrix_entries
};

// Lists of the hot loops (assembly_lists.cpp): a Jacobian entry of an
// equation on a free coordinate, and a stored entry of a force element's
// matrices (the damping entry follows the stiffness one by cols^2).
struct EquationEntry {
  int arena;  // index of the Jacobian entry in the arena
  int coord;  // its velocity coordinate (inverse_mass_diagonal[coord]: the regularization's scale)
  int slot;   // its KKT slot
};
struct MatrixEntry {
  int arena;  // index of the stiffness entry in the arena
  int slot;   // KKT slot (upper triangle)
};

// Mode of a multiplier-bounded equation (a clutch): locked or slipping at a bound.
enum class SlipMode : int { Locked = 0, AtUpper = 1, AtLower = -1 };

class SystemImpl {
 public:
  // ---- model ----
  Vec3 gravity_W{0, 0, -9.81};
  std::vector<BodyModel> body_models;
  std::vector<ShaftModel> shaft_models;
  std::vector<std::unique_ptr<Constraint>> constraints;
  std::vector<std::unique_ptr<ForceElement>> forces;
  IntegratorSettings settings;
  KernelTimings timings;
  // contact shapes and pairs (contact_stage.h); null when no shape was added
  std::shared_ptr<detail::ContactStage> contact;
  bool finalized = false;
  int n = 0;  // velocity coordinates
  int m = 0;  // constraint equations

  // ---- state block ----
  double time = 0;
  std::vector<BodyKinematics> bodies;
  std::vector<ShaftKinematics> shafts;
  Eigen::VectorXd vdot;    // accelerations of the last step, n
  Eigen::VectorXd accel;   // generalized-alpha pseudo-accelerations, n
  Eigen::VectorXd lambda;  // multipliers, m
  std::vector<SlipMode> slip;  // per equation
  int last_iterations = 0;

  // external loads, set by outside systems between steps
  std::vector<Vec6> body_loads;   // [F_W, torque_W about the centre of mass]
  std::vector<double> shaft_loads;

  // ---- structure and buffers (allocated at finalize) ----
  std::vector<ElementMap> constraint_maps, force_maps;
  std::vector<double> arena;            // all element blocks
  std::vector<char> equation_is_velocity;
  std::vector<int> bounded_equations;   // equations with multiplier bounds
  std::vector<int> bounded_constraints; // the constraints they belong to
  std::vector<double> lo, hi;           // bounds, per equation
  KktStructure kkt;
  detail::SparseLdl ldl;
  std::unique_ptr<ThreadTeam> team;  // settings.threads > 1 only
  // KKT values, in the factor's layout (SparseLdl::layout_slots): the
  // assembly's, which factor() hands to the factorization (values then holds
  // garbage until the next assembly), and solve_refined()'s copy of them
  std::vector<double> base_values, values, refine_values;
  std::vector<int> mass_slots;          // per body 36 / per shaft 1 slots of the mass blocks
  std::vector<int> equation_diag_slots;
  std::vector<EquationEntry> equation_entries;  // by equation, then column
  std::vector<int> equation_entry_begin;        // m + 1 offsets into equation_entries
  std::vector<int> equation_rhs_arena;          // per equation: its rhs in the arena
  std::vector<MatrixEntry> matrix_entries;      // by force element, then entry
  Eigen::VectorXd inverse_mass_diagonal, equation_eps, kkt_rhs;
  Eigen::VectorXd force, residual, rhs_perm, rhs_perm2, velocity, constraint_rhs, constraint_value;
  std::vector<Vec3> p0;
  std::vector<Quat> q0;
  std::vector<double> angle0;
  Eigen::VectorXd vel0, vdot0, accel0, dq, dq_corr, projection, fd_plus, fd_minus;
  // per coordinate: 0 for a cyclic shaft angle, which no element reads
  // (cyclic_coordinates.cpp), else 1; fast mode's check ignores its correction
  Eigen::VectorXd position_is_read;

  // ---- building helpers ----
  void require_not_finalized(const char* what) const;
  void check_body(BodyId b, const std::string& element) const;
  void check_shaft(ShaftId s, const std::string& element) const;
  detail::BodyPose pose(BodyId b) const { return {bodies[b.index].p_W, bodies[b.index].R_WB}; }
  ConstraintId add(std::unique_ptr<Constraint> c);
  ForceId add(std::unique_ptr<ForceElement> f);

  // ---- finalize (system_build.cpp) ----
  void finalize();
  void map_elements();
  void check_assembly();
  void compute_initial_accelerations();
  void find_cyclic_coordinates();
  void build_assembly_lists();
  // max |increment_i| over the coordinates whose position some element reads
  double read_position_norm(const double* increment) const;

  // ---- evaluation (integrator.cpp) ----
  KinematicsView view() const { return {bodies, shafts, time}; }
  void gather_velocity(Eigen::VectorXd& v) const;
  void scatter_velocity(const Eigen::VectorXd& v);
  // positions = saved positions (+) dq, over the velocity coordinates
  void set_positions_from(const Eigen::VectorXd& increment);
  void save_positions();
  void evaluate_forces(bool jacobians);
  // all constraints, or only those with bounded equations (clutches, brakes)
  // velocity_residuals false leaves constraint_rhs to assemble_step
  void evaluate_constraints(bool only_bounded = false, bool velocity_residuals = true);
  void assemble_matrix(double c_damping, double c_stiffness);
  void assemble_blocks(double c_damping, double c_stiffness);  // masses, gyroscopic, force elements
  void assemble_equation(int e);
  // assemble_matrix, J v into constraint_rhs and J^T lambda into the residual
  void assemble_step(double c_damping, double c_stiffness);
  void factor_and_solve(Eigen::VectorXd& rhs_natural);
  void factor();
  void solve(Eigen::VectorXd& rhs_natural);
  void solve2(Eigen::VectorXd& a_natural, Eigen::VectorXd& b_natural);
  void solve_refined(Eigen::VectorXd& x_natural);
  void step(double h);
  // what step() restores when it takes a step again in shorter steps
  struct StepStart {
    double time = 0;
    std::vector<BodyKinematics> bodies;
    std::vector<ShaftKinematics> shafts;
    Eigen::VectorXd vdot, accel, lambda;
    std::vector<SlipMode> slip;
  };
  static constexpr int kMaxHalvings = 6;
  static constexpr double kFastCorrectionLimit = 1e-2;  // m or rad, see attempt_step
  static constexpr double kNewtonRetryCorrection = 1e-3;  // m or rad, see attempt_step
  void step_adaptively(double h, int depth);
  // false when the step must be taken again (not converged, or fast mode's
  // check failed); the state is then that of the failed iterate
  bool attempt_step(double h, int max_iterations, bool fast_check, bool last_resort);
  std::vector<StepStart> step_starts;  // one per depth of halving, kept for their buffers
  void save_step_start(StepStart& s) const;
  void restore_step_start(const StepStart& s);
  StepStatistics step_statistics;
  void check_state(double h) const;
  double kinetic_energy() const;
};

}  // namespace motive
