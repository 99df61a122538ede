// A recording in memory, and the `csv` format of docs/interfaces (comma-separated, `#` comments,
// one header row). Recognised numeric columns: t (s), gx gy gz (rad/s), ax ay az (m/s^2),
// temp (deg C), counter (integer sample counter, io/readers/time_base.hpp), the simulator's truth columns
// true_gx..true_az (rad/s, m/s^2) and true_heading (rad). `label` is a text column. Every other column is
// kept verbatim as text, never an error. Comment lines of the form "# key=value" (or "# imucal key=value")
// become metadata.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/row_lines.hpp"

namespace imucal::host {

struct Recording {
  std::string source;                                    // file name, for messages
  std::vector<std::string> column_order;                 // header order as read (or to write)
  std::map<std::string, std::vector<double>> numeric;    // recognised numeric columns
  std::map<std::string, std::vector<std::string>> text;  // label and unknown columns, verbatim
  std::map<std::string, std::string> metadata;
  RowLines line;                          // source line number of each row (1-based)
  std::size_t header_line = 0;            // line of the header row (0: not read from a file)
  std::set<std::string> float32_columns;  // written with float32 shortest digits (runtime outputs)

  std::size_t rows() const;
  bool has(const std::string& name) const { return numeric.count(name) != 0; }
  const std::vector<double>& col(const std::string& name) const;  // throws InputError if absent
  std::vector<double>& col(const std::string& name);
  std::size_t line_of(std::size_t row) const { return row < line.size() ? line[row] : 0; }
  // Throws InputError naming the file when a column is missing.
  void require(const std::vector<std::string>& names) const;
  // A metadata value ("# key=value" line), or `fallback` when the recording has none.
  std::string metadata_or(const std::string& key, const std::string& fallback) const {
    auto it = metadata.find(key);
    return it == metadata.end() ? fallback : it->second;
  }
  // Adds (or replaces) a numeric column at the end of the column order.
  void set_numeric(const std::string& name, std::vector<double> values);
};

bool is_numeric_column(const std::string& name);

struct CsvReadOptions {
  bool allow_non_finite = false;  // NaN / inf accepted in numeric columns (e.g. for `apply`)
  bool require_increasing_time = true;
  // Files from this size are read on two threads when IMUCAL_THREADS (or the cores) allows
  // (io/csv_second_half.hpp); the result is the same either way. Tests set it small.
  std::size_t split_min_bytes = std::size_t{32} << 20;
};

// Reads the csv format; throws InputError("FILE:LINE: ...") on any defect (io/csv_read.cpp: the
// file in large blocks, numbers parsed in place).
Recording read_csv(const std::string& path, const CsvReadOptions& opt = {});

// Shortest decimal text that reads back to exactly the same double.
std::string format_number(double v);
// Shortest decimal text that reads back to the same float32 (v is rounded to float first).
std::string format_float32(double v);

// Writes a recording as csv (header in column_order, metadata as "# key=value" lines first),
// atomically.
void write_csv(const std::string& path, const Recording& rec);
std::string to_csv(const Recording& rec);

}  // namespace imucal::host
