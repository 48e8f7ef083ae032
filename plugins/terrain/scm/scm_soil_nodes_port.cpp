// SCMTerrain's SoilNodesPort: the soil's stored nodes for `motive run`'s
// output files (the HDF5 file's sinkage snapshots).
#include "scm_output.h"
#include "scm_terrain.h"

namespace motive::plugins {

SoilGridFrame SCMTerrain::soil_grid() const noexcept {
  return {soil_.x_of(0), soil_.y_of(0), soil_.params().spacing};
}

void SCMTerrain::stored_soil_nodes(std::vector<SoilNodeState>& out) const {
  out.clear();
  for (const scm::NodeSample& n : scm::node_samples(soil_)) out.push_back({n.i, n.j, n.sinkage, n.pressure});
}

}  // namespace motive::plugins
