#include "kkt_structure.h"

#include "min_fill_order.h"
#include "sparse_ldl.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <algorithm>

namespace motive {

void KktStructure::build(int num_coords, int num_equations, const std::vector<std::pair<int, int>>& entries) {
  const int N = num_coords + num_equations;
  perm_.resize(N);
  if (N > 0) {
    std::vector<Eigen::Triplet<double>> pattern;
    pattern.reserve(2 * entries.size() + N);
    for (int i = 0; i < N; ++i) pattern.emplace_back(i, i, 1.0);
    for (auto [i, j] : entries) {
      pattern.emplace_back(i, j, 1.0);
      pattern.emplace_back(j, i, 1.0);
    }
    Eigen::SparseMatrix<double> graph(N, N);
    graph.setFromTriplets(pattern.begin(), pattern.end());
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;  // k-th eliminated
    amd(graph, order);
    for (int k = 0; k < N; ++k) perm_[order.indices()[k]] = k;
    // the minimum-fill order instead where it saves a good part of the
    // factorization's work; where the two are within kMinGain of each other
    // AMD's stays (the supernodal layout, not the count, decides at that
    // level, and the order of such models stays what it was)
    constexpr double kMinGain = 0.05;
    const std::vector<int> min_fill = detail::min_fill_order(N, entries);
    if (detail::count_elimination(N, entries, min_fill).multiply_adds <
        (1 - kMinGain) * detail::count_elimination(N, entries, perm_).multiply_adds)
      perm_ = min_fill;
  }

  build_pattern(entries);
  separate_groups(entries);
}

// AMD places a hub (a chassis, the hub of a star) where its degree happens
// to fall, often before the last links of some branch, which then sit above
// it in the elimination tree and make the factorization's serial top long.
// From the best cut of AMD's tree (SparseLdl::split_owner), every top row
// whose neighbours outside the top all lie in one group joins that group,
// until none can; the order becomes group 0, group 1, top, each in AMD's
// relative order.  No entry joins the two groups, so eliminating one never
// fills into the other: they become disjoint subtrees below the top (a
// vertex separator ordered last, as in nested dissection; George, SIAM J.
// Numer. Anal. 10(2), 1973).
void KktStructure::separate_groups(const std::vector<std::pair<int, int>>& entries) {
  const int N = size();
  std::vector<int> owner = detail::SparseLdl::split_owner(N, col_ptr_, row_idx_);
  if (owner.empty()) return;
  constexpr int kTop = detail::SparseLdl::kGroups;
  std::vector<std::vector<int>> next_to(N);
  for (auto [i, j] : entries) {
    const int pi = perm_[i], pj = perm_[j];
    if (pi == pj) continue;
    next_to[pi].push_back(pj);
    next_to[pj].push_back(pi);
  }
  for (bool moved = true; moved;) {
    moved = false;
    for (int k = 0; k < N; ++k) {
      if (owner[k] != kTop) continue;
      int group = -1;
      bool one_group = true;
      for (int q : next_to[k]) {
        if (owner[q] == kTop) continue;
        if (group >= 0 && owner[q] != group) one_group = false;
        group = owner[q];
      }
      if (group >= 0 && one_group) {
        owner[k] = group;
        moved = true;
      }
    }
  }
  std::vector<int> order(N);  // new position of each AMD position
  int next = 0;
  for (int g = 0; g <= kTop; ++g)
    for (int k = 0; k < N; ++k)
      if (owner[k] == g) order[k] = next++;
  for (int& p : perm_) p = order[p];
  build_pattern(entries);
}

void KktStructure::build_pattern(const std::vector<std::pair<int, int>>& entries) {
  const int N = size();
  std::vector<std::pair<int, int>> upper;  // (column, row) in elimination order, row <= column
  upper.reserve(entries.size() + N);
  for (int i = 0; i < N; ++i) upper.emplace_back(i, i);
  for (auto [i, j] : entries) {
    const int pi = perm_[i], pj = perm_[j];
    upper.emplace_back(std::max(pi, pj), std::min(pi, pj));
  }
  std::sort(upper.begin(), upper.end());
  upper.erase(std::unique(upper.begin(), upper.end()), upper.end());
  col_ptr_.assign(N + 1, 0);
  row_idx_.clear();
  row_idx_.reserve(upper.size());
  for (auto [c, r] : upper) {
    ++col_ptr_[c + 1];
    row_idx_.push_back(r);
  }
  for (int c = 0; c < N; ++c) col_ptr_[c + 1] += col_ptr_[c];
}

int KktStructure::slot(int i, int j) const {
  const int pi = perm_[i], pj = perm_[j];
  const int c = std::max(pi, pj), r = std::min(pi, pj);
  const auto first = row_idx_.begin() + col_ptr_[c], last = row_idx_.begin() + col_ptr_[c + 1];
  const auto it = std::lower_bound(first, last, r);
  return (it != last && *it == r) ? static_cast<int>(it - row_idx_.begin()) : -1;
}

int KktStructure::upper_slot(int i, int j) const {
  return perm_[i] <= perm_[j] ? slot(i, j) : -1;
}

}  // namespace motive
