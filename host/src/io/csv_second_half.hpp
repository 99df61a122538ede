// The csv reader on two cores (io/csv_read.cpp): while the calling thread reads the file up to a
// line start near its middle, a worker parses the rest from there with the same fast path
// (RowParser::plain_rows, the same doubles bit for bit) into columns of its own, and stops at the
// first line that path does not take (a comment, a blank, nan, a defect: the calling thread then
// reads on from that line with the general path and its messages, exactly as on one thread). The
// worker's rows are then appended to the recording's columns and its memory released as they are
// copied, so the peak stays near the data (no second copy of half the file).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/csv_row_parser.hpp"

namespace imucal::host::csv_detail {

struct SecondHalf {
  std::vector<std::vector<double>> cols;  // one per header column: the worker's rows
  std::size_t rows = 0;                   // rows taken, one line each
  std::uint64_t stop = 0;                 // file offset of the first line not taken
  double first_t = 0.0, last_t = 0.0;     // the t of its first and last row (when there is a t)
};

// The offset just after the first '\n' at or after `from`, or 0 when none is within 1 MiB (a file
// of very long lines: read on one thread) or the file cannot be read there.
std::uint64_t line_start_after(int fd, std::uint64_t from, std::uint64_t file_bytes);

// Parses rows from `begin` (a line start) towards `file_bytes`, as plain_rows would with a parser
// of `layout`'s header, into `out`; stops at the first line it does not take, at the end of the
// file, or when `cancel` is set (checked every 4 MiB block). `rows_hint`: rows to reserve.
void parse_second_half(int fd, std::uint64_t begin, std::uint64_t file_bytes, const Columns& layout,
                       const std::string& path, const CsvReadOptions& opt, std::size_t rows_hint,
                       const std::atomic<bool>& cancel, SecondHalf& out);

// Appends out's rows to the numeric columns of `c`, releasing out's pages as they are copied.
void append_second_half(SecondHalf& out, const Columns& c);

}  // namespace imucal::host::csv_detail
