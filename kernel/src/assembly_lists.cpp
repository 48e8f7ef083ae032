// The hot loops' view of the element maps: for every constraint equation
// the Jacobian entries that touch a free coordinate, and for every force
// element with a Jacobian the entries of its matrices that land in the
// stored upper triangle, each with its arena position and KKT slot resolved
// once at finalize.  The step then runs over contiguous lists without the
// -1 tests of fixed bodies' columns and of the lower triangle, in the order
// of the element blocks, so every sum is taken in the same order as over
// the blocks themselves (the results are the same to the bit).
#include "system_impl.h"

namespace motive {

void SystemImpl::build_assembly_lists() {
  equation_entries.clear();
  equation_entry_begin.assign(static_cast<std::size_t>(m) + 1, 0);
  equation_rhs_arena.assign(static_cast<std::size_t>(m), 0);
  for (const ElementMap& map : constraint_maps) {
    const std::size_t jacobian = map.data + map.rows;
    for (int r = 0; r < map.rows; ++r) {
      equation_entry_begin[map.first_equation + r] = static_cast<int>(equation_entries.size());
      equation_rhs_arena[map.first_equation + r] = static_cast<int>(jacobian + map.rows * map.cols + r);
      for (int c = 0; c < map.cols; ++c) {
        const int coord = map.coord[c];
        if (coord < 0) continue;
        const int local = r * map.cols + c;
        equation_entries.push_back({static_cast<int>(jacobian + local), coord, map.slots[local]});
      }
    }
  }
  equation_entry_begin[m] = static_cast<int>(equation_entries.size());

  matrix_entries.clear();
  for (std::size_t f = 0; f < forces.size(); ++f) {
    ElementMap& map = force_maps[f];
    map.entries_begin = static_cast<int>(matrix_entries.size());
    if (forces[f]->has_jacobian()) {
      const std::size_t stiffness = map.data + map.cols;
      for (int e = 0; e < map.cols * map.cols; ++e)
        if (map.slots[e] >= 0) matrix_entries.push_back({static_cast<int>(stiffness + e), map.slots[e]});
    }
    map.entries_end = static_cast<int>(matrix_entries.size());
  }
}

}  // namespace motive
