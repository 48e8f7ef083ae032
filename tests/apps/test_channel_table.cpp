// The run's CSV rows (apps/motive/channel_table.h): each value as an ostream
// with setprecision(max_digits10) writes it (libstdc++'s num_put, through
// printf's "%.17g": the reference, an implementation independent of
// std::to_chars), the values read back bit for bit, and the byte offsets
// truncate() returns at the rows' starts in the stream.
#include "channel_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using motive::cli::ChannelTable;

std::string reference_line(const std::vector<double>& row) {
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (std::size_t i = 0; i < row.size(); ++i) o << (i ? "," : "") << row[i];
  o << '\n';
  return o.str();
}

std::vector<double> tricky_values() {
  using L = std::numeric_limits<double>;
  // zeros of both signs, the subnormals, the extremes, the decimal
  // exponents where "%g" switches to and from its exponent form (1e-5,
  // 1e-4, 1e16, 1e17), the shortest and the longest digit strings
  std::vector<double> v{0.0, -0.0, L::denorm_min(), -L::denorm_min(), L::min(), L::max(), -L::max(),
                        L::epsilon(), 1e-5, 9.9999999999999991e-5, 1e-4, 1e16, 1e17, 99999999999999999.0,
                        0.1, 1.0 / 3, -2.0 / 3, 0.5, 1, -1, 123456789012345678.0, 6000, 12.000000000000002,
                        L::infinity(), -L::infinity(), std::nan(""), -std::nan("")};
  std::mt19937_64 rng(16);
  for (int k = 0; k < 2000; ++k) {
    // any bit pattern: every exponent and mantissa
    const std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    v.push_back(d);
  }
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int k = 0; k < 2000; ++k) v.push_back(u(rng));
  return v;
}

TEST(ChannelTable, RowsAreTheBytesOfAnOstreamAtMaxDigits10) {
  const std::vector<double> v = tricky_values();
  for (std::size_t first = 0; first < v.size(); first += 7) {
    const std::vector<double> row(v.begin() + first, v.begin() + std::min(v.size(), first + 7));
    std::string line;
    ChannelTable::format_row(row, line);
    ASSERT_EQ(line, reference_line(row)) << "row from value " << first;
  }
}

TEST(ChannelTable, FiniteValuesReadBackBitForBit) {
  for (double d : tricky_values()) {
    if (!std::isfinite(d)) continue;
    std::string line;
    ChannelTable::format_row({d}, line);
    const double back = std::strtod(line.c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&back, &d, sizeof d), 0) << line;
  }
}

TEST(ChannelTable, TheCsvIsTheHeaderThenTheRowsAndTruncateCutsAtARowStart) {
  std::ostringstream csv;
  const std::vector<std::vector<double>> rows{{0, 1.5, -2}, {0.02, 1e-7, 3.25e12}, {0.04, -0.0, 1.0 / 3}};
  std::string expected = "t,a,b\n";
  std::vector<long long> starts;
  {
    ChannelTable table({"t", "a", "b"}, csv);
    for (const auto& r : rows) {
      starts.push_back(static_cast<long long>(expected.size()));
      expected += reference_line(r);
      table.add_row(r);
    }
    EXPECT_EQ(table.num_rows(), rows.size());
    EXPECT_EQ(table.column("b"), (std::vector<double>{-2, 3.25e12, 1.0 / 3}));
    EXPECT_EQ(csv.str(), expected);  // truncate() flushes what is pending
    // the file is cut where the first row dropped starts
    EXPECT_EQ(table.truncate(3), static_cast<long long>(expected.size()));
    EXPECT_EQ(table.truncate(1), starts[1]);
    EXPECT_EQ(table.num_rows(), 1u);
  }
  EXPECT_EQ(csv.str().substr(0, starts[1]), "t,a,b\n0,1.5,-2\n");
}

}  // namespace
