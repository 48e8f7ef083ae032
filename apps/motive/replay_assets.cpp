// Embeds the replay page's scripts with the assembler's .incbin (GNU as,
// used by GCC and Clang on Linux): a 700 kB script would be awkward as a C++
// literal and slow to turn into one with CMake; the files' paths come from
// CMake (apps/motive/CMakeLists.txt), which fetches them with `npm ci`.
#include "replay_assets.h"

#if MOTIVE_REPLAY_ASSETS

#define MOTIVE_INCBIN(name, file)                                      \
  __asm__(".pushsection .rodata\n"                                     \
          ".global motive_asset_" #name "_begin\n"                     \
          "motive_asset_" #name "_begin:\n"                            \
          ".incbin \"" file "\"\n"                                     \
          ".global motive_asset_" #name "_end\n"                       \
          "motive_asset_" #name "_end:\n"                              \
          ".byte 0\n"                                                  \
          ".popsection\n");                                            \
  extern "C" const char motive_asset_##name##_begin[];                 \
  extern "C" const char motive_asset_##name##_end[];

MOTIVE_INCBIN(three, MOTIVE_THREE_JS)
MOTIVE_INCBIN(uplot, MOTIVE_UPLOT_JS)
MOTIVE_INCBIN(uplot_css, MOTIVE_UPLOT_CSS)
MOTIVE_INCBIN(viewer, MOTIVE_VIEWER_JS)
MOTIVE_INCBIN(viewer_css, MOTIVE_VIEWER_CSS)
MOTIVE_INCBIN(scene, MOTIVE_SCENE_JS)
MOTIVE_INCBIN(live, MOTIVE_LIVE_JS)
MOTIVE_INCBIN(live_css, MOTIVE_LIVE_CSS)

namespace motive::cli {

ReplayAssets replay_assets() {
  auto view = [](const char* b, const char* e) { return std::string_view(b, static_cast<std::size_t>(e - b)); };
  return {view(motive_asset_three_begin, motive_asset_three_end),
          view(motive_asset_uplot_begin, motive_asset_uplot_end),
          view(motive_asset_uplot_css_begin, motive_asset_uplot_css_end),
          view(motive_asset_viewer_begin, motive_asset_viewer_end),
          view(motive_asset_viewer_css_begin, motive_asset_viewer_css_end),
          view(motive_asset_scene_begin, motive_asset_scene_end),
          view(motive_asset_live_begin, motive_asset_live_end),
          view(motive_asset_live_css_begin, motive_asset_live_css_end)};
}

}  // namespace motive::cli

#else

namespace motive::cli {
ReplayAssets replay_assets() { return {}; }
}  // namespace motive::cli

#endif
