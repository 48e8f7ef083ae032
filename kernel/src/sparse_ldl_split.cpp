// The subtree split of SparseLdl (see sparse_ldl.h): planning and the
// concurrent numeric passes.
//
// Work model: computing L_kj walks column j of L above row k, so the cost of
// row k is charged to the columns of its pattern, and a column's cost goes
// to the group that owns the column.  A top row k thus splits into one share
// per group (the sparse triangular solve over that group's columns of the
// pattern of row k, which reads only the group's columns of L and A) and the
// top share.  The groups' shares meet as partial sums, added in a fixed
// order: group 0, group 1, then the top's own terms.
#include "sparse_ldl.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::detail {

namespace {

// Below this much estimated work (multiply-adds of the factorization) the
// split does not pay on the 2-vCPU machine: what the groups hand over (the
// top rows' partial sums, the matrix written by the assembling thread)
// crosses cores at ~0.25 us a cache line, and a fork-join costs ~1 us.  The
// HMMWV's KKT matrix (254 rows, ~20 000) factorized in 15.3 us alone and
// 14.0 us split on two threads; a hub with four 20-body chains (886 rows,
// 43 000-53 000) in 39 and 25 us, 60-body chains in 116 and 61 us.  Above the
// threshold the split must also cut the longest path to this fraction.
constexpr double kMinSplitWork = 40000;
constexpr double kMaxWorkFraction = 0.8;

// f(g) for each group, on the team when there is one.
template <class F>
void each_group(ThreadTeam* team, F&& f) {
  if (team) {
    team->run(SparseLdl::kGroups, f);
  } else {
    for (int g = 0; g < SparseLdl::kGroups; ++g) f(g);
  }
}

}  // namespace

bool SparseLdl::plan_split(const std::vector<int>& parent) {
  const int n = n_;
  std::vector<double> column_work(n, 1.0), subtree_work(n, 0.0);
  for (int k = 0; k < n; ++k)
    for (int t = r_ptr_[k]; t < r_ptr_[k + 1]; ++t)
      column_work[r_ent_[t].col] += r_ent_[t].pos - l_col_ptr_[r_ent_[t].col] + 1;
  double total = 0;
  for (int k = 0; k < n; ++k) {
    total += column_work[k];
    subtree_work[k] += column_work[k];
    if (parent[k] >= 0) subtree_work[parent[k]] += subtree_work[k];
  }
  if (total < kMinSplitWork) return false;

  std::vector<std::vector<int>> children(n);
  std::vector<int> candidates;
  for (int k = 0; k < n; ++k) (parent[k] >= 0 ? children[parent[k]] : candidates).push_back(k);

  // Longest-processing-time packing of the candidate subtrees into the
  // groups; the cost of a cut is the top's work plus the heaviest group's.
  std::vector<int> order;
  std::vector<int> bin_of(n, -1);
  auto pack = [&](double& heaviest) {
    order = candidates;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return subtree_work[a] != subtree_work[b] ? subtree_work[a] > subtree_work[b] : a < b;
    });
    double bins[kGroups] = {};
    for (int c : order) {
      const int g = bins[1] < bins[0] ? 1 : 0;
      bins[g] += subtree_work[c];
      bin_of[c] = g;
    }
    heaviest = std::max(bins[0], bins[1]);
  };
  // Cut the heaviest subtree (its root goes to the top) while that can still
  // pay; keep the best cut seen.
  double top_work = 0, best = std::numeric_limits<double>::infinity();
  int best_cuts = 0;
  std::vector<char> in_top(n, 0);
  std::vector<int> cut_roots;
  for (int cuts = 0;; ++cuts) {
    double heaviest = 0;
    pack(heaviest);
    if (top_work + heaviest < best) {
      best = top_work + heaviest;
      best_cuts = cuts;
    }
    if (top_work >= best || candidates.empty()) break;
    auto it = std::max_element(candidates.begin(), candidates.end(), [&](int a, int b) {
      return subtree_work[a] != subtree_work[b] ? subtree_work[a] < subtree_work[b] : a > b;
    });
    const int root = *it;
    candidates.erase(it);
    cut_roots.push_back(root);
    top_work += column_work[root];
    candidates.insert(candidates.end(), children[root].begin(), children[root].end());
  }

  // replay the best cut
  candidates.clear();
  for (int k = 0; k < n; ++k)
    if (parent[k] < 0) candidates.push_back(k);
  for (int c = 0; c < best_cuts; ++c) {
    const int root = cut_roots[c];
    candidates.erase(std::find(candidates.begin(), candidates.end(), root));
    in_top[root] = 1;
    candidates.insert(candidates.end(), children[root].begin(), children[root].end());
  }
  double heaviest = 0;
  pack(heaviest);
  // owner of each row: kGroups for the top; a parent's index exceeds its child's
  std::vector<int> owner(n, kGroups);
  std::vector<char> is_candidate(n, 0);
  for (int c : candidates) is_candidate[c] = 1;
  for (int k = n - 1; k >= 0; --k) {
    if (in_top[k]) continue;
    owner[k] = is_candidate[k] ? bin_of[k] : owner[parent[k]];
  }

  Split& s = split_;
  s.owner = owner;
  if (best > kMaxWorkFraction * total) return false;
  s.work_fraction = best / total;
  for (int k = 0; k < n; ++k) (owner[k] < kGroups ? s.rows[owner[k]] : s.top).push_back(k);
  return true;
}

