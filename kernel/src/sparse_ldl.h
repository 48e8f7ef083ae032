// Sparse LDL^T factorization of the kernel's KKT matrix.
//
// Symbolic analysis after T. A. Davis, "Algorithm 849: A concise sparse
// Cholesky factorization package", ACM TOMS 31(4), 2005: the elimination tree
// and the patterns of L (etree reaches) are found once in analyze().  There
// is no pivoting: the matrix must be factorizable in the given order, which
// holds for symmetric quasi-definite matrices [H B^T; B -E] (H, E positive
// definite) in any order, the case of the kernel's [M J^T; J -eps I]
// (Vanderbei, SIAM J. Optim. 5(1), 1995).
//
// Numeric passes (sparse_ldl_supernodal.cpp): over runs of consecutive
// columns forming a chain of the elimination tree (a body's 6 coordinates, a
// joint's rows), stored as dense column-major panels with the union of their
// patterns (a few explicit zeros: relaxed supernodes, Ashcraft & Grimes, ACM
// TOMS 15(4), 1989), so the inner loops run over contiguous memory
// (left-looking supernodal Cholesky, Ng & Peyton, SIAM J. Sci. Comput. 14(5),
// 1993; Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006, ch. 4
// and 9).
//
// Subtree parallelism (planned in sparse_ldl_split.cpp): rows in disjoint
// subtrees of the elimination tree depend on nothing outside their subtree
// (Liu, "The role of elimination trees in sparse factorization", SIAM J.
// Matrix Anal. Appl. 11(1), 1990), so analyze() picks kGroups sets of whole
// subtrees of balanced work; a team factorizes and solves the groups
// concurrently, each also computing its columns' updates of the remaining
// ("top") rows into buffers of its own, and the top follows alone, adding the
// groups' buffers in a fixed order.  Whether a matrix is split depends on its
// pattern only, never on the team, and the same operations run in the same
// order with or without a team, so results are identical for any thread
// count.
#pragma once

#include "motive/kernel/thread_team.h"

#include <cstddef>
#include <span>
#include <vector>

namespace motive::detail {

// Sparse LDL^T of a symmetric matrix given by its upper triangle
// (diagonal included) in compressed-column form, rows ascending within each
// column, already in elimination order (the caller permutes). After analyze(),
// factorize() and solve() never allocate.
class SparseLdl {
 public:
  // Reads the pattern of an n x n matrix: column k holds the rows
  // row_idx[col_ptr[k] .. col_ptr[k+1]), strictly ascending, all <= k.
  // Computes the elimination tree, the pattern of L and allocates L and the
  // work arrays.  Throws std::invalid_argument on a malformed pattern.
  void analyze(int n, std::span<const int> col_ptr, std::span<const int> row_idx);

  // Factorizes the matrix whose upper-triangle values, in the order of the
  // row_idx given to analyze(), are `values`.  Returns false, and records the
  // column in bad_pivot(), on the first pivot D_kk that is zero or not
  // finite; the factor is then unusable until a factorize() succeeds.
  // Throws std::invalid_argument if values.size() differs from the pattern's.
  // With a team, the groups of the split (if analyze() made one) run
  // concurrently; the numbers are the same with or without a team.
  bool factorize(std::span<const double> values, ThreadTeam* team = nullptr);
  // The factor's own layout of the matrix (its panels, see below): the slot
  // of each entry of the pattern (in the order of the row_idx given to
  // analyze()) and the layout's size.  factorize_layout() takes the values
  // in their slots, zeros in every other slot, by swapping the vector with
  // its storage and factorizing in place: no copy, no scatter (the kernel
  // assembles its matrix there).  layout_values comes back holding the
  // storage of the previous factor, of the same size: to be overwritten.
  // Throws std::invalid_argument unless its size is layout_size().
  const std::vector<int>& layout_slots() const { return layout_slot_; }
  std::size_t layout_size() const { return sn_val_.size(); }
  bool factorize_layout(std::vector<double>& layout_values, ThreadTeam* team = nullptr);

  // Overwrites b with x solving L D L^T x = b.  Throws std::logic_error
  // unless the last factorize() succeeded, std::invalid_argument if the size
  // is not size().
  void solve(std::span<double> rhs_in_out, ThreadTeam* team = nullptr);
  // Two right-hand sides in one pass over L (the integrator's Newton
  // correction and its position projection share the factor).
  void solve2(std::span<double> a_in_out, std::span<double> b_in_out, ThreadTeam* team = nullptr);

  // For a pattern as analyze() takes it: the best cut of its elimination
  // tree into the two groups (0, 1) and the top (kGroups), whether or not it
  // is worth making; empty when the matrix is too small to split.  The
  // kernel reorders with it (kkt_structure.cpp).
  static std::vector<int> split_owner(int n, std::span<const int> col_ptr, std::span<const int> row_idx);

  // Column of the pivot that failed the last factorize(), -1 if none.
  int bad_pivot() const { return bad_pivot_; }
  int size() const { return n_; }
  // Number of strictly lower nonzeros of L (structural, from analyze()).
  std::size_t nnz_L() const { return nnz_l_; }
  // Smallest |D_kk| of the last factorize(); 0 if it failed.
  double min_abs_pivot() const { return min_abs_pivot_; }
  // D_jj of the caller's row j after a successful factorize() (for tests:
  // O(n) with a split).
  double pivot(int j) const;
  // Rows in each group of the split, and in the top (all rows when the
  // matrix is not split); estimated work of the longest path through the
  // split over the work of the whole factorization (1 when not split).
  static constexpr int kGroups = 2;
  int group_rows(int g) const { return static_cast<int>(split_.rows[g].size()); }
  int top_rows() const { return split_.on ? static_cast<int>(split_.top.size()) : n_; }
  double split_work_fraction() const { return split_.work_fraction; }

