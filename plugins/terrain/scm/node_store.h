// Sparse storage of the SCM soil's nodes (scm_soil.h) in tiles of 8 x 8
// nodes, contiguous in memory, found by a hash map keyed by tile index.
//
// Why tiles: a node-keyed hash map costs a lookup (hash, bucket, a cache
// miss on the map's own node) for every node a body passes over, every
// step, and new nodes must be inserted one at a time on one thread.  With
// tiles, the soil looks a body's tiles up once a step (and reuses them from
// the last step: a wheel moves a node or two), new tiles are rare (a wheel
// enters a new tile every few steps) and are made before the parallel work
// starts, so the threads only read the map and each writes its own nodes.
// 8 x 8 rather than larger tiles: at 1 cm a wheel's rut is about 25 nodes
// wide, and the tiles along its edges hold nodes never touched.
//
// A node is "stored" from the first step a body touches it (or bulldozing
// heaps soil on it): the untouched nodes of a tile are the undisturbed
// surface, all zero (their level is not read before they are stored, when
// it is set), and are left out of find(), for_each() and num_stored().
// Tiles come in blocks of anonymous memory (mmap), so that making one
// writes nothing: the pages are zero until the first node is stored, on the
// thread of the body that stores it, rather than in the serial part of an
// update (a page's first touch costs a microsecond or more on a VM).  Tiles never move
// once made, so pointers to nodes stay valid.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace motive::plugins::scm {

// State of one node (all zero bytes: the undisturbed, untouched state).
struct SoilNode {
  double plastic_sinkage = 0;     // m, permanent sinkage z_p (< 0 where bulldozing heaped soil)
  double level = 0;               // m, surface height (the body's underside while in contact)
  double shear_displacement = 0;  // m, Janosi j, reset when contact ends
  double pressure = 0;            // Pa, last normal pressure
  float shear = 0;                // Pa, last shear stress magnitude (kept for inspection only)
  float peak_pressure = 0;        // Pa, the largest normal pressure of the run (kept after contact)
  std::uint32_t update = 0;       // the grid's update that last found it in contact (internal)
  bool in_contact = false;
  bool stored = false;            // touched by a body (or raised by bulldozing) at least once
};
// 48 bytes: a tile of 64 nodes is 3 kB (the memory per node, bench_scm_memory)
static_assert(sizeof(SoilNode) == 48);

class NodeStore {
 public:
  static constexpr int kTileBits = 3;
  static constexpr int kTileSide = 1 << kTileBits;  // nodes along a tile's side
  static constexpr std::size_t kBlockTiles = 64;    // tiles a block of memory: 64 x 3 kB = 48 pages
  // Tile (ti, tj) holds the nodes i >> kTileBits = ti, j >> kTileBits = tj.
  struct Tile {
    std::array<SoilNode, kTileSide * kTileSide> nodes;  // node (i, j) at (j mod 8) * 8 + i mod 8
  };

  // Stored nodes start at `level` (the undisturbed surface), m.
  explicit NodeStore(double level) : level_(level) {}
  ~NodeStore();
  NodeStore(NodeStore&&) noexcept;
  NodeStore(const NodeStore&) = delete;
  NodeStore& operator=(const NodeStore&) = delete;
  NodeStore& operator=(NodeStore&&) = delete;

  static int tile_of(int i) noexcept { return i >> kTileBits; }
  static SoilNode& in_tile(Tile& t, int i, int j) noexcept {
    return t.nodes[static_cast<std::size_t>(((j & (kTileSide - 1)) << kTileBits) | (i & (kTileSide - 1)))];
  }
  // The tile, or nullptr when not made.  May be called from several threads
  // at once while no thread makes tiles.
  Tile* find_tile(int ti, int tj) const noexcept;
  // The tile, made if it was not (one thread only).
  Tile& tile(int ti, int tj);

  // The stored node, or nullptr when never touched.
  const SoilNode* find(int i, int j) const noexcept;
  // The node, made stored (counted, at the undisturbed level) if it was not
  // (one thread only).
  SoilNode& store(int i, int j);
  // Counts nodes the caller marked stored itself (SoilNode::stored).
  void add_stored(std::size_t n) noexcept { stored_ += n; }
  std::size_t num_stored() const noexcept { return stored_; }
  // Forgets every node and tile (the memory stays mapped, reused in order):
  // the store as constructed.  Tile pointers held elsewhere are then stale.
  void clear() noexcept;
  std::size_t num_tiles() const noexcept { return made_; }

  // f(i, j, node) for every stored node, tile by tile in the order made.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t k = 0; k < made_; ++k) {
      const Tile& t = blocks_[k / kBlockTiles][k % kBlockTiles];
      const auto [ti, tj] = coords_[k];
      for (int a = 0; a < kTileSide * kTileSide; ++a) {
        const SoilNode& n = t.nodes[static_cast<std::size_t>(a)];
        if (n.stored) f((ti << kTileBits) + (a & (kTileSide - 1)), (tj << kTileBits) + (a >> kTileBits), n);
      }
    }
  }

 private:
  static std::uint64_t key(int ti, int tj) noexcept {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ti)) << 32) | static_cast<std::uint32_t>(tj);
  }
  double level_ = 0;
  std::unordered_map<std::uint64_t, Tile*> index_;
  std::vector<Tile*> blocks_;  // mapped, kBlockTiles each
  std::size_t made_ = 0;       // tiles in use, in the order made
  std::vector<std::pair<int, int>> coords_;  // per tile made: (ti, tj) (apart: making a tile writes none of it)
  std::size_t stored_ = 0;
};

}  // namespace motive::plugins::scm