std::vector<int> SparseLdl::split_owner(int n, std::span<const int> col_ptr, std::span<const int> row_idx) {
  SparseLdl probe;
  probe.analyze(n, col_ptr, row_idx);
  return probe.split_.owner;
}

void SparseLdl::build_split() {
  Split& s = split_;
  const int n = n_;
  // physical order: group 0, a gap, group 1, a gap, the top, each ascending
  // (a topological order of the elimination tree: a group's rows need only
  // their own group, the top needs everything before it)
  s.phys.assign(n, 0);
  std::vector<int> logical;  // real row at each physical index, -1 in a gap
  for (const auto* list : {&s.rows[0], &s.rows[1], &s.top}) {
    if (list != &s.rows[0]) logical.insert(logical.end(), kPadRows, -1);
    if (list == &s.top) s.top_phys = static_cast<int>(logical.size());
    for (int k : *list) {
      s.phys[k] = static_cast<int>(logical.size());
      logical.push_back(k);
    }
  }
  const int n_phys = static_cast<int>(logical.size());

  // L's column storage in physical column order, a gap of kPadL slots
  // after each group's columns; each column's rows are filled in the order
  // rows are computed (its group's rows, then top rows), which is ascending
  // in physical index too
  std::vector<int> count(n);
  for (int k = 0; k < n; ++k) count[k] = l_col_ptr_[k + 1] - l_col_ptr_[k];
  std::vector<int> lp(n_phys + 1, 0);
  for (int ph = 0; ph < n_phys; ++ph) {
    const bool gap_start = logical[ph] < 0 && (ph == 0 || logical[ph - 1] >= 0);
    lp[ph + 1] = lp[ph] + (logical[ph] >= 0 ? count[logical[ph]] : gap_start ? kPadL : 0);
  }
  std::vector<int> li(lp[n_phys], 0), next(lp.begin(), lp.end() - 1);
  for (const auto* list : {&s.rows[0], &s.rows[1], &s.top})
    for (int k : *list)
      for (int t = r_ptr_[k]; t < r_ptr_[k + 1]; ++t) {
        const int j = s.phys[r_ent_[t].col];
        const int pos = next[j]++;
        li[pos] = s.phys[k];
        r_ent_[t] = RowEntry{j, pos};
      }
  for (int& r : a_row_) r = s.phys[r];
  l_col_ptr_.swap(lp);
  l_row_.swap(li);
  d_inv_.clear();
  auto padded = [](std::vector<double>& mem, std::size_t size) {
    mem.assign(size + 2 * kPadRows, 0.0);
    return mem.data() + kPadRows;
  };
  s.lx = padded(s.l_mem, l_row_.size());
  s.d_inv = padded(s.d_mem, static_cast<std::size_t>(n_phys));
  for (int r = 0; r < 2; ++r) s.x[r] = padded(s.x_mem[r], static_cast<std::size_t>(n_phys));
  // where each column's rows reach the top (rows ascend, the top is last)
  s.col_top.assign(n_phys, 0);
  for (int j = 0; j < n_phys; ++j) {
    int p = l_col_ptr_[j];
    while (p < l_col_ptr_[j + 1] && l_row_[p] < s.top_phys) ++p;
    s.col_top[j] = p;
  }

  std::vector<int> owner_phys(n_phys, kGroups);
  for (int k = 0; k < n; ++k) owner_phys[s.phys[k]] = s.owner[k];
  const int top_count = static_cast<int>(s.top.size());
  for (int g = 0; g < kGroups; ++g) {
    s.group_ptr[g].assign(1, 0);
    s.a_ptr[g].assign(1, 0);
  }
  s.a_ptr[kGroups].assign(1, 0);
  s.top_ptr.assign(1, 0);
  for (int q = 0; q < top_count; ++q) {
    const int k = s.top[q];
    for (int t = r_ptr_[k]; t < r_ptr_[k + 1]; ++t) {
      const int o = owner_phys[r_ent_[t].col];
      (o < kGroups ? s.group_ent[o] : s.top_ent).push_back(r_ent_[t]);
    }
    for (int p = a_col_ptr_[k]; p < a_col_ptr_[k + 1]; ++p) s.a_pos[owner_phys[a_row_[p]]].push_back(p);
    for (int g = 0; g < kGroups; ++g) {
      s.group_ptr[g].push_back(static_cast<int>(s.group_ent[g].size()));
      s.a_ptr[g].push_back(static_cast<int>(s.a_pos[g].size()));
    }
    s.a_ptr[kGroups].push_back(static_cast<int>(s.a_pos[kGroups].size()));
    s.top_ptr.push_back(static_cast<int>(s.top_ent.size()));
  }
  for (auto& gr : s.group) {
    const std::size_t top_slots = s.top_ent.size(), tc = static_cast<std::size_t>(top_count);
    gr.y = padded(gr.mem, static_cast<std::size_t>(n_phys) + top_slots + 3 * tc);
    gr.contrib = gr.y + n_phys;
    gr.d_part = gr.contrib + top_slots;
    gr.f_part = gr.d_part + tc;
  }
  s.on = true;
}

