#include "track_rig_report.h"

#include "report_html.h"
#include "track_rig_channels.h"

#include <fstream>

namespace motive::cli::track_rig {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string at(const std::string& pattern, int k) {
  const auto p = pattern.find("%d");
  return p == std::string::npos ? pattern : pattern.substr(0, p) + std::to_string(k) + pattern.substr(p + 2);
}

}  // namespace

bool write_track_rig_report(const std::string& file, const std::string& title, const ChannelTable& t, int stations,
                            const std::vector<std::pair<std::string, std::string>>& summary,
                            const std::string& outcome) {
  std::ofstream out(file);
  if (!out) return false;
  const std::vector<double> sweep = t.column("sweep"), post = t.column("post");
  // single-post sweeps: one curve per station, its own post moving; the
  // parallel sweep: one curve per station
  auto plot = [&](const char* heading, SweepKind kind, const char* y, const char* y_label, bool track_channel) {
    std::vector<PlotSeries> series;
    for (int k = 0; k < stations; ++k) {
      const std::vector<double> xs = t.column(at("post_displacement_%d [m]", k)),
                                ys = t.column(track_channel ? std::string(y) : at(y, k));
      PlotSeries p;
      p.label = kind == kSinglePost ? "post " + std::to_string(k) + " moving" : "station " + std::to_string(k);
      p.colour = series_colour(series.size());
      for (std::size_t i = 0; i < sweep.size(); ++i)
        if (static_cast<int>(sweep[i]) == kind && (kind != kSinglePost || static_cast<int>(post[i]) == k))
          p.x.push_back(xs[i]), p.y.push_back(ys[i]);
      if (!p.x.empty()) series.push_back(std::move(p));
      if (track_channel && kind == kParallel) break;
    }
    if (!series.empty()) out << svg_plot(heading, "post displacement (m)", y_label, series);
  };
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(title)
      << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:900px}td{padding:0 1em 0 0}</style>"
         "</head><body>\n<h1>"
      << escape(title) << "</h1>\n<p>" << escape(outcome)
      << ". Chassis fixed; ISO 8855 axes (x forward, y left, z up); displacements and travel positive up; arm "
         "angles positive lifting the wheel; torques about +y (docs/cli.md, motive track-rig).</p>\n<table>";
  for (const auto& [k, v] : summary) out << "<tr><td>" << escape(k) << "</td><td>" << escape(v) << "</td></tr>";
  out << "</table>\n<h2>Each post in turn</h2>\n";
  plot("Road-wheel travel vs its post's displacement", kSinglePost, "wheel_travel_%d [m]", "travel (m)", false);
  plot("Arm angle vs its post's displacement", kSinglePost, "arm_angle_%d [deg]", "angle (deg)", false);
  plot("Torsion spring torque vs its post's displacement", kSinglePost, "spring_torque_%d [N m]", "torque (N m)",
       false);
  plot("Post force vs its displacement", kSinglePost, "post_force_%d [N]", "force (N)", false);
  plot("Idler tension vs the moving post's displacement", kSinglePost, "idler_tension [N]", "tension (N)", true);
  out << "<h2>All posts together</h2>\n";
  plot("Road-wheel travel vs the posts' displacement", kParallel, "wheel_travel_%d [m]", "travel (m)", false);
  plot("Post force vs the posts' displacement", kParallel, "post_force_%d [N]", "force (N)", false);
  plot("Idler tension vs the posts' displacement", kParallel, "idler_tension [N]", "tension (N)", true);
  plot("Idler carrier travel vs the posts' displacement", kParallel, "idler_travel [m]", "travel (m)", true);
  out << "</body></html>\n";
  return static_cast<bool>(out);
}

}  // namespace motive::cli::track_rig
