// KKT matrices [H J^T; J -eps I] with the structure of the kernel's vehicle
// systems, for SparseLdl's tests and benchmark: rigid bodies (6 coordinates,
// SPD mass block), shafts (1 coordinate), joints (rows coupling one or two
// bodies or shafts), and force elements coupling two bodies' coordinates in
// H (a stiff element's linearization).  The values are random but the
// matrix is symmetric quasi-definite by construction (H = SPD blocks plus
// sums of g g^T, E = eps I), so an LDL^T without pivoting exists in any
// order (Vanderbei, SIAM J. Optim. 5(1), 1995).  The order is the kernel's
// own (KktStructure: AMD, then the two-thread grouping when it pays).
//
// wheeled(axles): a chassis; per wheel a double wishbone (upright, spindle,
// upper and lower arms: two revolutes and two sphericals, a tierod distance
// row, a shock between the lower arm and the chassis) and an axle shaft
// coupled to its spindle; a steering linkage on the first axle; one
// differential per axle and a driveline of shafts.  Two axles give ~240
// rows, close to the HMMWV's 250.
// tracked(shoes): a chassis and, per side, a sprocket, an idler on a
// tensioned carrier, five road-wheel arms with their wheels and springs,
// and a closed loop of `shoes` shoes pinned by revolutes: the M113's
// structure (63 shoes a side give ~1690 rows, the M113's 1693).
#pragma once

#include "kkt_structure.h"

#include <map>
#include <random>
#include <utility>
#include <vector>

namespace motive::test {

class KktModel {
 public:
  explicit KktModel(unsigned seed) : rng_(seed) {}

  // a rigid body or a shaft: the index of its first coordinate
  int body() { return add_coords(6); }
  int shaft() { return add_coords(1); }

  // a joint of `rows` equations between the coordinates [a, a + na) and
  // [b, b + nb) (b < 0: the ground)
  void joint(int rows, int a, int na, int b = -1, int nb = 0) {
    for (int r = 0; r < rows; ++r) joints_.push_back(Joint{a, na, b, nb});
  }
  // a force element's stiffness g g^T over both bodies' coordinates
  void force(int a, int na, int b, int nb) { forces_.push_back(Joint{a, na, b, nb}); }

  struct Assembled {
    int n = 0;
    std::vector<int> col_ptr, row;  // upper triangle in elimination order
    std::vector<double> val;
  };

  // the pattern and values in the kernel's elimination order
  Assembled assemble(double eps = 1e-9) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 2.0);
    const int nc = coords_, ne = static_cast<int>(joints_.size()), n = nc + ne;
    std::map<std::pair<int, int>, double> a;  // natural (row, column), row <= column
    auto add = [&](int i, int j, double v) { a[{std::min(i, j), std::max(i, j)}] += v; };
    // mass blocks: SPD (R^T R + I)
    for (auto [first, count] : blocks_) {
      std::vector<double> r(count * count);
      for (double& v : r) v = u(rng_);
      for (int i = 0; i < count; ++i)
        for (int j = i; j < count; ++j) {
          double s = i == j ? pos(rng_) : 0.0;
          for (int k = 0; k < count; ++k) s += r[k * count + i] * r[k * count + j];
          add(first + i, first + j, s);
        }
    }
    auto coords_of = [](const Joint& jt) {
      std::vector<int> c;
      for (int i = 0; i < jt.na; ++i) c.push_back(jt.a + i);
      for (int i = 0; jt.b >= 0 && i < jt.nb; ++i) c.push_back(jt.b + i);
      return c;
    };
    for (const Joint& f : forces_) {
      const std::vector<int> c = coords_of(f);
      std::vector<double> g(c.size());
      for (double& v : g) v = u(rng_);
      for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t j = i; j < c.size(); ++j) add(c[i], c[j], g[i] * g[j]);
    }
    std::vector<std::pair<int, int>> entries;
    for (int e = 0; e < ne; ++e) {
      const int row = nc + e;
      for (int c : coords_of(joints_[e])) {
        add(c, row, u(rng_));
        entries.emplace_back(row, c);
      }
      add(row, row, -eps);
    }
    for (const auto& [ij, v] : a)
      if (ij.first != ij.second && ij.first < nc && ij.second < nc) entries.emplace_back(ij.second, ij.first);

    KktStructure kkt;
    kkt.build(nc, ne, entries);
    Assembled m;
    m.n = n;
    m.col_ptr = kkt.col_ptr();
    m.row = kkt.row_idx();
    m.val.assign(m.row.size(), 0.0);
    for (const auto& [ij, v] : a) m.val[kkt.slot(ij.first, ij.second)] += v;
    return m;
  }

 private:
  struct Joint {
    int a, na, b, nb;
  };
  int add_coords(int count) {
    blocks_.emplace_back(coords_, count);
    coords_ += count;
    return coords_ - count;
  }
  std::mt19937 rng_;
  int coords_ = 0;
  std::vector<std::pair<int, int>> blocks_;
  std::vector<Joint> joints_, forces_;
};

