// Time and peak memory of reading one large config file (issue 17: a 20 MB
// file of ordinary content in under 1 s, peak memory under 10 times its
// size).  Not Google Benchmark: peak memory needs one process per file.
//
//   bench_config_reader ordinary|curve [MB] [repeats]
//
// "ordinary": copies of a suspension-like object (names, vectors, numbers, a
// short curve, comments); "curve": one spring curve of [x, y] points on one
// line.  Prints the file's size, each read's wall time, and the growth of the
// peak resident set (getrusage ru_maxrss) over the reads, per file byte.
// The machine is shared: timings are noisy; take the minimum of the repeats.
// Also prints the number of values and the peak bytes per value: with
// ~12 file bytes per value in "ordinary" content, the 10x target means
// ~110 bytes per value for the whole tree.
//
// Measured (shared 2-core machine, best of 3, ordinary 20): before issue 17,
// 21.2 x the file, 258 bytes per value, 0.48 s (a 160-byte value holding its
// JSON pointer as a string); after, 6.8 x, 83 bytes per value, 0.28 s (a
// 72-byte value, pointers built on demand from a per-file path table, keys
// interned).  "curve 20": 33.6 x before, 12.9 x after.
#include "motive/registry/config_reader.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

const char* kOrdinary = R"({
    // a suspension, as Chrono's files write one
    "Name": "Front suspension copy",
    "Type": "Suspension",
    "Template": "DoubleWishbone",
    "Spindle": {"Mass": 0.0, "COM": [-0.040, 0.910, -0.026], "Inertia": [0.04, 0.04, 0.04], "Radius": 0.15, "Width": 0.06},
    "Upright": {"Mass": 5.0, "COM": [-0.040, 0.910, -0.026], "Moments of Inertia": [0.5, 0.5, 0.5], "Products of Inertia": [0, 0, 0], "Radius": 0.025},
    "Upper Control Arm": {"Mass": 5.0, "COM": [-0.160, 0.650, 0.101], "Moments of Inertia": [0.2, 0.2, 0.2],
                          "Products of Inertia": [0, 0, 0], "Radius": 0.02, "Location Chassis Front": [0.033, 0.546, 0.126],
                          "Location Chassis Back": [-0.187, 0.581, 0.134], "Location Upright": [-0.100, 0.862, 0.106]},
    "Spring": {"Location Chassis": [-0.100, 0.593, 0.218], "Location Arm": [-0.100, 0.710, -0.127], "Free Length": 0.339,
               "Curve Data": [[-0.2, -36000], [-0.1, -18000], [0.0, 0.0], [0.1, 18000], [0.2, 36000]]},
    "Shock": {"Location Chassis": [-0.100, 0.593, 0.218], "Location Arm": [-0.100, 0.710, -0.127], "Damping Coefficient": 22000},
    "Axle": {"Inertia": 0.4}
  })";

std::string make_text(const std::string& kind, std::size_t bytes) {
  std::string text;
  text.reserve(bytes + 4096);
  if (kind == "curve") {
    text = "{\"Name\": \"long curve\", \"Type\": \"Suspension\", \"Spring Curve Data\": [";
    char buf[64];
    for (long i = 0; text.size() < bytes; ++i) {
      std::snprintf(buf, sizeof buf, "%s[%.6f, %.4f]", i ? ", " : "", i * 1e-6, 1000.0 + i * 0.5);
      text += buf;
    }
    text += "]}\n";
  } else {
    text = "{\"Name\": \"many copies\", \"Copies\": [\n  ";
    for (bool first = true; text.size() < bytes; first = false) {
      if (!first) text += ",\n  ";
      text += kOrdinary;
    }
    text += "\n]}\n";
  }
  return text;
}

// values in the tree (every scalar, array and object), for the cost per value
std::size_t count_values(const motive::ConfigValue& v) {
  std::size_t n = 1;
  for (const motive::ConfigValue& e : v.elements()) n += count_values(e);
  for (const auto& m : v.members()) n += count_values(m.second);
  return n;
}

long peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// user + system time of this process: less disturbed by other processes
// than wall time on a loaded machine
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string kind = argc > 1 ? argv[1] : "ordinary";
  const double mb = argc > 2 ? std::atof(argv[2]) : 20;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const auto path = std::filesystem::temp_directory_path() / ("motive_bench_config_" + kind + ".json");
  {
    std::string text = make_text(kind, static_cast<std::size_t>(mb * (1 << 20)));
    std::ofstream(path, std::ios::binary) << text;
  }  // the generator's copy is freed before the baseline
  const double size = static_cast<double>(std::filesystem::file_size(path));
  const long base_kb = peak_kb();
  std::printf("%s: %.1f MB\n", kind.c_str(), size / (1 << 20));
  double best = 1e30, best_cpu = 1e30;
  std::size_t values = 0;
  for (int r = 0; r < repeats; ++r) {
    motive::Diagnostics d;
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const auto root = motive::read_config_file(path, path.filename().string(), d);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double c = cpu_seconds() - c0;
    if (!root) {
      std::fprintf(stderr, "%s", d.to_string().c_str());
      return 1;
    }
    values = count_values(*root);
    best = std::min(best, s);
    best_cpu = std::min(best_cpu, c);
    std::printf("  read %d: %.3f s wall, %.3f s cpu\n", r + 1, s, c);
  }
  const double grown = (peak_kb() - base_kb) * 1024.0;
  std::printf("  best %.3f s wall, %.3f s cpu; peak resident set grew %.1f MB = %.1f x the file\n", best, best_cpu,
              grown / (1 << 20), grown / size);
  // where the memory goes: the tree's values against the text they come from
  std::printf("  %zu values, %.1f file bytes per value; sizeof(ConfigValue) %zu bytes; peak %.0f bytes per value\n",
              values, size / values, sizeof(motive::ConfigValue), grown / values);
  std::filesystem::remove(path);
  return 0;
}
