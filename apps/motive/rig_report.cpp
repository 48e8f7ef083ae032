#include "rig_report.h"

#include "report_html.h"
#include "rig_channels.h"

#include <fstream>

namespace motive::cli::rig {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

}  // namespace

bool write_rig_report(const std::string& file, const std::string& title, const ChannelTable& t,
                      const std::vector<int>& axles, const std::vector<std::pair<std::string, std::string>>& summary,
                      const std::string& outcome) {
  std::ofstream out(file);
  if (!out) return false;
  const std::vector<double> sweep = t.column("sweep"), axle = t.column("axle");
  // one curve per tested axle and side (or per axle for axle channels)
  auto plot = [&](const char* heading, SweepKind kind, const std::string& x, const char* x_label,
                  const std::string& y, const char* y_label, bool per_side) {
    std::vector<PlotSeries> series;
    for (int a : axles)
      for (const char* s : per_side ? std::vector<const char*>{"L", "R"} : std::vector<const char*>{""}) {
        auto name = [&](const std::string& c) {
          const auto p = c.find("%s");
          return p == std::string::npos ? c : c.substr(0, p) + s + c.substr(p + 2);
        };
        const std::vector<double> xs = t.column(name(x)), ys = t.column(name(y));
        PlotSeries p;
        p.label = "axle " + std::to_string(a) + (per_side ? std::string(" ") + s : "");
        p.colour = series_colour(series.size());
        for (std::size_t i = 0; i < sweep.size(); ++i)
          if (static_cast<int>(sweep[i]) == kind && static_cast<int>(axle[i]) == a)
            p.x.push_back(xs[i]), p.y.push_back(ys[i]);
        if (!p.x.empty()) series.push_back(std::move(p));
      }
    if (!series.empty()) out << svg_plot(heading, x_label, y_label, series);
  };
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(title)
      << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:900px}td{padding:0 1em 0 0}</style>"
         "</head><body>\n<h1>"
      << escape(title) << "</h1>\n<p>" << escape(outcome)
      << ". Chassis fixed; ISO 8855 axes (x forward, y left, z up); travel positive up (bump); toe-in positive; "
         "camber negative when the top leans inward; steer angles positive to the left (docs/cli.md).</p>\n<table>";
  for (const auto& [k, v] : summary) out << "<tr><td>" << escape(k) << "</td><td>" << escape(v) << "</td></tr>";
  out << "</table>\n<h2>Parallel wheel travel</h2>\n";
  const char* travel = "wheel-centre travel (m)";
  plot("Toe vs wheel travel (bump steer)", kParallel, "travel_%s [m]", travel, "toe_%s [deg]", "toe (deg)", true);
  plot("Camber vs wheel travel", kParallel, "travel_%s [m]", travel, "camber_%s [deg]", "camber (deg)", true);
  plot("Wheel-centre lateral displacement vs travel", kParallel, "travel_%s [m]", travel, "y_%s [m]", "y (m)", true);
  plot("Wheel-centre longitudinal displacement vs travel", kParallel, "travel_%s [m]", travel, "x_%s [m]", "x (m)",
       true);
  plot("Vertical wheel load vs travel", kParallel, "travel_%s [m]", travel, "post_force_%s [N]", "load (N)", true);
  plot("Wheel rate vs travel", kParallel, "travel_%s [m]", travel, "wheel_rate_%s [N/m]", "rate (N/m)", true);
  plot("Spring force vs travel", kParallel, "travel_%s [m]", travel, "spring_force_%s [N]", "force (N)", true);
  plot("Roll centre height vs travel", kParallel, "travel_L [m]", travel, "roll_centre_height [m]", "height (m)",
       false);
  out << "<h2>Opposite wheel travel (roll)</h2>\n";
  plot("Roll moment vs axle roll angle", kRoll, "roll_angle [deg]", "roll angle (deg)", "roll_moment [N m]",
       "moment (N m)", false);
  plot("Camber vs axle roll angle", kRoll, "roll_angle [deg]", "roll angle (deg)", "camber_%s [deg]", "camber (deg)",
       true);
  plot("Toe vs axle roll angle (roll steer)", kRoll, "roll_angle [deg]", "roll angle (deg)", "toe_%s [deg]",
       "toe (deg)", true);
  out << "<h2>Steering</h2>\n";
  plot("Road-wheel steer angle vs steering input", kSteering, "input", "steering input (-)", "steer_%s [deg]",
       "steer angle (deg)", true);
  plot("Ackermann vs steering input", kSteering, "input", "steering input (-)", "ackermann [%]", "Ackermann (%)",
       false);
  plot("Caster vs steering input", kSteering, "input", "steering input (-)", "caster_%s [deg]", "caster (deg)", true);
  plot("Kingpin inclination vs steering input", kSteering, "input", "steering input (-)", "kpi_%s [deg]",
       "KPI (deg)", true);
  out << "<h2>Compliance (loads at the contact centres)</h2>\n";
  plot("Toe vs lateral force", kLateral, "input", "Fy per wheel (N)", "toe_%s [deg]", "toe (deg)", true);
  plot("Camber vs lateral force", kLateral, "input", "Fy per wheel (N)", "camber_%s [deg]", "camber (deg)", true);
  plot("Toe vs longitudinal force", kLongitudinal, "input", "Fx per wheel (N)", "toe_%s [deg]", "toe (deg)", true);
  plot("Toe vs aligning moment", kAligning, "input", "Mz per wheel (N m)", "toe_%s [deg]", "toe (deg)", true);
  out << "<p>Channels, units and signs: docs/cli.md. Written by motive suspension-rig.</p>\n</body></html>\n";
  return static_cast<bool>(out);
}

}  // namespace motive::cli::rig
