#include "channel_table.h"

#include <iomanip>
#include <limits>

namespace motive::cli {

ChannelTable::ChannelTable(std::vector<std::string> names, std::ostream& csv) : names_(std::move(names)), csv_(&csv) {
  for (std::size_t i = 0; i < names_.size(); ++i) *csv_ << (i ? "," : "") << names_[i];
  *csv_ << '\n' << std::flush;
  // enough digits that a CSV read back gives the same doubles
  *csv_ << std::setprecision(std::numeric_limits<double>::max_digits10);
}

ChannelTable::ChannelTable(std::vector<std::string> names) : names_(std::move(names)) {}

void ChannelTable::add_row(const std::vector<double>& row) {
  rows_.push_back(row);
  if (!csv_) return;
  row_offsets_.push_back(static_cast<long long>(csv_->tellp()));
  for (std::size_t i = 0; i < row.size(); ++i) *csv_ << (i ? "," : "") << row[i];
  *csv_ << '\n';
  if (rows_.size() % kFlushEvery == 0) csv_->flush();
}

long long ChannelTable::truncate(std::size_t rows) {
  if (rows < rows_.size()) rows_.resize(rows);
  if (!csv_) return -1;
  csv_->flush();
  const long long end = rows < row_offsets_.size() ? row_offsets_[rows] : static_cast<long long>(csv_->tellp());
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
