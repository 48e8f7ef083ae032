// Time stepping: the generalized-alpha method of Chung & Hulbert (J. Appl.
// Mech. 60, 1993) in the form of Arnold & Bruls for constrained systems on
// Lie groups (Multibody Syst. Dyn. 18, 2007; Bruls, Cardona & Arnold, Mech.
// Mach. Theory 48, 2012): the equations of motion and the constraints hold
// exactly at t_n+1, the accelerations enter through the pseudo-acceleration
// recurrence
//   (1 - am) a_n+1 + am a_n = (1 - af) vdot_n+1 + af vdot_n,
//   dq = h v_n + h^2 (1/2 - beta) a_n + h^2 beta a_n+1,   q_n+1 = q_n (+) dq,
//   v_n+1 = v_n + h (1 - gamma) a_n + h gamma a_n+1,
// with rotations composed as q_n+1 = q_n exp(dq_rot) (body-frame increment).
// The constraints are enforced in the stabilized index-2 form of Gear, Gupta
// & Leimkuhler (J. Comput. Appl. Math. 12, 1985), as in Arnold, Cardona &
// Bruls, "Error analysis of generalized-alpha Lie group time integration
// methods for constrained mechanical systems", Numer. Math. 129 (2015):
// the multipliers come from the velocity-level equations J v_n+1 = rhs, and a
// second multiplier moves the positions along M^-1-weighted J^T onto
// Phi(q_n+1) = 0.  The plain index-3 form with rho_inf = 1 (the trapezoidal
// rule) is only weakly stable and lets the multipliers oscillate and grow;
// this form is stable down to no numerical damping.  Each Newton iteration
// solves, with one factorization,
//   [M + gamma' C + beta' K   J^T  ] [d vdot  ]   [ -(M vdot - f + J^T lambda) ]
//   [ J                  -eps I    ] [d lambda] = [ -(J v - rhs) / gamma'      ]
// and, for the position correction dq_c (accumulated into q_n+1),
//   [ same matrix ] [dq_c; nu] = [0; -Phi]
// with beta' = beta h^2 c, gamma' = gamma h c, c = (1 - af) / (1 - am).  The
// tangent operator of the rotation update is taken as the identity in the
// iteration matrix; the residuals are exact, so this only affects the
// convergence rate.
#include "system_impl.h"
#include "exp_map.h"
#include "format_number.h"

#include "contact_stage.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace motive {

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

struct AlphaCoefficients {
  double am, af, gamma, beta;
};

AlphaCoefficients coefficients(double rho) {
  AlphaCoefficients c;
  c.am = (2 * rho - 1) / (rho + 1);
  c.af = rho / (rho + 1);
  c.gamma = 0.5 + c.af - c.am;
  c.beta = 0.25 * (c.gamma + 0.5) * (c.gamma + 0.5);
  return c;
}

using detail::fmt;

}  // namespace

void SystemImpl::gather_velocity(Eigen::VectorXd& v) const {
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    const int o = body_models[i].offset;
    if (o < 0) continue;
    v.segment<3>(o) = bodies[i].v_W;
    v.segment<3>(o + 3) = bodies[i].w_B;
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0) v[shaft_models[i].offset] = shafts[i].speed;
}

void SystemImpl::scatter_velocity(const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    const int o = body_models[i].offset;
    if (o < 0) continue;
    bodies[i].v_W = v.segment<3>(o);
    bodies[i].w_B = v.segment<3>(o + 3);
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0) shafts[i].speed = v[shaft_models[i].offset];
  velocity = v;
}

void SystemImpl::save_positions() {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    p0[i] = bodies[i].p_W;
    q0[i] = bodies[i].q_WB;
  }
  for (std::size_t i = 0; i < shafts.size(); ++i) angle0[i] = shafts[i].angle;
}

