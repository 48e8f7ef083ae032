// The replay page (replay_html.h).
#include "replay_html.h"

#include "replay_assets.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace motive::cli {

std::string base64(const void* data, std::size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string s;
  s.reserve((n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const unsigned v = b[i] << 16 | b[i + 1] << 8 | b[i + 2];
    s += kAlphabet[v >> 18], s += kAlphabet[(v >> 12) & 63], s += kAlphabet[(v >> 6) & 63], s += kAlphabet[v & 63];
  }
  if (i < n) {
    const unsigned v = b[i] << 16 | (i + 1 < n ? b[i + 1] << 8 : 0);
    s += kAlphabet[v >> 18], s += kAlphabet[(v >> 12) & 63];
    s += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    s += '=';
  }
  return s;
}

namespace {

// JSON writing, by hand: numbers as %.6g (float32's precision), strings
// escaped so nothing can close the <script> element that holds them.
void number(std::ostream& o, double v) {
  if (!std::isfinite(v)) {
    o << "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  o << buf;
}

// the terrain grid's origin and spacing: a client places every node by
// them (x0 + ix dx), so they go out exactly (%.17g), not to 1e-4 m at 25 m
void exact(std::ostream& o, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(v) ? v : 0.0);
  o << buf;
}

void string(std::ostream& o, const std::string& s) {
  o << '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') o << '\\' << c;
    else if (c == '<') o << "\\u003c";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o << buf;
    } else o << c;
  }
  o << '"';
}

void vec(std::ostream& o, const Vec3& v) {
  o << '[';
  number(o, v.x()), o << ',', number(o, v.y()), o << ',', number(o, v.z());
  o << ']';
}

const char* kind_name(VisualKind k) {
  switch (k) {
    case VisualKind::Box: return "box";
    case VisualKind::Cylinder: return "cylinder";
    case VisualKind::Sphere: return "sphere";
    case VisualKind::Capsule: return "capsule";
    case VisualKind::Mesh: return "mesh";
  }
  return "box";
}

const char* role_name(VisualRole r) {
  switch (r) {
    case VisualRole::Chassis: return "chassis";
    case VisualRole::Part: return "part";
    case VisualRole::Tire: return "tire";
    case VisualRole::Track: return "track";
    case VisualRole::Contact: return "contact";
  }
  return "part";
}

void shape(std::ostream& o, const VisualShape& s) {
  o << "{\"kind\":\"" << kind_name(s.kind) << "\",\"role\":\"" << role_name(s.role) << "\",\"p\":";
  vec(o, s.p_BS);
  const Quat q(s.R_BS);
  o << ",\"q\":[";
  number(o, q.x()), o << ',', number(o, q.y()), o << ',', number(o, q.z()), o << ',', number(o, q.w());
  o << "],\"half\":";
  vec(o, s.half_extents);
  o << ",\"radius\":";
  number(o, s.radius);
  o << ",\"half_length\":";
  number(o, s.half_length);
  if (s.kind == VisualKind::Mesh) {
    std::vector<float> v;
    for (const Vec3& p : s.vertices_S) v.push_back(float(p.x())), v.push_back(float(p.y())), v.push_back(float(p.z()));
    std::vector<std::uint32_t> t;
    for (const auto& tri : s.triangles)
      for (int k : tri) t.push_back(static_cast<std::uint32_t>(k));
    o << ",\"vertices\":\"" << base64(v.data(), v.size() * 4) << "\",\"triangles\":\""
      << base64(t.data(), t.size() * 4) << '"';
  }
  o << '}';
}

template <class T>
std::string b64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

}  // namespace

