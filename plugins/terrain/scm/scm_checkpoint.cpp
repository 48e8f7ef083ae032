// SCMTerrain's own state for checkpoints (`motive run --checkpoint-at` /
// `--restart`, issue 17): everything of the soil that the next update reads,
// so that a restarted run continues bit for bit.
//
// Layout, in the growing form (motive/plugin_api/growing_state.h):
//   mark, length,
//   terrain: started, last time (s),
//   grid: top (m), update count, contact lists disjoint,
//         stored nodes: count, then per node (in the store's order) i, j,
//           plastic sinkage, level, shear displacement, pressure, shear,
//           peak pressure, update, in contact (kNodeValues),
//         contact lists: count, then per body its length and (i, j) pairs,
//   last loads: count, then per load kLoadValues (load_on() reports them to
//         the tires before the next update).
// Every value is a double: the floats and 32-bit counters are exact in one.
#include "scm_terrain.h"

#include "motive/plugin_api/growing_state.h"

#include <cstdlib>
#include <exception>
#include <iostream>

namespace motive::plugins {
namespace scm {

namespace {
constexpr std::size_t kNodeValues = 10;
constexpr std::size_t kLoadValues = 16;
}  // namespace

// A friend of SoilGrid (scm_soil.h): reads and writes its private state.
struct SoilGridState {
  static std::size_t size(const SoilGrid& g) {
    std::size_t n = 3 + 1 + kNodeValues * g.store_.num_stored() + 1;
    for (const auto& list : g.contacts_) n += 1 + 2 * list.size();
    return n;
  }

  static void save(const SoilGrid& g, double*& out) {
    *out++ = g.top_;
    *out++ = g.update_count_;
    *out++ = g.contacts_disjoint_ ? 1 : 0;
    *out++ = static_cast<double>(g.store_.num_stored());
    g.store_.for_each([&](int i, int j, const SoilNode& n) {
      const double v[kNodeValues] = {static_cast<double>(i), static_cast<double>(j), n.plastic_sinkage, n.level,
                                     n.shear_displacement, n.pressure, n.shear, n.peak_pressure,
                                     static_cast<double>(n.update), n.in_contact ? 1.0 : 0.0};
      for (double x : v) *out++ = x;
    });
    *out++ = static_cast<double>(g.contacts_.size());
    for (const auto& list : g.contacts_) {
      *out++ = static_cast<double>(list.size());
      for (const SoilGrid::ContactRef& c : list) *out++ = c.i, *out++ = c.j;
    }
  }

  // Whether the grid's part at `in` lies within [in, end) and names nodes of
  // the grid (read before restore() writes anything); `in` moves past it.
  static bool fits(const SoilGrid& g, const double*& in, const double* end) {
    auto take = [&](std::size_t n) {
      if (n > static_cast<std::size_t>(end - in)) return false;
      in += n;
      return true;
    };
    auto count = [&](std::size_t& n) {
      if (in >= end || !(*in >= 0) || *in > static_cast<double>(end - in)) return false;
      n = static_cast<std::size_t>(*in++);
      return true;
    };
    auto node = [&](double i, double j) { return i >= 0 && j >= 0 && i <= g.nx_ && j <= g.ny_; };
    std::size_t n = 0;
    if (!take(3) || !count(n)) return false;
    for (std::size_t k = 0; k < n; ++k) {
      if (!node(in[0], in[1]) || !take(kNodeValues)) return false;
    }
    if (!count(n)) return false;
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t m = 0;
      if (!count(m)) return false;
      for (std::size_t p = 0; p < m; ++p)
        if (!(end - in >= 2 && node(in[0], in[1])) || !take(2)) return false;
    }
    return true;
  }

  // The grid's nodes forgotten first (a reset restores into a soil driven
  // on), then stored in the order saved, which makes their tiles in the
  // order the saved run made them.
  static void restore(SoilGrid& g, const double*& in) {
    g.forget_nodes();
    g.top_ = *in++;
    g.update_count_ = static_cast<std::uint32_t>(*in++);
    g.contacts_disjoint_ = *in++ != 0;
    const auto nodes = static_cast<std::size_t>(*in++);
    for (std::size_t k = 0; k < nodes; ++k, in += kNodeValues) {
      SoilNode& n = g.store_.store(static_cast<int>(in[0]), static_cast<int>(in[1]));
      n.plastic_sinkage = in[2], n.level = in[3], n.shear_displacement = in[4], n.pressure = in[5];
      n.shear = static_cast<float>(in[6]), n.peak_pressure = static_cast<float>(in[7]);
      n.update = static_cast<std::uint32_t>(in[8]);
      n.in_contact = in[9] != 0;
    }
    g.contacts_.assign(static_cast<std::size_t>(*in++), {});
    for (auto& list : g.contacts_) {
      list.resize(static_cast<std::size_t>(*in++));
      for (SoilGrid::ContactRef& c : list) {
        c.i = static_cast<int>(in[0]), c.j = static_cast<int>(in[1]);
        c.node = &g.store_.store(c.i, c.j);
        in += 2;
      }
    }
  }
};

}  // namespace scm

int SCMTerrain::num_states() const noexcept {
  return static_cast<int>(2 + 2 + scm::SoilGridState::size(soil_) + 1 + scm::kLoadValues * loads_.size());
}

void SCMTerrain::save_state(double* out) const noexcept {
  *out++ = kGrowingStateMark;
  *out++ = num_states();
  *out++ = started_ ? 1 : 0;
  *out++ = last_time_;
  scm::SoilGridState::save(soil_, out);
  *out++ = static_cast<double>(loads_.size());
  for (const scm::SoilLoad& l : loads_) {
    *out++ = l.body.index;
    for (const Vec3* v : {&l.force_W, &l.torque_W, &l.point_W})
      for (int a = 0; a < 3; ++a) *out++ = (*v)[a];
    *out++ = l.stiffness_z, *out++ = l.damping_z, *out++ = l.nodes, *out++ = l.area, *out++ = l.b;
    *out++ = l.max_sinkage;
  }
}

void SCMTerrain::restore_state(const double* in) noexcept {
  // the caller checked the form and the length (is_growing_state); a block
  // whose counts do not fit it, or name nodes off the grid, is left alone
  // (the caller then finds num_states() unlike the block's length)
  {
    const double* end = in + static_cast<std::size_t>(in[1]);
    const double* p = in + 4;
    std::size_t loads = 0;
    if (end - in < 4 || !scm::SoilGridState::fits(soil_, p, end) || p >= end || !(*p >= 0)) return;
    loads = static_cast<std::size_t>(*p++);
    if (static_cast<std::size_t>(end - p) != scm::kLoadValues * loads) return;
  }
  in += 2;
  started_ = *in++ != 0;
  last_time_ = *in++;
  try {
    scm::SoilGridState::restore(soil_, in);
    loads_.resize(static_cast<std::size_t>(*in++));
  } catch (const std::exception& e) {
    // (out of memory for the tiles: nothing else throws)
    std::cerr << "SCMTerrain '" << name_ << "': cannot restore the soil: " << e.what() << "\n";
    std::abort();
  }
  for (scm::SoilLoad& l : loads_) {
    l.body = BodyId{static_cast<int>(*in++)};
    for (Vec3* v : {&l.force_W, &l.torque_W, &l.point_W})
      for (int a = 0; a < 3; ++a) (*v)[a] = *in++;
    l.stiffness_z = in[0], l.damping_z = in[1], l.nodes = static_cast<int>(in[2]), l.area = in[3], l.b = in[4];
    l.max_sinkage = in[5];
    in += 6;
  }
}

}  // namespace motive::plugins