void SystemImpl::set_positions_from(const Eigen::VectorXd& inc) {
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    const int o = body_models[i].offset;
    if (o < 0) continue;
    BodyKinematics& b = bodies[i];
    b.p_W = p0[i] + inc.segment<3>(o);
    b.q_WB = (q0[i] * detail::exp_map(inc.segment<3>(o + 3))).normalized();
    b.R_WB = b.q_WB.toRotationMatrix();
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0) shafts[i].angle = angle0[i] + inc[shaft_models[i].offset];
}

void SystemImpl::evaluate_forces(bool jacobians) {
  force.setZero();
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    const BodyModel& bm = body_models[i];
    if (bm.offset < 0) continue;
    const BodyKinematics& b = bodies[i];
    // gravity, the gyroscopic torque of the Euler equations, outside loads
    force.segment<3>(bm.offset) = bm.mass * gravity_W + body_loads[i].head<3>();
    force.segment<3>(bm.offset + 3) = -b.w_B.cross(bm.inertia * b.w_B) + b.R_WB.transpose() * body_loads[i].tail<3>();
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0) force[shaft_models[i].offset] = shaft_loads[i];

  const KinematicsView kin = view();
  // contact: detection and forces over all pairs, once, into its proxies
  if (contact) contact->update(kin);
  for (std::size_t f = 0; f < forces.size(); ++f) {
    const ElementMap& map = force_maps[f];
    double* block = arena.data() + map.data;
    const std::size_t cols = map.cols;
    if (!forces[f]->writes_every_output()) std::fill(block, block + cols * (1 + 2 * cols), 0.0);
    ForceOutput out{block, block + cols, block + cols + cols * cols, map.cols};
    forces[f]->evaluate(kin, out);
    bool finite = true;
    for (std::size_t k = 0; k < cols; ++k) {
      finite &= std::isfinite(out.force[k]);
      if (map.coord[k] >= 0) force[map.coord[k]] += out.force[k];
    }
    if (!finite)
      throw SimulationError(std::string(forces[f]->kind()) + " '" + forces[f]->name() +
                            "' produced a non-finite force at t = " + fmt(time) + " s");
    (void)jacobians;
  }
}

void SystemImpl::evaluate_constraints(bool only_bounded, bool velocity_residuals) {
  const KinematicsView kin = view();
  const std::size_t count = only_bounded ? bounded_constraints.size() : constraints.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = only_bounded ? static_cast<std::size_t>(bounded_constraints[k]) : k;
    const ElementMap& map = constraint_maps[i];
    double* block = arena.data() + map.data;
    const std::size_t rows = map.rows, cols = map.cols;
    if (!constraints[i]->writes_every_output()) std::fill(block, block + rows * (cols + 2), 0.0);
    ConstraintOutput out{block, block + rows, block + rows + rows * cols, map.cols};
    constraints[i]->evaluate(kin, out);
    for (int r = 0; r < map.rows; ++r) {
      const int e = map.first_equation + r;
      double jv = 0;
      if (velocity_residuals)
        for (int k = equation_entry_begin[e]; k < equation_entry_begin[e + 1]; ++k)
          jv += arena[equation_entries[k].arena] * velocity[equation_entries[k].coord];
      constraint_rhs[e] = jv - out.rhs[r];  // velocity-level violation (assemble_step's otherwise)
      constraint_value[e] = out.value[r];
      if (!std::isfinite(jv) || !std::isfinite(out.value[r]))
        throw SimulationError(std::string(constraints[i]->kind()) + " '" + constraints[i]->name() +
                              "' has a non-finite equation at t = " + fmt(time) + " s");
    }
  }
}

void SystemImpl::assemble_matrix(double c_damping, double c_stiffness) {
  assemble_blocks(c_damping, c_stiffness);
  for (int e = 0; e < m; ++e) assemble_equation(e);
}

