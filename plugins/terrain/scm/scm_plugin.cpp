// The plugin library's one entry point: the SCMTerrain template, and the same
// under "SCM", the name Chrono's co-simulation terrain files give it by
// "Type" alone (cosim/terrain/scm_*.json: no "Template"; the keys are the
// ones SCMTerrain reads).
#include "scm_terrain.h"

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

class CosimSCMTerrain final : public SCMTerrain {
 public:
  static constexpr const char* kTemplate = "SCM";
  static constexpr const char* kMeaning = "SCMTerrain, from a Chrono co-simulation file (\"Type\": \"SCM\")";
  using SCMTerrain::SCMTerrain;
};

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_scm_terrain", "0.1.0", motive::plugins::SCMTerrain, motive::plugins::CosimSCMTerrain)
