// The run's output channels: written to CSV row by row as the run goes,
// flushed every second of output rows and at the end (so a failed or
// killed run leaves a readable file), and kept in memory for the report.
#pragma once

#include "motive/kernel/types.h"

#include <ostream>
#include <string>
#include <vector>

namespace motive::cli {

class ChannelTable {
 public:
  ChannelTable(std::vector<std::string> names, std::ostream& csv);
  // Rows in memory only (`motive run --output run.h5` without --csv).
  explicit ChannelTable(std::vector<std::string> names);
  // One row, in the order of the names.
  void add_row(const std::vector<double>& row);
  ~ChannelTable() {
    if (csv_) csv_->flush();
  }
  // Keeps the first `rows` rows; returns the CSV's length in bytes up to
  // them (flushed), for the caller to cut the file there, or -1 without CSV.
  long long truncate(std::size_t rows);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t num_rows() const { return rows_.size(); }
  // The column of `name`, or an empty one when there is none.
  std::vector<double> column(const std::string& name) const;
  // One CSV line of `row` (comma-separated, '\n'-terminated), each value
  // with max_digits10 significant digits as printf's "%.17g" writes it.
  static void format_row(const std::vector<double>& row, std::string& line);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
  std::ostream* csv_ = nullptr;
  std::vector<long long> row_offsets_;  // where each row starts in the CSV
  long long written_ = 0;               // bytes of the CSV so far
  std::string line_;                    // the row being written
  static constexpr std::size_t kFlushEvery = 50;  // rows
};

}  // namespace motive::cli