void SystemImpl::assemble_blocks(double c_damping, double c_stiffness) {
  std::copy(base_values.begin(), base_values.end(), values.begin());
  // symmetric part of the gyroscopic damping, 1/2 ([w]x J - J [w]x)
  int k = 0;
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    const BodyModel& bm = body_models[i];
    if (bm.offset < 0) continue;
    const Mat3 W = skew(bodies[i].w_B);
    const Mat3 G = 0.5 * (W * bm.inertia - bm.inertia * W) * c_damping;
    for (int r = 3; r < 6; ++r)
      for (int c = 3; c < 6; ++c) {
        const int s = mass_slots[k + r * 6 + c];
        if (s >= 0) values[s] += G(r - 3, c - 3);
      }
    k += 36;
  }
  for (const ElementMap& map : force_maps) {
    const std::size_t damping = static_cast<std::size_t>(map.cols) * map.cols;  // from the stiffness entry
    for (int k = map.entries_begin; k < map.entries_end; ++k) {
      const double* K = arena.data() + matrix_entries[k].arena;
      values[matrix_entries[k].slot] += c_stiffness * K[0] + c_damping * K[damping];
    }
  }
}

// Each equation's diagonal gets -eps_e, eps_e = delta (J M^-1 J^T)_ee with
  // M^-1 taken diagonal.  The elimination order puts some equations before
  // (or after more than enough of) the coordinates they touch, so their
  // pivots are -eps_e plus round-off: eps_e must be on the scale of the
  // equation, not a fixed number, or small inertias turn those pivots into
  // noise.  The matrix is then that of a stiff penalty with compliance eps_e;
  // the residuals stay those of the exact constraints, so Newton recovers
// them (the regularization slows convergence by a factor ~delta).
namespace {
constexpr double kRelativeRegularization = 1e-8;
}

void SystemImpl::assemble_equation(int e) {
  if (slip[e] != SlipMode::Locked) {
    values[equation_diag_slots[e]] = -1;  // the multiplier is held at its bound
    equation_eps[e] = 0;
    return;
  }
  double scale = 0;
  for (int k = equation_entry_begin[e]; k < equation_entry_begin[e + 1]; ++k) {
    const EquationEntry& entry = equation_entries[k];
    const double j = arena[entry.arena];
    values[entry.slot] += j;
    scale += j * j * inverse_mass_diagonal[entry.coord];
  }
  equation_eps[e] = kRelativeRegularization * scale + 1e-300;
  values[equation_diag_slots[e]] -= equation_eps[e];
}

// The iteration's one pass over the Jacobian entries: the matrix (as
// assemble_matrix), J v (the velocity-level residuals evaluate_constraints
// left out) and J^T lambda into the residual's head, each sum in the same
// order as the separate passes it replaces.
void SystemImpl::assemble_step(double c_damping, double c_stiffness) {
  assemble_blocks(c_damping, c_stiffness);
  double* r = residual.data();
  const double* const inverse_mass = inverse_mass_diagonal.data();
  for (int e = 0; e < m; ++e) {
    const EquationEntry* first = equation_entries.data() + equation_entry_begin[e];
    const EquationEntry* last = equation_entries.data() + equation_entry_begin[e + 1];
    const double l = lambda[e];
    double jv = 0;
    if (slip[e] == SlipMode::Locked) {
      double scale = 0;
      for (const EquationEntry* p = first; p != last; ++p) {
        const double j = arena[p->arena];
        jv += j * velocity[p->coord];
        r[p->coord] += j * l;
        values[p->slot] += j;
        scale += j * j * inverse_mass[p->coord];
      }
      equation_eps[e] = kRelativeRegularization * scale + 1e-300;
      values[equation_diag_slots[e]] -= equation_eps[e];
    } else {
      for (const EquationEntry* p = first; p != last; ++p) {
        const double j = arena[p->arena];
        jv += j * velocity[p->coord];
        r[p->coord] += j * l;
      }
      values[equation_diag_slots[e]] = -1;  // the multiplier is held at its bound
      equation_eps[e] = 0;
    }
    constraint_rhs[e] = jv - arena[equation_rhs_arena[e]];
    if (!std::isfinite(jv)) {
      for (std::size_t i = 0; i < constraints.size(); ++i)
        if (e >= constraint_maps[i].first_equation && e < constraint_maps[i].first_equation + constraint_maps[i].rows)
          throw SimulationError(std::string(constraints[i]->kind()) + " '" + constraints[i]->name() +
                                "' has a non-finite equation at t = " + fmt(time) + " s");
    }
  }
}

