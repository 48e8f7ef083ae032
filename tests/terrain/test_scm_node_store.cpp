// The SCM soil's tiled node store (plugins/terrain/scm/node_store.h) against
// a plain std::map of the nodes stored: find() and for_each() see exactly the
// stored nodes with their grid indices, untouched nodes of a made tile stay
// out, new nodes start at the undisturbed level, and node addresses survive
// the making of many more tiles (several blocks).
#include "node_store.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

namespace motive::plugins::scm {
namespace {

TEST(ScmNodeStore, HoldsExactlyTheStoredNodesAndKeepsTheirAddresses) {
  NodeStore store(1.5);
  std::map<std::pair<int, int>, double> expected;  // (i, j) -> plastic sinkage
  std::vector<std::pair<SoilNode*, double>> kept;
  // a diagonal band over 3000 x 3000 nodes: about 2300 tiles, 36 blocks of 64
  for (int k = 0; k < 3000; ++k)
    for (int d = 0; d < 5; ++d) {
      const int i = k, j = k + 3 * d;
      SoilNode& n = store.store(i, j);
      EXPECT_EQ(n.level, 1.5);
      EXPECT_EQ(n.plastic_sinkage, 0.0);
      n.plastic_sinkage = 1e-3 * (i + 7 * j);
      expected[{i, j}] = n.plastic_sinkage;
      if (k % 97 == 0) kept.emplace_back(&n, n.plastic_sinkage);
    }
  EXPECT_EQ(store.num_stored(), expected.size());
  EXPECT_GT(store.num_tiles(), 2 * NodeStore::kBlockTiles);
  // storing a node twice counts it once
  store.store(0, 0);
  EXPECT_EQ(store.num_stored(), expected.size());
  std::map<std::pair<int, int>, double> seen;
  store.for_each([&](int i, int j, const SoilNode& n) { seen[{i, j}] = n.plastic_sinkage; });
  EXPECT_EQ(seen, expected);
  for (const auto& [ij, z] : expected) {
    const SoilNode* n = store.find(ij.first, ij.second);
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(n->plastic_sinkage, z);
  }
  // the tile of (1, 0) is made, the node is not stored: not found
  ASSERT_NE(store.find_tile(0, 0), nullptr);
  EXPECT_EQ(store.find(1, 0), nullptr);
  EXPECT_EQ(store.find(5000, 5000), nullptr);
  for (const auto& [n, z] : kept) EXPECT_EQ(n->plastic_sinkage, z);
  // a moved store keeps its nodes
  NodeStore moved(std::move(store));
  EXPECT_EQ(moved.num_stored(), expected.size());
  EXPECT_EQ(moved.find(2999, 2999 + 12)->plastic_sinkage, expected.at({2999, 2999 + 12}));
}

}  // namespace
}  // namespace motive::plugins::scm