// Group g's rows, as in the serial pass, then its share of every top row.
// Indices of y, D, L's rows and columns are physical (build_split).
void SparseLdl::factorize_group(int g, std::span<const double> values) {
  Split& s = split_;
  Split::Group& gr = s.group[g];
  double* const y = gr.y;
  const int* const lp = l_col_ptr_.data();
  const int* const li = l_row_.data();
  double* const lx = s.lx;
  double* const d_inv = s.d_inv;
  gr.bad = -1;
  double min_abs = std::numeric_limits<double>::infinity();
  for (const int k : s.rows[g]) {
    const int pk = s.phys[k];
    for (int p = a_col_ptr_[k]; p < a_col_ptr_[k + 1]; ++p) y[a_row_[p]] = values[p];
    const double a_kk = y[pk];
    y[pk] = 0.0;
    const double dk = eliminate(r_ent_.data() + r_ptr_[k], r_ent_.data() + r_ptr_[k + 1], a_kk, y, lp, li, lx, d_inv);
    if (dk == 0.0 || !std::isfinite(dk)) {
      gr.bad = k;
      return;
    }
    d_inv[pk] = 1.0 / dk;
    min_abs = std::min(min_abs, std::abs(dk));
  }
  gr.min_abs = min_abs;
  const int top_count = static_cast<int>(s.top.size());
  for (int q = 0; q < top_count; ++q) {
    for (int a = s.a_ptr[g][q]; a < s.a_ptr[g][q + 1]; ++a) {
      const int p = s.a_pos[g][a];
      y[a_row_[p]] = values[p];
    }
    // (the rows of a group's column above a top row: the group's and earlier top rows)
    const RowEntry* const entries = s.group_ent[g].data();
    gr.d_part[q] = eliminate(entries + s.group_ptr[g][q], entries + s.group_ptr[g][q + 1], 0.0, y, lp, li, lx, d_inv);
    // what reached the top columns of this row is the group's partial sum
    for (int t = s.top_ptr[q]; t < s.top_ptr[q + 1]; ++t) {
      const int i = s.top_ent[t].col;
      gr.contrib[t] = y[i];
      y[i] = 0.0;
    }
  }
}

