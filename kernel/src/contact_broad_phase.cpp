// The contact broad phase with its neighbour list (contact_broad_phase.h).
#include "contact_broad_phase.h"

#include <algorithm>
#include <cmath>

namespace motive::detail {

void ContactBroadPhase::build(std::vector<double> bounds, std::vector<char> surface, std::vector<Pair> pairs,
                              double margin) {
  bounds_ = std::move(bounds);
  surface_ = std::move(surface);
  margin_ = margin;
  pairs_.clear();
  std::vector<char> used(bounds_.size(), 0);
  for (const Pair& p : pairs) {
    const double ra = bounds_[p.shape_A], rc = bounds_[p.shape_C];
    // the same reach as the exhaustive loop's (ContactStage before the list)
    pairs_.push_back({p.shape_A, p.shape_C, (ra + rc) * (ra + rc), (ra + rc + margin) * (ra + rc + margin),
                      surface_[p.shape_A] || surface_[p.shape_C]});
    used[p.shape_A] = used[p.shape_C] = 1;
  }
  shapes_.clear();
  surfaces_.clear();
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) continue;
    shapes_.push_back(static_cast<int>(i));
    if (surface_[i]) surfaces_.push_back(static_cast<int>(i));
  }
  anchors_.assign(bounds_.size(), Vec3::Zero());
  axes_.assign(bounds_.size(), Mat3::Identity());
  near_.clear();
  near_.reserve(pairs_.size());
  valid_ = false;
  rebuilds_ = 0;
}

bool ContactBroadPhase::overlap(std::span<const PlacedShape> placed, int pair) const {
  const PairBound& b = pairs_[pair];
  if (b.surface) return bounds_overlap(placed[b.shape_A], bounds_[b.shape_A], placed[b.shape_C], bounds_[b.shape_C]);
  return (placed[b.shape_A].p_WS - placed[b.shape_C].p_WS).squaredNorm() < b.reach_squared;
}

bool ContactBroadPhase::moved(std::span<const PlacedShape> placed) const {
  const double limit = kRebuildFraction * margin_;
  const double limit_squared = limit * limit;
  for (int i : shapes_)
    // (not <=: a non-finite placement rebuilds, and its test then fails as
    // the exhaustive one does)
    if (!((placed[i].p_WS - anchors_[i]).squaredNorm() < limit_squared)) return true;
  // a turned plane moves its far parts by more than its origin
  for (int i : surfaces_)
    if (placed[i].R_WS != axes_[i]) return true;
  return false;
}

void ContactBroadPhase::rebuild(std::span<const PlacedShape> placed) {
  ++rebuilds_;
  near_.clear();
  for (int i : shapes_) anchors_[i] = placed[i].p_WS;
  for (int i : surfaces_) axes_[i] = placed[i].R_WS;
  for (int k = 0; k < static_cast<int>(pairs_.size()); ++k) {
    const PairBound& b = pairs_[k];
    bool near;
    if (b.surface) {
      // the plane's test (bounds_overlap) with the other shape's bound
      // grown by the margin
      const bool c_surface = surface_[b.shape_C] != 0;
      const int plane = c_surface ? b.shape_C : b.shape_A, other = c_surface ? b.shape_A : b.shape_C;
      near = bounds_overlap(placed[plane], bounds_[plane], placed[other], bounds_[other] + margin_);
    } else {
      near = (placed[b.shape_A].p_WS - placed[b.shape_C].p_WS).squaredNorm() < b.near_reach_squared;
    }
    // a pair whose test cannot be bounded (non-finite placements) stays in
    // the list, where the exact test decides
    if (near || !std::isfinite(b.near_reach_squared)) near_.push_back(k);
  }
  valid_ = true;
}

void ContactBroadPhase::find(std::span<const PlacedShape> placed, std::vector<int>& candidates) {
  candidates.clear();
  if (!valid_ || moved(placed)) rebuild(placed);
  for (int k : near_)
    if (overlap(placed, k)) candidates.push_back(k);
}

}  // namespace motive::detail