void SystemImpl::factor_and_solve(Eigen::VectorXd& x) {
  factor();
  solve(x);
}

void SystemImpl::solve(Eigen::VectorXd& x) {
  for (int i = 0; i < kkt.size(); ++i) rhs_perm[kkt.permuted(i)] = x[i];
  ldl.solve(std::span<double>(rhs_perm.data(), rhs_perm.size()), team.get());
  for (int i = 0; i < kkt.size(); ++i) x[i] = rhs_perm[kkt.permuted(i)];
}

// Iterative refinement against the matrix without its regularization, for
// the one-shot solves of finalize() that no Newton iteration corrects.
void SystemImpl::solve_refined(Eigen::VectorXd& x) {
  kkt_rhs = x;
  refine_values = values;  // factor() takes `values` (SparseLdl::factorize_layout)
  factor();
  solve(x);
  const auto& cp = kkt.col_ptr();
  const auto& ri = kkt.row_idx();
  const std::vector<int>& layout = ldl.layout_slots();  // where `values` keeps entry p
  for (int pass = 0; pass < 3; ++pass) {
    // r = b - A x in elimination order, A = stored upper triangle + eps back on equations
    for (int i = 0; i < kkt.size(); ++i) {
      rhs_perm2[kkt.permuted(i)] = x[i];
      rhs_perm[kkt.permuted(i)] = kkt_rhs[i];
    }
    for (int c = 0; c < kkt.size(); ++c)
      for (int p = cp[c]; p < cp[c + 1]; ++p) {
        const int r = ri[p];
        const double a = refine_values[layout[p]];
        rhs_perm[r] -= a * rhs_perm2[c];
        if (r != c) rhs_perm[c] -= a * rhs_perm2[r];
      }
    for (int e = 0; e < m; ++e) rhs_perm[kkt.permuted(n + e)] -= equation_eps[e] * x[n + e];
    ldl.solve(std::span<double>(rhs_perm.data(), rhs_perm.size()), team.get());
    for (int i = 0; i < kkt.size(); ++i) x[i] += rhs_perm[kkt.permuted(i)];
  }
}

void SystemImpl::solve2(Eigen::VectorXd& a, Eigen::VectorXd& b) {
  for (int i = 0; i < kkt.size(); ++i) {
    rhs_perm[kkt.permuted(i)] = a[i];
    rhs_perm2[kkt.permuted(i)] = b[i];
  }
  ldl.solve2(std::span<double>(rhs_perm.data(), rhs_perm.size()), std::span<double>(rhs_perm2.data(), rhs_perm2.size()),
             team.get());
  for (int i = 0; i < kkt.size(); ++i) {
    a[i] = rhs_perm[kkt.permuted(i)];
    b[i] = rhs_perm2[kkt.permuted(i)];
  }
}

void SystemImpl::factor() {
  if (!ldl.factorize_layout(values, team.get())) {
    const int bad = ldl.bad_pivot();
    int natural = -1;
    for (int i = 0; i < kkt.size(); ++i)
      if (kkt.permuted(i) == bad) natural = i;
    std::string what = "coordinate " + std::to_string(natural);
    if (natural >= n) {
      const int e = natural - n;
      for (std::size_t i = 0; i < constraints.size(); ++i)
        if (e >= constraint_maps[i].first_equation && e < constraint_maps[i].first_equation + constraint_maps[i].rows)
          what = std::string(constraints[i]->kind()) + " '" + constraints[i]->name() + "'";
    } else {
      for (const auto& b : body_models)
        if (b.offset >= 0 && natural >= b.offset && natural < b.offset + 6) what = "body '" + b.name + "'";
      for (const auto& s : shaft_models)
        if (s.offset == natural) what = "shaft '" + s.name + "'";
    }
    throw SimulationError("the iteration matrix is singular or not finite at " + what + ", t = " + fmt(time) + " s");
  }
}

