// Coordinates whose position no element reads: a shaft joined to the rest
// only through velocity-level equations (a gear, a clutch, a driveline's
// couplings) and carrying no force element.  Its angle is a cyclic
// (ignorable) coordinate in the sense of Lagrangian mechanics (Goldstein,
// Poole & Safko, "Classical Mechanics", 3rd ed., sec. 2.6 and 8.2): nothing
// in the equations of motion depends on it, only on its rate.  The
// assumption, for the elements' side: a velocity-level equation J(q) v =
// rhs(t) may depend on the positions of bodies, never on a shaft's angle
// (the kernel's and the plugins' shaft couplings use speeds only).
#include "system_impl.h"


namespace motive {

void SystemImpl::find_cyclic_coordinates() {
  position_is_read = Eigen::VectorXd::Ones(n);
  std::vector<char> read(shaft_models.size(), 0);
  for (const auto& f : forces)
    for (const NodeRef& node : f->nodes())
      if (node.kind == NodeRef::Kind::Shaft) read[node.index] = 1;
  for (const auto& c : constraints) {
    bool position_level = false;
    for (int e = 0; e < c->num_equations(); ++e) position_level |= c->level(e) == Constraint::Level::Position;
    if (!position_level) continue;
    for (const NodeRef& node : c->nodes())
      if (node.kind == NodeRef::Kind::Shaft) read[node.index] = 1;
  }
  for (std::size_t i = 0; i < shaft_models.size(); ++i)
    if (shaft_models[i].offset >= 0 && !read[i]) position_is_read[shaft_models[i].offset] = 0;
}

double SystemImpl::read_position_norm(const double* increment) const {
  // a finite increment (the caller checked): weights of 0 and 1 select exactly
  if (n == 0) return 0;
  return Eigen::Map<const Eigen::VectorXd>(increment, n).cwiseAbs().cwiseProduct(position_is_read).maxCoeff();
}

}  // namespace motive
