// The subtree split of SparseLdl (see sparse_ldl.h): its planning (the
// concurrent passes are in sparse_ldl_supernodal.cpp).
//
// Work model: computing L_kj walks column j of L above row k (the
// up-looking view of the same elimination), so the cost of row k is charged
// to the columns of its pattern, and a column's cost goes to the group that
// owns the column: a group's columns' updates of the top rows are the
// group's work (sparse_ldl_supernodal.cpp computes them in the group's pass).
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

}  // namespace motive::detail