bool SparseLdl::factorize_split(std::span<const double> values, ThreadTeam* team) {
  Split& s = split_;
  each_group(team, [&](int g) { factorize_group(g, values); });
  int bad = -1;
  for (int g = 0; g < kGroups; ++g)
    if (s.group[g].bad >= 0 && (bad < 0 || s.group[g].bad < bad)) bad = s.group[g].bad;
  if (bad >= 0) {
    bad_pivot_ = bad;
    return false;
  }
  const Split::Group &g0 = s.group[0], &g1 = s.group[1];
  double min_abs = std::min(g0.min_abs, g1.min_abs);
  double* const y = g0.y;  // all zero again after the groups
  const int* const lp = l_col_ptr_.data();
  const int* const li = l_row_.data();
  double* const lx = s.lx;
  double* const d_inv = s.d_inv;
  const int top_count = static_cast<int>(s.top.size());
  for (int q = 0; q < top_count; ++q) {
    const int k = s.top[q], pk = s.phys[k];
    for (int a = s.a_ptr[kGroups][q]; a < s.a_ptr[kGroups][q + 1]; ++a) {
      const int p = s.a_pos[kGroups][a];
      y[a_row_[p]] = values[p];
    }
    const double a_kk = y[pk] + g0.d_part[q] + g1.d_part[q];
    y[pk] = 0.0;
    for (int t = s.top_ptr[q]; t < s.top_ptr[q + 1]; ++t) y[s.top_ent[t].col] += g0.contrib[t] + g1.contrib[t];
    const RowEntry* const entries = s.top_ent.data();
    const double dk = eliminate(entries + s.top_ptr[q], entries + s.top_ptr[q + 1], a_kk, y, lp, li, lx, d_inv);
    if (dk == 0.0 || !std::isfinite(dk)) {
      bad_pivot_ = k;  // y is clean: every entry of the row was consumed
      return false;
    }
    d_inv[pk] = 1.0 / dk;
    min_abs = std::min(min_abs, std::abs(dk));
  }
  min_abs_pivot_ = min_abs;
  return true;
}

// L D L^T x = b for R right-hand sides, by columns of L.  Forward: a group's
// column updates its own rows and, through the group's own accumulators,
// the top rows; the top adds both groups' sums, then runs its columns.
// Backward: the top's columns first, then each group's (reading the top).
template <int R>
void SparseLdl::solve_split(double* const (&x)[R], ThreadTeam* team) {
  Split& s = split_;
  const int* const lp = l_col_ptr_.data();
  const int* const li = l_row_.data();
  const double* const lx = s.lx;
  const double* const d_inv = s.d_inv;
  const int top_count = static_cast<int>(s.top.size()), top0 = s.top_phys;
  double* xs[R];
  for (int r = 0; r < R; ++r) xs[r] = s.x[r];
  auto forward_group = [&](int g) {
    double* const acc = s.group[g].f_part;
    std::fill(acc, acc + R * top_count, 0.0);
    for (const int k : s.rows[g])
      for (int r = 0; r < R; ++r) xs[r][s.phys[k]] = x[r][k];
    for (const int k : s.rows[g]) {
      const int pk = s.phys[k];
      for (int r = 0; r < R; ++r) {
        // the columns before k have all been applied: x_k is final
        const double xk = xs[r][pk];
        for (int p = lp[pk]; p < s.col_top[pk]; ++p) xs[r][li[p]] -= lx[p] * xk;
        for (int p = s.col_top[pk]; p < lp[pk + 1]; ++p) acc[r * top_count + li[p] - top0] -= lx[p] * xk;
        xs[r][pk] = xk * d_inv[pk];
      }
    }
  };
  // L^T x = z over `rows`, last first; each result also back to the caller
  auto backward = [&](const std::vector<int>& rows) {
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
      const int k = *it, pj = s.phys[k];
      for (int r = 0; r < R; ++r) {
        double v = xs[r][pj];
        for (int p = lp[pj]; p < lp[pj + 1]; ++p) v -= lx[p] * xs[r][li[p]];
        xs[r][pj] = v;
        x[r][k] = v;
      }
    }
  };
  each_group(team, forward_group);
  for (int q = 0; q < top_count; ++q) {
    const int k = s.top[q], pk = s.phys[k];
    for (int r = 0; r < R; ++r) xs[r][pk] = x[r][k] + s.group[0].f_part[r * top_count + q] + s.group[1].f_part[r * top_count + q];
  }
  for (int q = 0; q < top_count; ++q) {
    const int pk = s.phys[s.top[q]];
    for (int r = 0; r < R; ++r) {
      const double xk = xs[r][pk];
      for (int p = lp[pk]; p < lp[pk + 1]; ++p) xs[r][li[p]] -= lx[p] * xk;
      xs[r][pk] = xk * d_inv[pk];
    }
  }
  backward(s.top);
  each_group(team, [&](int g) { backward(s.rows[g]); });
}

template void SparseLdl::solve_split<1>(double* const (&)[1], ThreadTeam*);
template void SparseLdl::solve_split<2>(double* const (&)[2], ThreadTeam*);

}  // namespace motive::detail