// the scene's members, "bodies", "ground", "terrain" and "path"
void scene_description_json(std::ostream& o, const Scene& scene) {
  o << "\"bodies\":[";
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const SceneBody& b = scene.bodies[i];
    o << (i ? "," : "") << "{\"name\":";
    string(o, b.name);
    o << ",\"shapes\":[";
    for (std::size_t k = 0; k < b.shapes.size(); ++k) o << (k ? "," : ""), shape(o, b.shapes[k]);
    o << "]}";
  }
  o << "],\"ground\":[";
  for (std::size_t k = 0; k < scene.ground_shapes.size(); ++k) o << (k ? "," : ""), shape(o, scene.ground_shapes[k]);
  const HeightGrid& g = scene.terrain;
  o << "],\"terrain\":{\"x0\":";
  exact(o, g.x0), o << ",\"y0\":", exact(o, g.y0), o << ",\"dx\":", exact(o, g.dx), o << ",\"dy\":";
  exact(o, g.dy);
  o << ",\"nx\":" << g.nx << ",\"ny\":" << g.ny << ",\"heights\":\"" << b64(g.heights) << "\"}";
  std::vector<float> path;
  for (const Vec3& p : scene.path_W) path.push_back(float(p.x())), path.push_back(float(p.y())), path.push_back(float(p.z()));
  o << ",\"path\":\"" << b64(path) << '"';
}

void json_string(std::ostream& o, const std::string& s) { string(o, s); }

namespace {

void scene_json(std::ostream& o, const Scene& scene, const SceneRecording& rec, const ChannelTable& channels,
                const ReplayInfo& info) {
  o << "{\"title\":";
  string(o, info.title);
  o << ",\"scenario\":";
  string(o, info.scenario);
  o << ",\"outcome\":";
  string(o, info.outcome);
  o << ',';
  scene_description_json(o, scene);
  o << ",\"frames\":" << rec.times.size() << ",\"times\":\"" << b64(rec.times) << "\",\"poses\":\"" << b64(rec.poses)
    << "\",\"num_tires\":" << rec.num_tires << ",\"forces\":\"" << b64(rec.forces) << '"';
  // terrain changes: frame numbers, node counts, then all nodes and heights
  std::vector<std::uint32_t> frames, counts, nodes;
  std::vector<float> heights;
  for (const TerrainChange& c : rec.terrain) {
    frames.push_back(static_cast<std::uint32_t>(c.frame));
    counts.push_back(static_cast<std::uint32_t>(c.nodes.size()));
    nodes.insert(nodes.end(), c.nodes.begin(), c.nodes.end());
    heights.insert(heights.end(), c.heights.begin(), c.heights.end());
  }
  o << ",\"soil\":{\"frames\":\"" << b64(frames) << "\",\"counts\":\"" << b64(counts) << "\",\"nodes\":\""
    << b64(nodes) << "\",\"heights\":\"" << b64(heights) << "\"}";
  // the channels, column after column (the CSV's rows: one per frame)
  o << ",\"channels\":[";
  const std::size_t rows = std::min(channels.num_rows(), rec.times.size());
  for (std::size_t i = 0; i < channels.names().size(); ++i) {
    std::vector<double> c = channels.column(channels.names()[i]);
    std::vector<float> f(rows);
    for (std::size_t r = 0; r < rows; ++r) f[r] = static_cast<float>(c[r]);
    o << (i ? "," : "") << "{\"name\":";
    string(o, channels.names()[i]);
    o << ",\"data\":\"" << b64(f) << "\"}";
  }
  o << "],\"rows\":" << rows << '}';
}

}  // namespace

bool write_replay_html(std::ostream& o, const Scene& scene, const SceneRecording& rec, const ChannelTable& channels,
                       const ReplayInfo& info) {
  const ReplayAssets assets = replay_assets();
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Motive replay: ";
  for (const char c : info.title) o << (c == '<' ? ' ' : c);
  o << "</title>\n<style>" << assets.uplot_css << "\n" << assets.viewer_css << "</style>\n</head><body>\n";
  // three.js as text: the viewer imports it from a blob URL (an inline
  // module cannot name another without a server)
  o << "<script type=\"text/plain\" id=\"three-src\">" << assets.three_js << "</script>\n";
  o << "<script>" << assets.uplot_js << "</script>\n";
  o << "<script type=\"application/json\" id=\"motive-data\">";
  scene_json(o, scene, rec, channels, info);
  o << "</script>\n<script>" << assets.scene_js << "</script>\n<script>" << assets.viewer_js
    << "</script>\n</body></html>\n";
  o.flush();
  return static_cast<bool>(o);
}

}  // namespace motive::cli
