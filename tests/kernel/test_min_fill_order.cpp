// The KKT matrix's second elimination order (kernel/src/min_fill_order.h):
// its fill and work counts against a dense elimination of the boolean
// pattern (the definition of fill: eliminating k joins every pair of its
// remaining neighbours), the order a permutation, zero fill on chordal
// graphs (intersection graphs of subtrees of a tree, Gavril, J. Comb. Theory
// B 16, 1974: they have a perfect elimination order, which the greedy
// choice of a zero-fill node finds), also with each vertex a block of
// several indices (a body's coordinates, a joint's rows); and SparseLdl's
// own count of L (nnz_L) in the order KktStructure picks.
#include "kkt_structure.h"
#include "min_fill_order.h"
#include "sparse_ldl.h"
#include "vehicle_kkt_patterns.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace motive::detail {
namespace {

using Pattern = std::vector<std::pair<int, int>>;

// nonzeros below the diagonal of L and multiply-adds, by eliminating the
// dense boolean matrix in the given order
EliminationCount dense_count(int n, const Pattern& entries, const std::vector<int>& position) {
  std::vector<std::vector<char>> a(n, std::vector<char>(n, 0));
  for (auto [i, j] : entries) {
    const int p = position[i], q = position[j];
    a[p][q] = a[q][p] = 1;
  }
  EliminationCount c;
  for (int k = 0; k < n; ++k) {
    std::vector<int> below;
    for (int i = k + 1; i < n; ++i)
      if (a[i][k]) below.push_back(i);
    c.nnz_l += static_cast<long long>(below.size());
    c.multiply_adds += 0.5 * static_cast<double>(below.size()) * static_cast<double>(below.size() + 1);
    for (int i : below)
      for (int j : below) a[i][j] = 1;
  }
  return c;
}

Pattern random_pattern(int n, int edges, std::mt19937& rng) {
  std::uniform_int_distribution<int> pick(0, n - 1);
  Pattern p;
  for (int e = 0; e < edges; ++e) p.emplace_back(pick(rng), pick(rng));
  return p;
}

std::vector<int> identity(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

bool is_permutation_of_0_to(int n, std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v == identity(n);
}

// distinct off-diagonal pairs of the pattern
long long edges_of(const Pattern& p) {
  std::set<std::pair<int, int>> e;
  for (auto [i, j] : p)
    if (i != j) e.emplace(std::min(i, j), std::max(i, j));
  return static_cast<long long>(e.size());
}

// vertices = random subtrees of a random tree of `nodes` nodes, adjacent
// when their subtrees share a node; vertex v is the indices
// [first[v], first[v] + size[v]), all joined among themselves
Pattern chordal_pattern(int vertices, int nodes, int max_block, std::mt19937& rng, int& n) {
  std::vector<std::vector<int>> tree(nodes);
  for (int k = 1; k < nodes; ++k) {
    const int parent = std::uniform_int_distribution<int>(0, k - 1)(rng);
    tree[k].push_back(parent);
    tree[parent].push_back(k);
  }
  std::vector<std::set<int>> subtree(vertices);
  for (auto& s : subtree) {
    int node = std::uniform_int_distribution<int>(0, nodes - 1)(rng);
    s.insert(node);
    const int grow = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int g = 0; g < grow; ++g) {
      // a neighbour of a node already in: the set stays connected
      const int from = *std::next(s.begin(), std::uniform_int_distribution<int>(0, static_cast<int>(s.size()) - 1)(rng));
      const auto& nb = tree[from];
      s.insert(nb[std::uniform_int_distribution<int>(0, static_cast<int>(nb.size()) - 1)(rng)]);
    }
  }
  std::vector<int> first(vertices), size(vertices);
  n = 0;
  for (int v = 0; v < vertices; ++v) {
    first[v] = n;
    size[v] = std::uniform_int_distribution<int>(1, max_block)(rng);
    n += size[v];
  }
  Pattern p;
  auto join = [&](int u, int v) {
    for (int i = 0; i < size[u]; ++i)
      for (int j = 0; j < size[v]; ++j) p.emplace_back(first[u] + i, first[v] + j);
  };
  for (int u = 0; u < vertices; ++u)
    for (int v = u; v < vertices; ++v) {
      bool meet = false;
      for (int node : subtree[u]) meet |= subtree[v].count(node) > 0;
      if (meet) join(u, v);
    }
  // shuffle the indices so that the natural order is no help
  std::vector<int> relabel = identity(n);
  std::shuffle(relabel.begin(), relabel.end(), rng);
  for (auto& [i, j] : p) i = relabel[i], j = relabel[j];
  return p;
}

TEST(MinFillOrder, CountsMatchADenseEliminationOfThePattern) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 10 + trial;
    const Pattern p = random_pattern(n, 2 * n, rng);
    std::vector<int> order = identity(n);
    std::shuffle(order.begin(), order.end(), rng);
    for (const std::vector<int>& position : {order, min_fill_order(n, p)}) {
      ASSERT_TRUE(is_permutation_of_0_to(n, position));
      const EliminationCount got = count_elimination(n, p, position), want = dense_count(n, p, position);
      EXPECT_EQ(got.nnz_l, want.nnz_l) << "trial " << trial;
      EXPECT_DOUBLE_EQ(got.multiply_adds, want.multiply_adds) << "trial " << trial;
    }
  }
}

