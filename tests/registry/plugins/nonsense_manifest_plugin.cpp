/* A plugin of the right version, sizes and fingerprint whose manifest claims
 * a hundred thousand templates and gives no array: refused before any
 * template is read. */
#include "motive/plugin_api/fingerprint.h"
#include "motive/plugin_api/manifest.h"

static const motive_plugin_manifest manifest = {
    MOTIVE_PLUGIN_MAGIC,
    MOTIVE_PLUGIN_API_VERSION,
    sizeof(motive_plugin_manifest),
    sizeof(motive_template),
    sizeof(motive_param),
    0u,
    motive::kBuildFingerprint,
    motive::kBuildFingerprintText,
    "nonsense_manifest",
    "1.0.0",
    nullptr,
    100000u};

extern "C" __attribute__((visibility("default"))) const motive_plugin_manifest* motive_plugin_entry(void) {
  return &manifest;
}
