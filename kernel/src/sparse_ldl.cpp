// Symbolic analysis of the sparse LDL^T after Davis, ACM TOMS 31(4), 2005
// (ldl_symbolic): elimination tree, row and column patterns of L; then either
// the subtree split (sparse_ldl_split.cpp, up-looking over the row patterns)
// or the supernodal layout (sparse_ldl_supernodal.cpp).
#include "sparse_ldl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace motive::detail {

namespace {

[[noreturn]] void bad_pattern(const std::string& what) {
  throw std::invalid_argument("SparseLdl::analyze: " + what);
}

}  // namespace

void SparseLdl::analyze(int n, std::span<const int> col_ptr, std::span<const int> row_idx) {
  // check the pattern once here, so factorize() can trust it
  if (n < 0) bad_pattern("n = " + std::to_string(n) + " < 0");
  if (col_ptr.size() != static_cast<std::size_t>(n) + 1)
    bad_pattern("col_ptr has " + std::to_string(col_ptr.size()) + " entries, expected n + 1 = " +
                std::to_string(n + 1));
  if (col_ptr[0] != 0) bad_pattern("col_ptr[0] = " + std::to_string(col_ptr[0]) + ", expected 0");
  for (int k = 0; k < n; ++k) {
    if (col_ptr[k + 1] < col_ptr[k])
      bad_pattern("col_ptr decreases at column " + std::to_string(k));
  }
  if (row_idx.size() != static_cast<std::size_t>(col_ptr[n]))
    bad_pattern("row_idx has " + std::to_string(row_idx.size()) + " entries, col_ptr[n] = " +
                std::to_string(col_ptr[n]));
  for (int k = 0; k < n; ++k) {
    for (int p = col_ptr[k]; p < col_ptr[k + 1]; ++p) {
      const int i = row_idx[p];
      if (i < 0 || i > k)
        bad_pattern("row " + std::to_string(i) + " in column " + std::to_string(k) +
                    " is outside the upper triangle");
      if (p > col_ptr[k] && i <= row_idx[p - 1])
        bad_pattern("rows of column " + std::to_string(k) + " are not strictly ascending");
    }
  }

  n_ = n;
  n_values_ = row_idx.size();
  factorized_ = false;
  bad_pivot_ = -1;
  min_abs_pivot_ = 0.0;
  std::vector<int> parent, col_count;
  symbolic(n, col_ptr, row_idx, parent, col_count);
  nnz_l_ = l_row_.size();
  split_ = Split{};
  std::vector<int> new_of(n);  // new index of each of the caller's rows
  order_.clear();
  if (plan_split(parent)) {
    split_.on = true;
    // renumber group 0, group 1, top and analyze the renumbered pattern
    for (const auto* list : {&split_.rows[0], &split_.rows[1], &split_.top})
      for (int k : *list) {
        new_of[k] = static_cast<int>(order_.size());
        order_.push_back(k);
      }
    std::vector<std::vector<int>> cols(n);
    for (int k = 0; k < n; ++k)
      for (int p = col_ptr[k]; p < col_ptr[k + 1]; ++p) {
        const int a = new_of[row_idx[p]], b = new_of[k];
        cols[std::max(a, b)].push_back(std::min(a, b));
      }
    std::vector<int> pc(n + 1, 0), pr;
    pr.reserve(row_idx.size());
    for (int k = 0; k < n; ++k) {
      std::sort(cols[k].begin(), cols[k].end());
      pr.insert(pr.end(), cols[k].begin(), cols[k].end());
      pc[k + 1] = static_cast<int>(pr.size());
    }
    symbolic(n, pc, pr, parent, col_count);
    if (l_row_.size() != nnz_l_) throw std::logic_error("SparseLdl::analyze: the split's renumbering changed L");
  } else {
    for (int k = 0; k < n; ++k) new_of[k] = k;
  }
  build_supernodes(parent, col_count, new_of, col_ptr, row_idx);
}

