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

// clear() (a live reset restores the soil into a store driven on): nothing
// stored afterwards, and a node stored again starts afresh at the
// undisturbed level, as in a new store, not with what it held before
TEST(ScmNodeStore, ClearForgetsEveryNode) {
  NodeStore store(0.25);
  for (int i = 0; i < 700; ++i) {  // some 90 tiles, two blocks
    SoilNode& n = store.store(i, 2 * i);
    n.plastic_sinkage = 0.01, n.level = 0.2, n.pressure = 1e4, n.in_contact = true;
  }
  ASSERT_EQ(store.num_stored(), 700u);
  store.clear();
  EXPECT_EQ(store.num_stored(), 0u);
  EXPECT_EQ(store.num_tiles(), 0u);
  for (int i = 0; i < 700; ++i) EXPECT_EQ(store.find(i, 2 * i), nullptr) << i;
  int seen = 0;
  store.for_each([&](int, int, const SoilNode&) { ++seen; });
  EXPECT_EQ(seen, 0);
  SoilNode& again = store.store(350, 700);
  EXPECT_EQ(again.level, 0.25);
  EXPECT_EQ(again.plastic_sinkage, 0.0);
  EXPECT_EQ(again.pressure, 0.0);
  EXPECT_FALSE(again.in_contact);
  EXPECT_EQ(store.num_stored(), 1u);
  EXPECT_EQ(store.find(349, 698), nullptr);  // its tile's other nodes unstored
}

}  // namespace
}  // namespace motive::plugins::scm
