// Sparsity structure of the KKT matrix [H J^T; J -eps I] and its elimination
// order, computed once at finalize.
//
// Order: approximate minimum degree (Amestoy, Davis & Duff, SIAM J. Matrix
// Anal. Appl. 17(4), 1996, through Eigen's AMDOrdering) on the whole
// pattern, coordinates and equations alike.  The LDL^T runs without
// pivoting, which is admissible because the regularized matrix is
// quasi-definite (Vanderbei, SIAM J. Optim. 5(1), 1995) and each equation's
// eps is relative to its own scale (J M^-1 J^T)_ee: an equation eliminated
// before the coordinates it touches acts as a stiff penalty of compliance
// eps, whose effect on the solution (relative ~1e-8) the Newton residuals,
// which are exact, remove.  Letting AMD place the equations freely gave 10 %
// less fill on a vehicle-sized model than ordering them after body blocks.
// A greedy minimum-fill order on the supervariables (min_fill_order.h)
// replaces AMD's where it cuts the factorization's multiply-adds by 5 % or
// more: by 23 % on the UAZ SAE's KKT matrix (its leaf springs' chains of
// links: nnz(L) 4752 -> 4131) and 25 % on the HMMWV's; the M113's stays.
// It eliminates more equations before their coordinates (a joint between
// bodies a force element already couples costs no fill: 86 of the UAZ's 187
// equations against AMD's 41), so more penalty-like pivots: the solves'
// rounding grows towards u / eps ~ 1e-8 relative, the regularization's own
// level; results moved by ~3e-8 relative (the UAZ's wheel loads, 12 s).
// On a model large enough for SparseLdl's two-thread split, the order is then
// rearranged so that the split's groups are disjoint subtrees (kkt_structure.cpp).
#pragma once

#include <utility>
#include <vector>

namespace motive {

class KktStructure {
 public:
  // entries: the (row, column) pairs, in natural indices (coordinates, then
  // num_coords + equation), that may be non-zero; the diagonal is implied.
  void build(int num_coords, int num_equations, const std::vector<std::pair<int, int>>& entries);

  int size() const { return static_cast<int>(perm_.size()); }
  int permuted(int i) const { return perm_[i]; }
  // Slot of the symmetric entry (i, j) in natural indices; -1 if it is not
  // in the pattern.
  int slot(int i, int j) const;
  // Slot of (i, j) only if it lies in the stored upper triangle, else -1
  // (for scattering both halves of a symmetric block exactly once).
  int upper_slot(int i, int j) const;
  const std::vector<int>& col_ptr() const { return col_ptr_; }
  const std::vector<int>& row_idx() const { return row_idx_; }

 private:
  void build_pattern(const std::vector<std::pair<int, int>>& entries);
  void separate_groups(const std::vector<std::pair<int, int>>& entries);
  std::vector<int> perm_;  // natural index -> position in elimination order
  std::vector<int> col_ptr_, row_idx_;
};

}  // namespace motive
