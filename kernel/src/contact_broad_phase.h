// The contact stage's broad phase over its fixed list of shape pairs: which
// pairs' bounds overlap at the current placement (bounds_overlap: bounding
// spheres, or a sphere against a plane or height field's upper bound).
//
// Time coherence (the neighbour list of Verlet, Phys. Rev. 159, 98, 1967,
// with its "skin"): at a rebuild every pair is tested, and the pairs whose
// bounds come within `margin` of overlapping are kept, in pair order, with
// each shape's origin at that time.  Until some shape's origin has moved
// kRebuildFraction * margin away from it (or a plane or height field has
// turned), a pair left out cannot overlap: its bounds' gap was at least
// `margin` and has closed by at most the two shapes' displacements, less
// than 2 kRebuildFraction margin < margin.  So only the kept pairs are
// tested, with the very test the exhaustive loop applies: the candidates are
// exactly the pairs an all-pairs loop finds, in the same order, whatever the
// margin (the margin sets only how long the list is and how often it is
// rebuilt).
#pragma once

#include "contact_geometry.h"

#include <span>
#include <vector>

namespace motive::detail {

class ContactBroadPhase {
 public:
  struct Pair {
    int shape_A = -1, shape_C = -1;
  };
  // below this share of the margin, no shape has moved enough to need a rebuild
  static constexpr double kRebuildFraction = 0.4;

  // bounds[i]: shape i's bounding radius (contact_geometry.h
  // bounding_radius); surface[i]: a plane or a height field; margin > 0, m
  void build(std::vector<double> bounds, std::vector<char> surface, std::vector<Pair> pairs, double margin);
  // The pairs whose bounds overlap at `placed` (indexed by shape; only the
  // origins of the shapes of some pair are read, and the axes of the
  // planes and height fields), in pair order, into `candidates`.
  void find(std::span<const PlacedShape> placed, std::vector<int>& candidates);
  // Forgets the list: the next find() tests every pair.
  void invalidate() { valid_ = false; }

  // statistics (tests, bench)
  long rebuilds() const { return rebuilds_; }
  int near_pairs() const { return static_cast<int>(near_.size()); }

 private:
  bool overlap(std::span<const PlacedShape> placed, int pair) const;
  bool moved(std::span<const PlacedShape> placed) const;
  void rebuild(std::span<const PlacedShape> placed);

  struct PairBound {
    int shape_A, shape_C;
    double reach_squared;       // two bounded shapes: (r_A + r_C)^2
    double near_reach_squared;  // (r_A + r_C + margin)^2
    bool surface;               // one of them a plane or height field
  };
  std::vector<double> bounds_;
  std::vector<char> surface_;
  std::vector<PairBound> pairs_;
  std::vector<int> shapes_;      // the shapes of some pair
  std::vector<int> surfaces_;    // those that are planes or height fields
  std::vector<Vec3> anchors_;    // per shape, its origin at the last rebuild
  std::vector<Mat3> axes_;       // per shape, its axes then (planes and height fields)
  std::vector<int> near_;        // pairs within the margin at the last rebuild, in pair order
  double margin_ = 0;
  bool valid_ = false;
  long rebuilds_ = 0;
};

}  // namespace motive::detail
