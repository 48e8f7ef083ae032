// Images of scalar fields on a grid: a colour map, PNG files (libpng) with
// the colour scale in their text chunks, and an SVG overview that shows a PNG
// next to its colour bar.  Knows nothing of soil; scm_output.cpp feeds it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace motive::plugins::scm {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// The colour map of all field images: piecewise linear in sRGB between the
// stops of colour_map_stops(), from white (t = 0, the undisturbed value)
// through yellow (#fade78), orange (#e8882a) and red-brown (#a03020) to a
// dark brown (#300c20, t = 1) at t = 0, 1/4, 1/2, 3/4, 1; no channel rises
// from stop to stop, so the luminance falls monotonically (also after
// rounding) and a gray-scale print keeps the order.
// t is clamped to [0, 1]; NaN gives t = 0.
Rgb colour_of(double t) noexcept;

struct ColourStop {
  double t;
  Rgb colour;
};
std::span<const ColourStop> colour_map_stops() noexcept;

// An 8-bit image, row 0 at the top, channels 1 (gray) or 3 (RGB), pixels
// row by row.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h, int c, std::uint8_t fill) : width(w), height(h), channels(c),
      pixels(static_cast<std::size_t>(w) * h * c, fill) {}
  std::uint8_t* at(int col, int row) noexcept {
    return &pixels[(static_cast<std::size_t>(row) * width + col) * channels];
  }
};

// One tEXt chunk of a PNG (keyword of 1 to 79 Latin-1 characters).
struct PngText {
  std::string key;
  std::string text;
};

// Writes the image as an 8-bit PNG (gray or RGB) with the text chunks.
// Returns "" on success, else what went wrong (libpng's message or the
// file that cannot be opened).
std::string write_png(const std::string& path, const Image& image, std::span<const PngText> text);

// What an SVG overview shows next to its image.
struct Legend {
  std::string title;   // "SCM sinkage"
  std::string unit;    // "m"
  double lo = 0, hi = 1;  // the values at the ends of the colour map
  // world extent of the image, m: x to the right, y up
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
};

// An SVG page with the PNG `image_href` (a path relative to the SVG, usually
// its file name) drawn at most 800 px wide, a colour bar with the scale of
// the legend and the world extent of the image.  Returns "" or the problem.
std::string write_overview_svg(const std::string& path, const std::string& image_href, int image_width,
                               int image_height, const Legend& legend);

}  // namespace motive::plugins::scm
