#include "node_store.h"

#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

namespace motive::plugins::scm {

// calloc creates the tiles (C++20 implicit object creation: a Tile is an
// aggregate of implicit-lifetime types), and their zero bytes are the
// untouched nodes' state.
static_assert(std::is_trivially_destructible_v<NodeStore::Tile>);

NodeStore::~NodeStore() {
  for (Tile* b : blocks_) std::free(b);
}

NodeStore::NodeStore(NodeStore&& o) noexcept
    : level_(o.level_),
      index_(std::move(o.index_)),
      blocks_(std::exchange(o.blocks_, {})),
      made_(std::exchange(o.made_, 0)),
      coords_(std::move(o.coords_)),
      stored_(std::exchange(o.stored_, 0)) {}

NodeStore::Tile* NodeStore::find_tile(int ti, int tj) const noexcept {
  const auto it = index_.find(key(ti, tj));
  return it == index_.end() ? nullptr : it->second;
}

NodeStore::Tile& NodeStore::tile(int ti, int tj) {
  if (Tile* t = find_tile(ti, tj)) return *t;
  if (made_ == blocks_.size() * kBlockTiles) {
    blocks_.reserve(blocks_.size() + 1);
    void* block = std::calloc(kBlockTiles, sizeof(Tile));
    if (!block) throw std::bad_alloc();
    blocks_.push_back(static_cast<Tile*>(block));
  }
  Tile& t = blocks_[made_ / kBlockTiles][made_ % kBlockTiles];
  coords_.emplace_back(ti, tj);
  try {
    index_.emplace(key(ti, tj), &t);
  } catch (...) {
    coords_.pop_back();
    throw;
  }
  ++made_;
  return t;
}

const SoilNode* NodeStore::find(int i, int j) const noexcept {
  Tile* t = find_tile(tile_of(i), tile_of(j));
  if (!t) return nullptr;
  const SoilNode& n = in_tile(*t, i, j);
  return n.stored ? &n : nullptr;
}

SoilNode& NodeStore::store(int i, int j) {
  SoilNode& n = in_tile(tile(tile_of(i), tile_of(j)), i, j);
  if (!n.stored) n.stored = true, n.level = level_, ++stored_;
  return n;
}

}  // namespace motive::plugins::scm