inline KktModel::Assembled wheeled_kkt(int axles, unsigned seed) {
  KktModel m(seed);
  const int chassis = m.body();
  int steering_link = -1;
  {
    const int pitman = m.body();
    steering_link = m.body();
    m.joint(5, pitman, 6, chassis, 6);         // pitman arm revolute
    m.joint(4, pitman, 6, steering_link, 6);   // universal
    m.joint(2, steering_link, 6, chassis, 6);  // idler (revolute-spherical)
  }
  const int driveshaft = m.shaft(), engine = m.shaft(), gearbox = m.shaft();
  m.joint(1, engine, 1, gearbox, 1);
  m.joint(1, gearbox, 1, driveshaft, 1);
  int prev_diff_in = driveshaft;
  for (int axle = 0; axle < axles; ++axle) {
    const int diff_in = m.shaft(), diff_box = m.shaft();
    m.joint(1, prev_diff_in, 1, diff_in, 1);
    prev_diff_in = diff_box;
    for (int side = 0; side < 2; ++side) {
      const int upright = m.body(), spindle = m.body(), uca = m.body(), lca = m.body();
      m.joint(5, uca, 6, chassis, 6);
      m.joint(5, lca, 6, chassis, 6);
      m.joint(3, uca, 6, upright, 6);
      m.joint(3, lca, 6, upright, 6);
      m.joint(5, spindle, 6, upright, 6);
      m.joint(1, upright, 6, axle == 0 ? steering_link : chassis, 6);  // tierod distance
      m.force(lca, 6, chassis, 6);                                     // shock
      const int axle_shaft = m.shaft();
      m.joint(1, axle_shaft, 1, spindle, 6);                         // shaft to body
      m.joint(1, axle_shaft, 1, diff_in, 1);                         // differential
    }
  }
  return m.assemble();
}

inline KktModel::Assembled tracked_kkt(int shoes, unsigned seed) {
  KktModel m(seed);
  const int chassis = m.body();
  for (int side = 0; side < 2; ++side) {
    const int sprocket = m.body(), sprocket_shaft = m.shaft();
    m.joint(5, sprocket, 6, chassis, 6);
    m.joint(1, sprocket_shaft, 1, sprocket, 6);
    const int carrier = m.body(), idler = m.body();
    m.joint(5, carrier, 6, chassis, 6);  // prismatic
    m.joint(5, idler, 6, carrier, 6);
    m.force(carrier, 6, chassis, 6);     // tensioner
    for (int w = 0; w < 5; ++w) {
      const int arm = m.body(), wheel = m.body();
      m.joint(5, arm, 6, chassis, 6);
      m.joint(5, wheel, 6, arm, 6);
      m.force(arm, 6, chassis, 6);
    }
    int first = -1, prev = -1;
    for (int s = 0; s < shoes; ++s) {
      const int shoe = m.body();
      if (prev >= 0) m.joint(5, prev, 6, shoe, 6);
      if (first < 0) first = shoe;
      prev = shoe;
    }
    m.joint(5, prev, 6, first, 6);  // the loop closes
  }
  return m.assemble();
}

}  // namespace motive::test
