#include "pac02_tire.h"

namespace motive::plugins {

Pac02Tire::Pac02Tire(const ConfigValue& config, const CreateContext& context)
    : MagicFormulaTire(config, [&] { return pac02_tire::read_params(config, context.data_path); }, kTemplate) {}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_pac02_tire", "0.1.0", motive::plugins::Pac02Tire)