void SparseLdl::symbolic(int n, std::span<const int> col_ptr, std::span<const int> row_idx, std::vector<int>& parent,
                         std::vector<int>& col_count) {
  // elimination tree and row patterns in one sweep (ldl_symbolic): the
  // pattern of row k of L is the set of nodes reached from the rows of
  // A(0:k-1, k) walking up the tree until a node already marked for k.
  // Each path is pushed in front of the earlier ones, so descendants come
  // before ancestors (the topological order ldl_numeric builds on a stack).
  parent.assign(n, -1);
  col_count.assign(n, 0);
  std::vector<int> flag(n, -1), path(n), stack(n);
  r_ptr_.assign(n + 1, 0);
  std::vector<int> row_cols;  // column indices of the row patterns
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    int top = n;
    for (int p = col_ptr[k]; p < col_ptr[k + 1]; ++p) {
      int len = 0;
      for (int i = row_idx[p]; flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        flag[i] = k;
        path[len++] = i;
      }
      while (len > 0) stack[--top] = path[--len];
    }
    for (int t = top; t < n; ++t) ++col_count[stack[t]];
    row_cols.insert(row_cols.end(), stack.begin() + top, stack.end());
    if (row_cols.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      bad_pattern("L has more than INT_MAX nonzeros");
    r_ptr_[k + 1] = static_cast<int>(row_cols.size());
  }

  // column storage of L from the counts; filling it row by row leaves the
  // rows of each column ascending, and fixes where each L_kj lives
  l_col_ptr_.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) l_col_ptr_[j + 1] = l_col_ptr_[j] + col_count[j];
  l_row_.assign(row_cols.size(), 0);
  r_ent_.assign(row_cols.size(), RowEntry{0, 0});
  std::vector<int> next(l_col_ptr_.begin(), l_col_ptr_.end() - 1);
  for (int k = 0; k < n; ++k) {
    for (int t = r_ptr_[k]; t < r_ptr_[k + 1]; ++t) {
      const int j = row_cols[t];
      const int pos = next[j]++;
      l_row_[pos] = k;
      r_ent_[t] = RowEntry{j, pos};
    }
  }
}

bool SparseLdl::factorize(std::span<const double> values, ThreadTeam* team) {
  if (values.size() != n_values_)
    throw std::invalid_argument("SparseLdl::factorize: " + std::to_string(values.size()) +
                                " values for a pattern of " + std::to_string(n_values_));
  // into the layout: A's entries in their slots, zeros elsewhere
  std::fill(layout_scratch_.begin(), layout_scratch_.end(), 0.0);
  for (std::size_t p = 0; p < values.size(); ++p) layout_scratch_[layout_slot_[p]] = values[p];
  factorized_ = false;
  bad_pivot_ = -1;
  min_abs_pivot_ = 0.0;
  factorized_ = factorize_supernodal(layout_scratch_.data(), team);
  return factorized_;
}

bool SparseLdl::factorize_layout(std::vector<double>& layout_values, ThreadTeam* team) {
  if (layout_values.size() != sn_val_.size())
    throw std::invalid_argument("SparseLdl::factorize_layout: " + std::to_string(layout_values.size()) +
                                " values for a layout of " + std::to_string(sn_val_.size()));
  sn_val_.swap(layout_values);
  factorized_ = false;
  bad_pivot_ = -1;
  min_abs_pivot_ = 0.0;
  factorized_ = factorize_supernodal(sn_val_.data(), team);
  return factorized_;
}

double SparseLdl::pivot(int j) const {
  if (!factorized_) throw std::logic_error("SparseLdl::pivot: no successful factorize()");
  if (j < 0 || j >= n_) throw std::invalid_argument("SparseLdl::pivot: row " + std::to_string(j) + " of " + std::to_string(n_));
  // the new index of row j, then its place among the pivots (xi)
  int k = j;
  if (!order_.empty()) k = static_cast<int>(std::find(order_.begin(), order_.end(), j) - order_.begin());
  int g = 0;
  while (g + 1 < kRegions && k >= region_[g + 1]) ++g;
  return 1.0 / d_inv_[k + x_region_[g]];
}

void SparseLdl::solve(std::span<double> rhs_in_out, ThreadTeam* team) {
  if (!factorized_) throw std::logic_error("SparseLdl::solve: no successful factorize()");
  if (rhs_in_out.size() != static_cast<std::size_t>(n_))
    throw std::invalid_argument("SparseLdl::solve: right-hand side of size " +
                                std::to_string(rhs_in_out.size()) + ", matrix of size " +
                                std::to_string(n_));
  double* const xs[1] = {rhs_in_out.data()};
  solve_supernodal<1>(xs, team);
}

void SparseLdl::solve2(std::span<double> a_in_out, std::span<double> b_in_out, ThreadTeam* team) {
  if (!factorized_) throw std::logic_error("SparseLdl::solve2: no successful factorize()");
  if (a_in_out.size() != static_cast<std::size_t>(n_) || b_in_out.size() != static_cast<std::size_t>(n_))
    throw std::invalid_argument("SparseLdl::solve2: right-hand sides must have the matrix size " + std::to_string(n_));
  double* const xs[2] = {a_in_out.data(), b_in_out.data()};
  solve_supernodal<2>(xs, team);
}

}  // namespace motive::detail