TEST(MinFillOrder, FindsAPerfectEliminationOrderOfChordalGraphs) {
  std::mt19937 rng(16);
  for (int trial = 0; trial < 30; ++trial) {
    int n = 0;
    const int max_block = trial % 2 ? 6 : 1;  // single indices, then blocks
    const Pattern p = chordal_pattern(20 + trial, 8 + trial / 2, max_block, rng, n);
    const std::vector<int> position = min_fill_order(n, p);
    ASSERT_TRUE(is_permutation_of_0_to(n, position));
    // no fill: L has exactly the pattern's entries below the diagonal
    EXPECT_EQ(dense_count(n, p, position).nnz_l, edges_of(p)) << "trial " << trial << ", n = " << n;
  }
}

TEST(MinFillOrder, TheKktOrderIsAtMostAmdsWorkAndSparseLdlCountsItsL) {
  // a chassis with two wheeled axles (vehicle_kkt_patterns.h), and a hub
  // with chains of links: KktStructure keeps the order of least work
  test::KktModel chains(5);
  const int hub = chains.body();
  for (int c = 0; c < 4; ++c) {
    int prev = hub;
    for (int k = 0; k < 8; ++k) {
      const int link = chains.body();
      chains.joint(5, prev, 6, link, 6);
      chains.force(prev, 6, link, 6);
      prev = link;
    }
  }
  for (const test::KktModel::Assembled& a : {test::wheeled_kkt(2, 3), chains.assemble()}) {
    Pattern entries;
    for (int k = 0; k < a.n; ++k)  // the pattern (already in an order: taken as natural)
      for (int q = a.col_ptr[k]; q < a.col_ptr[k + 1]; ++q) entries.emplace_back(a.row[q], k);
    KktStructure kkt;
    kkt.build(a.n, 0, entries);
    std::vector<int> position(a.n);
    for (int i = 0; i < a.n; ++i) position[i] = kkt.permuted(i);
    const EliminationCount chosen = count_elimination(a.n, entries, position);
    const std::vector<int> mf = min_fill_order(a.n, entries);
    EXPECT_LE(chosen.multiply_adds, count_elimination(a.n, entries, mf).multiply_adds / 0.95);
    SparseLdl ldl;
    ldl.analyze(kkt.size(), kkt.col_ptr(), kkt.row_idx());
    EXPECT_EQ(static_cast<long long>(ldl.nnz_L()), dense_count(a.n, entries, position).nnz_l);
  }
}

}  // namespace
}  // namespace motive::detail