 private:
  // L_kj of row k: column j and its position in the column storage of L
  // (the symbolic pass's row patterns, which plan_split weighs).
  struct RowEntry {
    int col;
    int pos;
  };

  // Elimination tree, column counts and the row and column patterns of L
  // (r_ptr_, r_ent_, l_col_ptr_, l_row_) of a checked pattern.
  void symbolic(int n, std::span<const int> col_ptr, std::span<const int> row_idx, std::vector<int>& parent,
                std::vector<int>& col_count);

  // The split's plan (sparse_ldl_split.cpp): the groups of whole subtrees
  // and the top, into split_.rows / top.
  struct Split {
    std::vector<int> owner;  // the best cut found: group of each row, kGroups for the top
    bool on = false;         // plan_split made the split worth making
    double work_fraction = 1.0;
    std::vector<int> rows[kGroups];  // ascending
    std::vector<int> top;            // ascending
  };
  bool plan_split(const std::vector<int>& parent);

  // The supernodal layout and passes (sparse_ldl_supernodal.cpp).  When the
  // matrix is split, it is first renumbered group 0, group 1, top (each in
  // its own order: a topological order of the same elimination tree, so L
  // is the same up to the renumbering, Liu 1990) and no supernode spans two
  // of these regions; order_[new] is the caller's row.  Supernode s holds
  // the columns sn_col_[s] .. sn_col_[s+1]) and the rows
  // sn_row_[sn_row_ptr_[s] .. sn_row_ptr_[s+1]), ascending, its own columns
  // first; its panel (rows x columns, column-major, the diagonal block's
  // strict lower triangle holding L and its upper part unused) starts at
  // sn_val_[sn_val_ptr_[s]].  A descendant's update of supernode s is listed
  // in upd_[upd_ptr_[s] .. upd_ptr_[s+1]), sources ascending, so by region.
  //
  // Two threads writing neighbouring stretches of one array slowed each by
  // 40 % on the 2-vCPU EPYC machine, so each region's panels, pivots and
  // unknowns sit kPad doubles (4 KB) or more apart; the solves' unknowns
  // live in xw_ at xi = new index + region offset (split only), followed by
  // each group's partial sums for the top rows, interleaved by right-hand
  // side (x[xi R + q]).
  static constexpr int kPad = 512;
  static constexpr int kRegions = kGroups + 1;  // the groups, then the top
  struct Update {
    int src;    // source supernode
    int first;  // its rows [first, last) fall in the target's columns
    int last;
    int map;    // upd_map_[map + i - first]: target row of source row i >= first
    bool contiguous;  // those target rows are consecutive (a plain subtraction)
  };
  // What one region's pass writes besides L: its first failed pivot (a
  // caller's row) and smallest pivot, its scratch and, for a group, its
  // updates of the top's panels.
  struct alignas(64) Worker {
    std::vector<double> mem;
    double *acc = nullptr, *acc2 = nullptr, *top_buf = nullptr;
    int bad = -1;
    double min_abs = 0;
  };
  void build_supernodes(const std::vector<int>& parent, const std::vector<int>& col_count,
                        const std::vector<int>& new_of, std::span<const int> col_ptr, std::span<const int> row_idx);
  void apply_update(const Update& up, double* target, int m, double* acc, double* acc2) const;
  void factorize_region(int g, const double* layout_values);
  bool factorize_supernodal(const double* layout_values, ThreadTeam* team);
  template <int R>
  void forward_region(int g, double* x, double* work) const;
  template <int R>
  void backward_region(int g, double* x, double* work) const;
  template <int R>
  void solve_supernodal(double* const (&x)[R], ThreadTeam* team);

  std::vector<int> order_;                 // caller's row of each new index (split only)
  int region_[kRegions + 1] = {};          // new index where each region starts
  int sn_region_[kRegions + 1] = {};       // first supernode of each region
  int val_region_[kRegions + 1] = {};      // first panel slot of each region
  int x_region_[kRegions] = {};            // xi - new index in each region
  int x_part_[kGroups] = {};               // xi of each group's partial sum of the first top row
  std::vector<int> sn_col_, sn_row_ptr_, sn_row_, sn_val_ptr_;
  std::vector<int> sn_xi_;                 // xi of each supernode's first column
  std::vector<int> sn_row_fwd_, sn_row_bwd_;  // xi of sn_row_: for the forward scatter (a group's
                                              // top rows: its partial sums), for the backward gather
  std::vector<int> upd_ptr_, upd_cut_, upd_map_;  // upd_cut_[s * (kRegions + 1) + g]: first from region g
  std::vector<Update> upd_;
  std::vector<int> layout_slot_;           // panel slot of each entry of A (in `values` order)
  std::vector<double> layout_scratch_;     // factorize()'s values in the layout
  std::vector<double> sn_val_, ld_val_, d_inv_;  // L and L D panels, 1 / D_kk (by xi)
  std::vector<double> xw_;                 // the solves' unknowns, x[xi R + q] for R right-hand sides
  Worker worker_[kRegions];
  int sn_max_rows_ = 0;

  Split split_;
  int n_ = 0;
  std::size_t n_values_ = 0;
  std::vector<int> l_col_ptr_, l_row_;  // column storage of L, rows ascending
  std::vector<int> r_ptr_;              // row k of L: r_ent_[r_ptr_[k] .. r_ptr_[k+1])
  std::vector<RowEntry> r_ent_;         // in topological order of the etree
  std::size_t nnz_l_ = 0;
  int bad_pivot_ = -1;
  double min_abs_pivot_ = 0.0;
  bool factorized_ = false;
};

}  // namespace motive::detail
