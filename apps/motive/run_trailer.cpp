// A scenario's trailer ("Trailer Input File", a Trailer file such as Chrono's
// ultra_tow/UT_Trailer.json): instantiated after the vehicle and built at the
// towing chassis's rear connector ("Rear Connector Location" of the
// vehicle's chassis file), as Chrono's demos do with
// WheeledTrailer::Initialize(vehicle.GetChassis()) (release 9/10).
#include "run_assembly.h"
#include "session.h"

#include <stdexcept>

namespace motive::cli {

bool instantiate_trailer(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                         Diagnostics& d) {
  const ConfigValue& scenario = tree.files()[0]->root;
  const ConfigValue* key = scenario.find("Trailer Input File");
  if (!key) {
    if (const ConfigValue* t = scenario.find("Trailer Tire Input File"))
      d.warning(t->where, "\"Trailer Tire Input File\" without a \"Trailer Input File\" is not used");
    return true;
  }
  const ConfigNode* node = node_named_by(tree, "Trailer Input File");
  if (!node) {
    d.error(key->where, "\"Trailer Input File\" names no config file with a \"Type\" and \"Template\"");
    return false;
  }
  // the file's Type before its template's keys: a vehicle or tire file given
  // here is named as such
  if (node->type != TrailerSubsystem::kCategory) {
    d.error(key->where, "\"Trailer Input File\" names " + node->file->display + ", whose \"Type\" is \"" +
                            node->type + "\"; expected \"Trailer\" (a WheeledTrailer file)");
    return false;
  }
  a.trailer = instantiate_node(registry, tree, data, *node, d);
  if (!a.trailer) return false;
  a.trailer_sub = dynamic_cast<TrailerSubsystem*>(a.trailer.get());
  if (!a.trailer_sub) {
    d.error(key->where, "\"Trailer Input File\" names " + node->file->display + ", which does not build a trailer");
    return false;
  }
  return true;
}

void build_trailer(RunAssembly& a, const Eigen::Isometry3d& X_WV) {
  if (!a.chassis_sub) throw std::runtime_error("trailer: the towing vehicle has no chassis to hitch it to");
  BuildContext c(a.system);
  c.X_WV = X_WV;
  c.X_VR.translation() = a.chassis_sub->rear_connector_R();
  c.attach_to = a.chassis;
  c.chassis = a.chassis;
  const Status st = a.trailer->initialize(c);
  if (!st.ok) throw std::runtime_error("trailer " + a.trailer->name() + ": " + st.message);
  a.trailer_chassis = a.trailer_sub->chassis_body();
}

}  // namespace motive::cli
