// Terrain ports: interfaces a terrain template opts into, beside the
// Terrain category of subsystem.h (which every plugin includes; this is for
// the few that offer or use it).
//
//   - SoilNodesPort: a deformable soil whose surface is a regular grid of
//     nodes, stored sparsely from the first step a body touches them, lists
//     those nodes; `motive run --output run.h5` writes them as the soil's
//     sinkage snapshots (docs/cli.md).
#pragma once

#include <vector>

namespace motive {

// Node (i, j) lies at (x_min + i spacing, y_min + j spacing) in W, m.
struct SoilGridFrame {
  double x_min = 0, y_min = 0, spacing = 0;
};

struct SoilNodeState {
  int i = 0, j = 0;
  double sinkage = 0;   // m, below the undisturbed surface (negative on a bulldozed rim)
  double pressure = 0;  // Pa, the normal pressure of the last step
};

class SoilNodesPort {
 public:
  virtual ~SoilNodesPort() = default;
  virtual SoilGridFrame soil_grid() const noexcept = 0;
  // Every stored node, sorted by (i, j): the same soil lists the same nodes in
  // the same order, whatever the thread count.
  virtual void stored_soil_nodes(std::vector<SoilNodeState>& out) const = 0;
};

}  // namespace motive
