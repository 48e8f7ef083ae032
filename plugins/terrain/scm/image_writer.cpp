#include "image_writer.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace motive::plugins::scm {

namespace {

// every channel falls (or stays) from stop to stop, so the luminance falls
// monotonically even after rounding to 8 bits
constexpr ColourStop kStops[] = {
    {0.00, {255, 255, 255}}, {0.25, {250, 222, 120}}, {0.50, {232, 136, 42}},
    {0.75, {160, 48, 32}},   {1.00, {48, 12, 32}},
};

// libpng reports errors through a callback that must not return: it keeps
// the message and jumps back to write_png's setjmp.
struct PngError {
  std::jmp_buf jump;
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", message ? message : "libpng error");
  std::longjmp(e->jump, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// Only plain data lives in this function: longjmp skips no destructor.
bool write_png_file(std::FILE* file, const Image& image, png_text* text, int num_text, PngError& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (!png) {
    std::snprintf(error.message, sizeof error.message, "cannot create the PNG writer");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(error.jump)) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    if (!error.message[0]) std::snprintf(error.message, sizeof error.message, "cannot create the PNG header");
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               image.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (num_text > 0) png_set_text(png, info, text, num_text);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * image.channels;
  for (int row = 0; row < image.height; ++row)
    png_write_row(png, const_cast<png_bytep>(image.pixels.data() + row * stride));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string hex(const Rgb& c) {
  char out[8];
  std::snprintf(out, sizeof out, "#%02x%02x%02x", c.r, c.g, c.b);
  return out;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

std::span<const ColourStop> colour_map_stops() noexcept { return kStops; }

Rgb colour_of(double t) noexcept {
  if (!(t > 0)) return kStops[0].colour;
  if (t >= 1) return std::end(kStops)[-1].colour;
  std::size_t k = 1;
  while (kStops[k].t < t) ++k;
  const ColourStop& a = kStops[k - 1];
  const ColourStop& b = kStops[k];
  const double u = (t - a.t) / (b.t - a.t);
  auto mix = [u](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + u * (static_cast<double>(y) - x)));
  };
  return {mix(a.colour.r, b.colour.r), mix(a.colour.g, b.colour.g), mix(a.colour.b, b.colour.b)};
}

std::string write_png(const std::string& path, const Image& image, std::span<const PngText> text) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3) ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    return "'" + path + "': not a valid 8-bit gray or RGB image";
  std::vector<png_text> chunks(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    chunks[k] = png_text{};
    chunks[k].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[k].key = const_cast<char*>(text[k].key.c_str());
    chunks[k].text = const_cast<char*>(text[k].text.c_str());
    chunks[k].text_length = text[k].text.size();
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return "cannot open '" + path + "' for writing";
  PngError error;
  const bool ok = write_png_file(file, image, chunks.data(), static_cast<int>(chunks.size()), error);
  const bool closed = std::fclose(file) == 0;
  if (!ok) return "'" + path + "': " + error.message;
  if (!closed) return "cannot write '" + path + "'";
  return "";
}

std::string write_overview_svg(const std::string& path, const std::string& image_href, int image_width,
                               int image_height, const Legend& legend) {
  // the image scaled to at most 800 x 800 px, the colour bar to its right
  const double scale = 800.0 / std::max({image_width, image_height, 1});
  const double w = std::max(1.0, image_width * scale), h = std::max(1.0, image_height * scale);
  const double margin = 40, bar_x = margin + w + 30, bar_w = 24, bar_h = std::max(h, 200.0);
  const double page_w = bar_x + bar_w + 140, page_h = margin + bar_h + 70;
  std::ofstream f(path);
  if (!f) return "cannot open '" + path + "' for writing";
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" << page_w
    << "\" height=\"" << page_h << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
    << "<text x=\"" << margin << "\" y=\"24\" font-size=\"16\">" << xml_escaped(legend.title) << " ["
    << xml_escaped(legend.unit) << "]</text>\n"
    << "<image x=\"" << margin << "\" y=\"" << margin << "\" width=\"" << w << "\" height=\"" << h
    << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"" << xml_escaped(image_href)
    << "\" xlink:href=\"" << xml_escaped(image_href) << "\"/>\n"
    << "<rect x=\"" << margin << "\" y=\"" << margin << "\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"none\" stroke=\"#444\"/>\n";
  // world extent of the image (the y labels run upwards from the lower and
  // to the upper corner)
  f << "<text x=\"" << margin << "\" y=\"" << margin + h + 18 << "\">x " << number_text(legend.x_min) << " m</text>\n"
    << "<text x=\"" << margin + w << "\" y=\"" << margin + h + 18 << "\" text-anchor=\"end\">x "
    << number_text(legend.x_max) << " m</text>\n"
    << "<text x=\"" << margin - 4 << "\" y=\"" << margin + h << "\" text-anchor=\"start\" transform=\"rotate(-90 "
    << margin - 4 << ' ' << margin + h << ")\" dy=\"-4\">y " << number_text(legend.y_min) << " m</text>\n"
    << "<text x=\"" << margin - 4 << "\" y=\"" << margin << "\" text-anchor=\"end\" transform=\"rotate(-90 "
    << margin - 4 << ' ' << margin << ")\" dy=\"-4\">y " << number_text(legend.y_max) << " m</text>\n";
  // colour bar: the map is linear between its stops, so a gradient through
  // the stops draws it exactly; hi at the top
  f << "<defs><linearGradient id=\"map\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (const ColourStop& s : colour_map_stops()) f << "<stop offset=\"" << s.t << "\" stop-color=\"" << hex(s.colour) << "\"/>";
  f << "</linearGradient></defs>\n"
    << "<rect x=\"" << bar_x << "\" y=\"" << margin << "\" width=\"" << bar_w << "\" height=\"" << bar_h
    << "\" fill=\"url(#map)\" stroke=\"#444\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0, y = margin + bar_h * (1 - t);
    f << "<line x1=\"" << bar_x + bar_w << "\" y1=\"" << y << "\" x2=\"" << bar_x + bar_w + 6 << "\" y2=\"" << y
      << "\" stroke=\"#444\"/><text x=\"" << bar_x + bar_w + 9 << "\" y=\"" << y + 4 << "\">"
      << number_text(legend.lo + t * (legend.hi - legend.lo)) << ' ' << xml_escaped(legend.unit) << "</text>\n";
  }
  f << "</svg>\n";
  return f ? "" : "cannot write '" + path + "'";
}

}  // namespace motive::plugins::scm