// Consistent accelerations and multipliers at the initial state:
//   [M B^T; B 0] [vdot; lambda] = [f; -d/dt(B v - rhs)],
// the time derivative of the velocity-level residual taken by central
// differences along the motion (q +- tau v, t +- tau), which needs no second
// derivatives from the elements.
void SystemImpl::compute_initial_accelerations() {
  // Consistent initial velocities first: the M-weighted projection of the
  // given velocities onto J v = rhs, [M J^T; J 0] [v; mu] = [M v0; rhs], so
  // that a body started at rest under a moving actuator does not make the
  // index-3 multipliers oscillate.
  save_positions();
  gather_velocity(vel0);
  velocity = vel0;
  evaluate_forces(true);
  evaluate_constraints();
  // a clutch may start slipping: its equation takes no part in the projection
  for (int e : bounded_equations) slip[e] = SlipMode::AtUpper;
  assemble_matrix(0, 0);
  for (int e : bounded_equations) slip[e] = SlipMode::Locked;
  for (const auto& bm : body_models) {
    if (bm.offset < 0) continue;
    residual.segment<3>(bm.offset) = bm.mass * vel0.segment<3>(bm.offset);
    residual.segment<3>(bm.offset + 3) = bm.inertia * vel0.segment<3>(bm.offset + 3);
  }
  for (const auto& sm : shaft_models)
    if (sm.offset >= 0) residual[sm.offset] = sm.inertia * vel0[sm.offset];
  // rhs of each row: J v = rhs, i.e. J v0 - (J v0 - rhs)
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ElementMap& map = constraint_maps[i];
    const double* J = arena.data() + map.data + map.rows;
    for (int r = 0; r < map.rows; ++r) {
      double jv = 0;
      for (int c = 0; c < map.cols; ++c)
        if (map.coord[c] >= 0) jv += J[r * map.cols + c] * vel0[map.coord[c]];
      residual[n + map.first_equation + r] = jv - constraint_rhs[map.first_equation + r];
    }
  }
  for (int e : bounded_equations) residual[n + e] = 0;
  solve_refined(residual);
  vel0 = residual.head(n);
  scatter_velocity(vel0);
  // a clutch or brake whose sides start at different speeds starts slipping,
  // its friction opposing the slip
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ElementMap& map = constraint_maps[i];
    constraints[i]->multiplier_bounds(time, lo.data() + map.first_equation, hi.data() + map.first_equation);
  }
  evaluate_constraints();
  for (int e : bounded_equations) {
    const double s = constraint_rhs[e];
    slip[e] = s > 0 ? SlipMode::AtUpper : s < 0 ? SlipMode::AtLower : SlipMode::Locked;
  }

  gather_velocity(vel0);
  velocity = vel0;
  const double t0 = time;
  const double vmax = vel0.size() ? vel0.lpNorm<Eigen::Infinity>() : 0.0;
  const double tau = std::min(1e-4, 1e-5 / std::max(vmax, 1e-12));
  for (int sgn : {1, -1}) {
    dq = vel0 * (sgn * tau);
    set_positions_from(dq);
    time = t0 + sgn * tau;
    evaluate_constraints();
    (sgn > 0 ? fd_plus : fd_minus) = constraint_rhs;
  }
  time = t0;
  dq.setZero();
  set_positions_from(dq);
  for (int pass = 0; pass < 3; ++pass) {
    evaluate_forces(true);
    evaluate_constraints();
    assemble_matrix(0, 0);
    residual.head(n) = force;
    for (int e = 0; e < m; ++e) residual[n + e] = -(fd_plus[e] - fd_minus[e]) / (2 * tau);
    // multipliers held at a bound act as known forces
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      const ElementMap& map = constraint_maps[i];
      const double* J = arena.data() + map.data + map.rows;
      for (int r = 0; r < map.rows; ++r) {
        const int e = map.first_equation + r;
        if (slip[e] == SlipMode::Locked) continue;
        const double bound = slip[e] == SlipMode::AtUpper ? hi[e] : lo[e];
        residual[n + e] = -bound;
        for (int c = 0; c < map.cols; ++c)
          if (map.coord[c] >= 0) residual[map.coord[c]] -= J[r * map.cols + c] * bound;
      }
    }
    solve_refined(residual);
    vdot = residual.head(n);
    lambda = residual.tail(m);
    bool changed = false;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      const ElementMap& map = constraint_maps[i];
      if (!constraints[i]->multiplier_bounds(time, lo.data() + map.first_equation, hi.data() + map.first_equation)) continue;
      for (int r = 0; r < map.rows; ++r) {
        const int e = map.first_equation + r;
        if (slip[e] == SlipMode::Locked && (lambda[e] > hi[e] || lambda[e] < lo[e])) {
          slip[e] = lambda[e] > hi[e] ? SlipMode::AtUpper : SlipMode::AtLower;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  accel = vdot;
}

void SystemImpl::step(double h) {
  if (!finalized) throw ModelError("step: finalize() the system first");
  if (!(h > 0) || !std::isfinite(h)) throw ModelError("step: the step size must be > 0 s, got " + fmt(h));
  ++step_statistics.steps;
  // the SMC one-step friction law's displacement time is the step asked
  // for, not a halved retry's: Chrono's ChContactSMC takes the system's
  // step, which its integrator does not subdivide
  if (contact) contact->step = h;
  step_adaptively(h, 0);
}

// Newton's iteration that does not converge within its iterations means the
// step is too long for the motion it has to follow (an input that jumps, an
// impact): accepting its iterate is how a run diverges.  Such a step is taken
// again from its start as two half steps, down to 2^-kMaxHalvings of it;
// fast mode (one linearized iteration) first retries the step with Newton's
// iterations when its constraint violation or correction says the
// linearization was poor.  Where even the shortest step fails, its last
// iterate is kept and counted, and check_state() decides.
void SystemImpl::step_adaptively(double h, int depth) {
  if (step_starts.size() <= static_cast<std::size_t>(depth)) step_starts.resize(depth + 1);
  StepStart& start = step_starts[depth];
  save_step_start(start);
  if (settings.fast_mode) {
    if (attempt_step(h, 1, true, false)) return;
    ++step_statistics.fast_fallbacks;
    restore_step_start(start);
  }
  if (attempt_step(h, settings.max_iterations, false, depth >= kMaxHalvings)) return;
  ++step_statistics.halvings;
  restore_step_start(start);
  step_adaptively(h / 2, depth + 1);
  step_adaptively(h / 2, depth + 1);
}

void SystemImpl::save_step_start(StepStart& s) const {
  s.time = time;
  s.bodies = bodies;
  s.shafts = shafts;
  s.vdot = vdot;
  s.accel = accel;
  s.lambda = lambda;
  s.slip = slip;
}

void SystemImpl::restore_step_start(const StepStart& s) {
  time = s.time;
  bodies = s.bodies;
  shafts = s.shafts;
  vdot = s.vdot;
  accel = s.accel;
  lambda = s.lambda;
  slip = s.slip;
  gather_velocity(velocity);
}

bool SystemImpl::attempt_step(double h, int max_it, bool fast_check, bool last_resort) {
  if (settings.collect_timings) ++timings.steps;
  // the step's phases, timed only when asked (a timer inside each small
  // function cost 4 % of a vehicle step even when off)
  const bool timed = settings.collect_timings;
  auto phase = [timed](double& into, auto&& f) {
    if (!timed) return f();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    into += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const AlphaCoefficients ac = coefficients(settings.rho_infinity);
  const double c = (1 - ac.af) / (1 - ac.am);
  const double beta_p = ac.beta * h * h * c, gamma_p = ac.gamma * h * c;

  save_positions();
  gather_velocity(vel0);
  vdot0 = vdot;
  accel0 = accel;
  const double t0 = time;
  time = t0 + h;
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ElementMap& map = constraint_maps[i];
    constraints[i]->multiplier_bounds(time, lo.data() + map.first_equation, hi.data() + map.first_equation);
  }

  // kinematics at t_n+1 from the current iterate of vdot
  auto update_kinematics = [&]() {
    // a_n+1, then dq and v_n+1; `residual` head is scratch for a_n+1
    Eigen::Ref<Eigen::VectorXd> a1 = residual.head(n);
    a1 = (c * vdot + (ac.af * vdot0 - ac.am * accel0) / (1 - ac.am));
    dq = h * vel0 + (h * h * (0.5 - ac.beta)) * accel0 + (h * h * ac.beta) * a1 + dq_corr;
    set_positions_from(dq);
    velocity = vel0 + (h * (1 - ac.gamma)) * accel0 + (h * ac.gamma) * a1;
    scatter_velocity(velocity);
  };

  dq_corr.setZero();
  int iterations = 0;
  bool converged = false;
  double first_correction = 0, last_correction = 0;
  for (int pass = 0; pass < 4; ++pass) {
    for (int it = 0; it < max_it; ++it) {
      update_kinematics();
      phase(timings.forces, [&] { evaluate_forces(true); });
      phase(timings.constraints, [&] { evaluate_constraints(false, false); });
      // residuals of the equations of motion and of the constraints (J^T
      // lambda and J v in assemble_step's pass)
      Eigen::Ref<Eigen::VectorXd> r = residual.head(n);
      r = -force;
      for (const auto& bm : body_models) {
        if (bm.offset < 0) continue;
        r.segment<3>(bm.offset) += bm.mass * vdot.segment<3>(bm.offset);
        r.segment<3>(bm.offset + 3) += bm.inertia * vdot.segment<3>(bm.offset + 3);
      }
      for (const auto& sm : shaft_models)
        if (sm.offset >= 0) r[sm.offset] += sm.inertia * vdot[sm.offset];
      phase(timings.assembly, [&] { assemble_step(gamma_p, beta_p); });
      for (int e = 0; e < m; ++e) {
        if (slip[e] != SlipMode::Locked)
          residual[n + e] = (slip[e] == SlipMode::AtUpper ? hi[e] : lo[e]) - lambda[e];
        else
          residual[n + e] = constraint_rhs[e] / gamma_p;
      }
      residual = -residual;
      phase(timings.factorization, [&] { factor(); });
      // position projection onto Phi = 0 shares the factorization and the pass
      projection.head(n).setZero();
      bool any_position = false;
      for (int e = 0; e < m; ++e) {
        const bool pos = !equation_is_velocity[e] && slip[e] == SlipMode::Locked;
        projection[n + e] = pos ? -constraint_value[e] : 0.0;
        any_position |= pos && constraint_value[e] != 0;
      }
      phase(timings.solves, [&] {
        if (any_position) solve2(residual, projection);
        else solve(residual);
      });
      vdot += residual.head(n);
      lambda += residual.tail(m);
      double position_correction = 0;
      if (any_position) {
        dq_corr += projection.head(n);
        position_correction = projection.head(n).lpNorm<Eigen::Infinity>();
      }
      ++iterations;
      const double correction =
          std::max(position_correction, beta_p * (n ? residual.head(n).lpNorm<Eigen::Infinity>() : 0.0));
      if (!std::isfinite(correction)) {
        last_correction = correction;
        converged = false;
        break;
      }
      // fast mode's check: a cyclic shaft's angle (cyclic_coordinates.cpp)
      // enters no element, so however far the iteration moves it, the
      // linearization stays exact (a gear shift makes the crankshaft's
      // speed jump: its angle's correction reaches 0.3 rad at 2 ms while
      // Newton's next correction is 3e-7)
      if (it == 0)
        first_correction =
            fast_check ? std::max(position_correction, beta_p * read_position_norm(residual.data())) : correction;
      last_correction = correction;
      converged = correction < settings.tolerance;
      if (converged) break;
    }
    if (!std::isfinite(last_correction)) break;
    update_kinematics();
    if (bounded_equations.empty()) break;
    // clutches: lock a slipping one whose slip speed reversed, release a
    // locked one whose torque exceeds its capacity
    evaluate_constraints(true);
    bool changed = false;
    for (int e : bounded_equations) {
      const double s = constraint_rhs[e];
      if (slip[e] == SlipMode::Locked) {
        if (lambda[e] > hi[e] || lambda[e] < lo[e]) {
          slip[e] = lambda[e] > hi[e] ? SlipMode::AtUpper : SlipMode::AtLower;
          changed = true;
        }
      } else if (hi[e] > lo[e] && ((slip[e] == SlipMode::AtUpper && s < 0) || (slip[e] == SlipMode::AtLower && s > 0))) {
        // a clutch of zero capacity (an open brake) transmits nothing whichever
        // way it slips: locking it would only be undone by the next pass
        slip[e] = SlipMode::Locked;
        changed = true;
      }
    }
    if (!changed) break;
  }
  last_iterations = iterations;
  if (!std::isfinite(last_correction)) {
    if (!last_resort) return false;
    throw SimulationError("the Newton iteration diverged at t = " + fmt(time) + " s");
  }
  accel = c * vdot + (ac.af * vdot0 - ac.am * accel0) / (1 - ac.am);
  if (fast_check) {
    // one linearized iteration is trusted while its correction stays within
    // the step's ordinary size: kFastCorrectionLimit, in metres (or radians)
    // of position, is far above what a smooth step's correction is (1e-5 m
    // at 2 ms for a wheeled vehicle; a tracked vehicle settling on its shoes
    // reaches millimetres) and below what an input jump gives; measured
    // over the positions some element reads (not a cyclic shaft's angle)
    if (!(first_correction < kFastCorrectionLimit)) return false;
  } else if (!converged && !(last_correction < kNewtonRetryCorrection)) {
    // a Newton iteration that stalls short of the tolerance at a small
    // correction (contact-rich models: a tracked vehicle's) is kept as
    // before; one left with a large correction is retaken
    if (!last_resort) return false;
    ++step_statistics.unconverged_steps;
  }
  check_state(h);
  return true;
}

double SystemImpl::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < body_models.size(); ++i) {
    if (body_models[i].offset < 0) continue;
    const BodyKinematics& b = bodies[i];
    e += 0.5 * body_models[i].mass * b.v_W.squaredNorm() + 0.5 * b.w_B.dot(body_models[i].inertia * b.w_B);
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0) e += 0.5 * shaft_models[i].inertia * shafts[i].speed * shafts[i].speed;
  return e;
}

