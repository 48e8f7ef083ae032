// The live view's page (live_page.h).
#include "live_page.h"

#include "live_protocol.h"
#include "replay_assets.h"
#include "replay_html.h"

#include <sstream>

namespace motive::cli {

std::string live_page_html(const std::string& title) {
  const ReplayAssets assets = replay_assets();
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Motive live: ";
  for (const char c : title) o << (c == '<' || c == '&' ? ' ' : c);
  o << "</title>\n<style>" << assets.uplot_css << "\n" << assets.viewer_css << "\n" << assets.live_css
    << "</style>\n</head><body>\n";
  // three.js as text, imported from a blob URL as the replay does
  o << "<script type=\"text/plain\" id=\"three-src\">" << assets.three_js << "</script>\n";
  o << "<script>" << assets.uplot_js << "</script>\n";
  o << "<script>" << assets.scene_js << "</script>\n";
  o << "<script>" << assets.live_js << "</script>\n</body></html>\n";
  return o.str();
}

std::string live_scene_message(const Scene& scene, const std::vector<std::string>& channels,
                               const std::string& title, double duration) {
  std::ostringstream o;
  o << "{\"type\":\"scene\",\"title\":";
  json_string(o, title);
  o << ",\"duration\":" << duration << ",\"header\":" << live::kFrameHeader << ",\"channels\":[";
  for (std::size_t i = 0; i < channels.size(); ++i) o << (i ? "," : ""), json_string(o, channels[i]);
  o << "],";
  scene_description_json(o, scene);
  o << '}';
  return o.str();
}

}  // namespace motive::cli
