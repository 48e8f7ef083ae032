#include "node_store.h"

#include <cstring>

#include <sys/mman.h>

#include <new>
#include <type_traits>
#include <utility>

namespace motive::plugins::scm {

// Blocks of tiles are anonymous mappings: their pages read as zero, the
// untouched nodes' state, and cost nothing until first touched (calloc
// cleared them with memset, page by page, on the thread making the tile).
// The tiles are objects of an implicit-lifetime type (an aggregate), which
// mapping the memory creates (C++20 [intro.object]).
static_assert(std::is_trivially_destructible_v<NodeStore::Tile>);
constexpr std::size_t kBlockBytes = NodeStore::kBlockTiles * sizeof(NodeStore::Tile);

NodeStore::~NodeStore() {
  for (Tile* b : blocks_) ::munmap(b, kBlockBytes);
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
    void* block = ::mmap(nullptr, kBlockBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (block == MAP_FAILED) throw std::bad_alloc();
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

void NodeStore::clear() noexcept {
  // made tiles back to the zeros of fresh mapped memory (an unstored node)
  for (std::size_t k = 0; k < made_; ++k) std::memset(&blocks_[k / kBlockTiles][k % kBlockTiles], 0, sizeof(Tile));
  index_.clear();
  coords_.clear();
  made_ = 0;
  stored_ = 0;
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
