#include "channel_table.h"

#include <charconv>
#include <limits>
#include <system_error>

namespace motive::cli {

ChannelTable::ChannelTable(std::vector<std::string> names, std::ostream& csv) : names_(std::move(names)), csv_(&csv) {
  for (std::size_t i = 0; i < names_.size(); ++i) *csv_ << (i ? "," : "") << names_[i];
  *csv_ << '\n' << std::flush;
  // the rows' offsets are counted from here: tellp() flushed the stream
  // (a write and an lseek for every row, most of the output's cost)
  written_ = static_cast<long long>(csv_->tellp());
}

ChannelTable::ChannelTable(std::vector<std::string> names) : names_(std::move(names)) {}

void ChannelTable::add_row(const std::vector<double>& row) {
  rows_.push_back(row);
  if (!csv_) return;
  row_offsets_.push_back(written_);
  format_row(row, line_);
  csv_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
  written_ += static_cast<long long>(line_.size());
  if (rows_.size() % kFlushEvery == 0) csv_->flush();
}

// "%.17g" for each value, which std::to_chars's general format with a
// precision is specified to give (C++20 [charconv.to.chars]): the bytes an
// ostream with setprecision(max_digits10) wrote, at a fraction of its cost;
// 17 significant digits read back as the same double
void ChannelTable::format_row(const std::vector<double>& row, std::string& line) {
  constexpr int kDigits = std::numeric_limits<double>::max_digits10;
  line.clear();
  char buf[32];  // "-1.2345678901234567e-308" is 24
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) line.push_back(',');
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, row[i], std::chars_format::general, kDigits);
    line.append(buf, r.ptr);
  }
  line.push_back('\n');
}

long long ChannelTable::truncate(std::size_t rows) {
  if (rows < rows_.size()) rows_.resize(rows);
  if (!csv_) return -1;
  csv_->flush();
  const long long end = rows < row_offsets_.size() ? row_offsets_[rows] : written_;
  if (rows < row_offsets_.size()) row_offsets_.resize(rows);
  return end;
}

std::vector<double> ChannelTable::column(const std::string& name) const {
  std::vector<double> c;
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) {
      c.reserve(rows_.size());
      for (const auto& r : rows_) c.push_back(r[i]);
    }
  return c;
}

}  // namespace motive::cli