void SystemImpl::check_state(double h) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyKinematics& b = bodies[i];
    if (!b.p_W.allFinite() || !b.q_WB.coeffs().allFinite() || !b.v_W.allFinite() || !b.w_B.allFinite())
      throw SimulationError("body '" + body_models[i].name + "' reached a non-finite state at t = " + fmt(time) +
                            " s (step " + fmt(h) + " s); the simulation diverged");
  }
  for (std::size_t i = 0; i < shafts.size(); ++i)
    if (!std::isfinite(shafts[i].angle) || !std::isfinite(shafts[i].speed))
      throw SimulationError("shaft '" + shaft_models[i].name + "' reached a non-finite state at t = " + fmt(time) +
                            " s; the simulation diverged");
  const double ke = kinetic_energy();
  if (ke > settings.max_kinetic_energy) {
    std::size_t worst = 0;
    double worst_e = -1;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (body_models[i].offset < 0) continue;
      const double e = 0.5 * body_models[i].mass * bodies[i].v_W.squaredNorm() +
                       0.5 * bodies[i].w_B.dot(body_models[i].inertia * bodies[i].w_B);
      if (e > worst_e) {
        worst_e = e;
        worst = i;
      }
    }
    throw SimulationError("kinetic energy " + fmt(ke) + " J exceeds the limit " + fmt(settings.max_kinetic_energy) +
                          " J at t = " + fmt(time) + " s (largest: body '" + body_models[worst].name +
                          "'); the simulation diverged");
  }
}

}  // namespace motive
