#include "scm_output.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <vector>

namespace motive::plugins::scm {

namespace {

struct Entry {
  int i, j;
  SoilNode n;
};

std::vector<Entry> sorted_nodes(const SoilGrid& soil) {
  std::vector<Entry> out;
  out.reserve(soil.num_stored_nodes());
  soil.for_each_node([&](int i, int j, const SoilNode& n) { out.push_back({i, j, n}); });
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
  return out;
}

double value_of(const NodeSample& n, Field field) {
  switch (field) {
    case Field::Sinkage: return n.sinkage;
    case Field::Height: return -n.sinkage;
    case Field::Pressure: return n.pressure;
    case Field::PeakPressure: return n.peak_pressure;
    case Field::Footprint: return 1;
  }
  return 0;
}

const char* field_name(Field field) {
  switch (field) {
    case Field::Sinkage: return "sinkage";
    case Field::Height: return "height";
    case Field::Pressure: return "pressure";
    case Field::PeakPressure: return "peak_pressure";
    case Field::Footprint: return "footprint";
  }
  return "";
}

const char* field_title(Field field) {
  switch (field) {
    case Field::Sinkage: return "SCM sinkage below the undisturbed surface";
    case Field::Height: return "SCM surface height relative to the undisturbed surface";
    case Field::Pressure: return "SCM normal pressure at the last step";
    case Field::PeakPressure: return "SCM largest normal pressure of the run";
    case Field::Footprint: return "SCM footprint (nodes touched during the run)";
  }
  return "";
}

const char* field_unit(Field field) {
  if (field == Field::Pressure || field == Field::PeakPressure) return "Pa";
  return field == Field::Footprint ? "-" : "m";
}

std::string text_of(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

}  // namespace

std::vector<NodeSample> node_samples(const SoilGrid& soil) {
  const double z0 = soil.params().center_W.z();
  std::vector<NodeSample> out;
  out.reserve(soil.num_stored_nodes());
  // straight from the map (24 bytes a node, not a sorted copy of the nodes)
  soil.for_each_node([&](int i, int j, const SoilNode& n) { out.push_back({i, j, z0 - n.level, n.pressure, n.peak_pressure}); });
  std::sort(out.begin(), out.end(),
            [](const NodeSample& a, const NodeSample& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
  return out;
}

FieldRaster rasterize(std::span<const NodeSample> nodes, Field field, int max_side) {
  FieldRaster r;
  int i1 = 0, j1 = 0;
  if (!nodes.empty()) {
    r.i0 = r.j0 = INT_MAX, i1 = j1 = INT_MIN;
    for (const NodeSample& n : nodes)
      r.i0 = std::min(r.i0, n.i), i1 = std::max(i1, n.i), r.j0 = std::min(r.j0, n.j), j1 = std::max(j1, n.j);
  }
  // the smallest block that fits the longer side into max_side pixels
  const long ni = static_cast<long>(i1) - r.i0 + 1, nj = static_cast<long>(j1) - r.j0 + 1;
  const long side = std::max(1, max_side);
  r.block = static_cast<int>(std::max(1L, (std::max(ni, nj) + side - 1) / side));
  r.width = static_cast<int>((ni + r.block - 1) / r.block);
  r.height = static_cast<int>((nj + r.block - 1) / r.block);
  r.values.assign(static_cast<std::size_t>(r.width) * r.height, 0.0f);
  r.stored.assign(r.values.size(), 0);
  for (const NodeSample& n : nodes) {
    const int col = (n.i - r.i0) / r.block, row = r.height - 1 - (n.j - r.j0) / r.block;
    const std::size_t at = static_cast<std::size_t>(row) * r.width + col;
    const double v = value_of(n, field);
    // the block shows its value of largest magnitude: ruts and rims stay visible
    if (r.stored[at] == 0 || std::abs(v) > std::abs(r.values[at])) r.values[at] = static_cast<float>(v);
    ++r.stored[at];
    r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
  }
  if (field == Field::Footprint) r.lo = 0, r.hi = 1;
  return r;
}

Image render(const FieldRaster& r, Field field) {
  if (field == Field::Footprint) {
    Image image(r.width, r.height, 1, 0);
    for (std::size_t k = 0; k < r.stored.size(); ++k) image.pixels[k] = r.stored[k] > 0 ? 255 : 0;
    return image;
  }
  Image image(r.width, r.height, 3, 255);
  const double span = r.hi - r.lo;
  for (int row = 0; row < r.height; ++row)
    for (int col = 0; col < r.width; ++col) {
      const Rgb c = colour_of(span > 0 ? (r.value(col, row) - r.lo) / span : 0.0);
      std::uint8_t* p = image.at(col, row);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
  return image;
}

std::vector<std::string> write_field_files(std::span<const NodeSample> nodes, const GridFrame& frame,
                                           const std::string& prefix, int max_side) {
  std::vector<std::string> problems;
  for (Field field : {Field::Sinkage, Field::Height, Field::Pressure, Field::PeakPressure, Field::Footprint}) {
    const FieldRaster r = rasterize(nodes, field, max_side);
    const std::string png = prefix + "_" + field_name(field) + ".png";
    const double x0 = frame.x_min + r.i0 * frame.spacing, y0 = frame.y_min + r.j0 * frame.spacing;
    const double extent = r.block * frame.spacing;  // m per pixel
    long stored = 0;
    for (std::uint32_t s : r.stored) stored += s;
    const std::vector<PngText> text = {
        {"Title", field_title(field)},
        {"Software", "Motive SCMTerrain"},
        {"Unit", field_unit(field)},
        {"Scale Min", text_of(r.lo)},
        {"Scale Max", text_of(r.hi)},
        {"Colour Map", field == Field::Footprint
                           ? "gray: 255 where a node is stored, 0 elsewhere"
                           : "piecewise linear sRGB, Scale Min to Scale Max: #ffffff, #fade78, #e8882a, #a03020, #300c20"},
        {"Lower Left Node", std::to_string(r.i0) + " " + std::to_string(r.j0)},
        {"Lower Left [m]", text_of(x0) + " " + text_of(y0)},
        {"Node Spacing [m]", text_of(frame.spacing)},
        {"Nodes Per Pixel", std::to_string(r.block) + " x " + std::to_string(r.block)},
        {"Stored Nodes", std::to_string(stored)},
    };
    if (std::string e = write_png(png, render(r, field), text); !e.empty()) problems.push_back(e);
    if (field == Field::Footprint) continue;
    // the overview names the PNG relative to itself: both sit in one folder
    Legend legend{field_title(field), field_unit(field), r.lo, r.hi, x0 - frame.spacing / 2,
                  x0 + r.width * extent - frame.spacing / 2, y0 - frame.spacing / 2,
                  y0 + r.height * extent - frame.spacing / 2};
    const std::string svg = prefix + "_" + field_name(field) + ".svg";
    if (std::string e = write_overview_svg(svg, std::filesystem::path(png).filename().string(), r.width, r.height,
                                           legend);
        !e.empty())
      problems.push_back(e);
  }
  return problems;
}

std::vector<std::string> write_output_files(const SoilGrid& soil) {
  const Params& p = soil.params();
  std::vector<std::string> problems;
  if (!p.sinkage_file.empty() && !write_sinkage_csv(soil, p.sinkage_file))
    problems.push_back("cannot write '" + p.sinkage_file + "'");
  if (!p.sinkage_image.empty() && !write_sinkage_pgm(soil, p.sinkage_image))
    problems.push_back("cannot write '" + p.sinkage_image + "'");
  if (p.output_prefix.empty()) return problems;
  if (const std::filesystem::path dir = std::filesystem::path(p.output_prefix).parent_path(); !dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
  }
  const std::string csv = p.output_prefix + "_sinkage.csv";
  if (!write_sinkage_csv(soil, csv)) problems.push_back("cannot write '" + csv + "'");
  const GridFrame frame{soil.x_of(0), soil.y_of(0), p.spacing};
  const std::vector<NodeSample> nodes = node_samples(soil);
  for (std::string& e : write_field_files(nodes, frame, p.output_prefix, p.image_max_side))
    problems.push_back(std::move(e));
  return problems;
}

bool write_sinkage_csv(const SoilGrid& soil, const std::string& path) {
  std::ofstream f(path);
  if (!f) return false;
  const double z0 = soil.params().center_W.z();
  f << "i,j,x [m],y [m],sinkage [m],plastic sinkage [m],pressure [Pa]\n";
  f.precision(9);
  for (const Entry& e : sorted_nodes(soil))
    f << e.i << ',' << e.j << ',' << soil.x_of(e.i) << ',' << soil.y_of(e.j) << ',' << z0 - e.n.level << ','
      << e.n.plastic_sinkage << ',' << e.n.pressure << '\n';
  return static_cast<bool>(f);
}

bool write_sinkage_pgm(const SoilGrid& soil, const std::string& path) {
  const std::vector<Entry> nodes = sorted_nodes(soil);
  int i0 = INT_MAX, i1 = INT_MIN, j0 = INT_MAX, j1 = INT_MIN;
  double deepest = 0;
  const double z0 = soil.params().center_W.z();
  for (const Entry& e : nodes) {
    i0 = std::min(i0, e.i), i1 = std::max(i1, e.i), j0 = std::min(j0, e.j), j1 = std::max(j1, e.j);
    deepest = std::max(deepest, z0 - e.n.level);
  }
  if (nodes.empty()) i0 = i1 = j0 = j1 = 0;
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h, 255);
  for (const Entry& e : nodes) {
    const double s = deepest > 0 ? std::clamp((z0 - e.n.level) / deepest, 0.0, 1.0) : 0.0;
    // row 0 of the image is the largest y
    pixels[static_cast<std::size_t>(j1 - e.j) * w + (e.i - i0)] = static_cast<unsigned char>(std::lround(255 * (1 - s)));
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) return false;
  f << "P5\n# SCM sinkage: white 0 m, black " << deepest << " m; node (" << i0 << ", " << j0
    << ") at the lower left\n" << w << ' ' << h << "\n255\n";
  f.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
  return static_cast<bool>(f);
}

}  // namespace motive::plugins::scm
