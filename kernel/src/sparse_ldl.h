// Sparse LDL^T factorization of the kernel's KKT matrix.
//
// Symbolic analysis after T. A. Davis, "Algorithm 849: A concise sparse
// Cholesky factorization package", ACM TOMS 31(4), 2005: the elimination tree
// and the row patterns of L (etree reaches) are found once in analyze().  The
// split path's factorize() computes row k of L and D_kk by a sparse
// triangular solve against the rows above it (Davis's up-looking
// ldl_numeric); the supernodal path below does the same elimination by
// columns of dense blocks.  There is no pivoting: the matrix must be
// factorizable in the given order, which holds for symmetric quasi-definite
// matrices [H B^T; B -E] (H, E positive definite) in any order, the case of
// the kernel's [M J^T; J -eps I] ordered so each constraint row follows the
// coordinates it touches (Vanderbei, SIAM J. Optim. 5(1), 1995).
//
// Supernodes (sparse_ldl_supernodal.cpp): when the matrix is not split, the
// numeric passes run instead over runs of consecutive columns forming a chain
// of the elimination tree (a body's 6 coordinates, a joint's rows), stored as
// dense column-major panels with the union of their patterns (a few explicit
// zeros: relaxed supernodes, Ashcraft & Grimes, ACM TOMS 15(4), 1989), so the
// inner loops run over contiguous memory (left-looking supernodal Cholesky,
// Ng & Peyton, SIAM J. Sci. Comput. 14(5), 1993; Davis, "Direct Methods for
// Sparse Linear Systems", SIAM 2006, ch. 4 and 9).
//
// Subtree parallelism (sparse_ldl_split.cpp): rows in disjoint subtrees of
// the elimination tree depend on nothing outside their subtree (Liu, "The
// role of elimination trees in sparse factorization", SIAM J. Matrix Anal.
// Appl. 11(1), 1990), so analyze() picks kGroups sets of whole subtrees of
// balanced work; a team factorizes and solves the groups concurrently, each
// also computing its columns' share of the remaining ("top") rows, and the
// top rows follow alone.  Whether a matrix is split depends on its pattern
// only, never on the team, so results are identical for any thread count.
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
  // Rows in each group of the split, and in the top (all rows when the
  // matrix is not split); estimated work of the longest path through the
  // split over the work of the whole factorization (1 when not split).
  static constexpr int kGroups = 2;
  int group_rows(int g) const { return static_cast<int>(split_.rows[g].size()); }
  int top_rows() const { return split_.on ? static_cast<int>(split_.top.size()) : n_; }
  double split_work_fraction() const { return split_.work_fraction; }

 private:
  // L_kj of row k: column j and its position in the column storage of L.
  struct RowEntry {
    int col;
    int pos;
  };

  // The heart of ldl_numeric for the entries [first, last) of a row's
  // pattern, in topological order: each L_kj = y_j / D_jj is final once the
  // columns before it have updated y; column j's entries above row k (those
  // stored before L_kj) then update y, and d -= L_kj y_j.  Returns d.
  static double eliminate(const RowEntry* first, const RowEntry* last, double d, double* y, const int* lp,
                          const int* li, double* lx, const double* d_inv) {
    for (const RowEntry* e = first; e != last; ++e) {
      const int j = e->col, pos = e->pos;
      const double yj = y[j];
      y[j] = 0.0;
      for (int p = lp[j]; p < pos; ++p) y[li[p]] -= lx[p] * yj;
      const double l_kj = yj * d_inv[j];
      d -= l_kj * yj;
      lx[pos] = l_kj;
    }
    return d;
  }

  // The concurrent schedule (sparse_ldl_split.cpp).  Its storage is in a
  // physical order of its own: group 0's rows, a gap of kPadRows, group 1's,
  // another gap, the top's; L's columns likewise with gaps of kPadL slots;
  // so the two threads never write within 4 KB of each other (two cores
  // writing neighbouring stretches of one array slowed each half by 40 % on
  // the 2-vCPU EPYC machine, far more than the few lines they share explain).
  // Entries of r_ent_, l_row_, a_row_ then hold physical indices.
  // For top row q (row top[q]): its entries whose column lies in group g,
  // those whose column is in the top (each with a slot for the groups'
  // partial sums), and the values of A's column top[q] in group g or top.
  static constexpr int kPadRows = 512, kPadL = 512;
  struct Split {
    std::vector<int> owner;  // the best cut found: group of each row, kGroups for the top
    bool on = false;         // build_split made the split worth making
    double work_fraction = 1.0;
    std::vector<int> rows[kGroups];  // ascending
    std::vector<int> top;            // ascending
    std::vector<int> phys;           // physical index of each row
    int top_phys = 0;                // physical index of the first top row
    std::vector<int> group_ptr[kGroups];
    std::vector<RowEntry> group_ent[kGroups];
    std::vector<int> top_ptr;  // top-column entries of top row q: top_ent[top_ptr[q] .. top_ptr[q+1])
    std::vector<RowEntry> top_ent;
    std::vector<int> a_ptr[kGroups + 1];  // [kGroups]: the top's share
    std::vector<int> a_pos[kGroups + 1];  // positions in `values`
    std::vector<int> col_top;  // per physical column: where its top rows begin
    // What one group's thread writes, in one block with kPadRows of margin
    // on each side: its dense accumulator, its partial sums for the top rows
    // (one per top_ent slot, one per top row for D, two per top row for the
    // forward solve), its first failed pivot and smallest pivot.
    struct alignas(64) Group {
      std::vector<double> mem;
      double *y = nullptr, *contrib = nullptr, *d_part = nullptr, *f_part = nullptr;
      int bad = -1;
      double min_abs = 0;
    };
    Group group[kGroups];
    // D^-1, L and the right-hand sides in physical order, with margins
    std::vector<double> d_mem, l_mem, x_mem[2];
    double *d_inv = nullptr, *lx = nullptr, *x[2] = {nullptr, nullptr};
  };
  // The groups of whole subtrees and the top, into split_.rows / top.
  bool plan_split(const std::vector<int>& parent);
  // Moves L, D and the accumulators to the physical layout and builds the
  // schedule's lists (after plan_split, for contiguous groups).
  void build_split();
  void factorize_group(int g, std::span<const double> values);
  bool factorize_split(std::span<const double> values, ThreadTeam* team);
  template <int R>
  void solve_split(double* const (&x)[R], ThreadTeam* team);

  // The supernodal layout and passes (sparse_ldl_supernodal.cpp).  Supernode
  // s holds the columns sn_col_[s] .. sn_col_[s+1]) and the rows
  // sn_row_[sn_row_ptr_[s] .. sn_row_ptr_[s+1]), ascending, its own columns
  // first; its panel (rows x columns, column-major, the diagonal block's
  // strict lower triangle holding L and its upper part unused) starts at
  // sn_val_[sn_val_ptr_[s]].  A descendant's update of supernode s is listed
  // in upd_[upd_ptr_[s] .. upd_ptr_[s+1]), sources ascending.
  struct Update {
    int src;    // source supernode
    int first;  // its rows [first, last) fall in the target's columns
    int last;
    int map;    // upd_map_[map + i - first]: target row of source row i >= first
  };
  void build_supernodes(const std::vector<int>& parent, const std::vector<int>& col_count);
  bool factorize_supernodal(std::span<const double> values);
  template <int R>
  void solve_supernodal(double* const (&x)[R]);

  std::vector<int> sn_col_, sn_row_ptr_, sn_row_, sn_val_ptr_;
  std::vector<int> upd_ptr_, upd_map_;
  std::vector<Update> upd_;
  std::vector<int> a_dst_;   // panel slot of each value of A
  std::vector<double> sn_val_, ld_val_, sn_work_;  // L and L D panels, scratch
  int sn_max_rows_ = 0, sn_max_cols_ = 0;

  Split split_;
  int n_ = 0;
  std::vector<int> a_col_ptr_, a_row_;  // pattern of A's upper triangle
  std::vector<int> l_col_ptr_, l_row_;  // column storage of L, rows ascending
  std::vector<int> r_ptr_;              // row k of L: r_ent_[r_ptr_[k] .. r_ptr_[k+1])
  std::vector<RowEntry> r_ent_;         // in topological order of the etree
  std::vector<double> d_inv_;  // 1 / D_kk (supernodal layout)
  std::size_t nnz_l_ = 0;
  int bad_pivot_ = -1;
  double min_abs_pivot_ = 0.0;
  bool factorized_ = false;
};

}  // namespace motive::detail
