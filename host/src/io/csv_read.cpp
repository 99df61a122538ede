// The csv reader of io/recording.hpp (read_csv), built for recordings of 10^7 rows and more:
// the file is read in blocks of 4 MiB (no line is copied into a string), each numeric field is
// parsed in place by fast_float (correctly rounded, the same double as std::from_chars), the
// numeric columns are reserved from the file size and the first block's mean line length (so a
// column does not grow by doubling: peak memory stays near the data), and the source line of each
// row is kept as runs (io/row_lines.hpp). Rows of plain decimals (every field "[-]D+[.D*][e..]",
// no blanks, in a file of numeric columns) are parsed straight from the block into the columns
// (io/plain_decimal.hpp; RowParser::plain_rows), with no line split first; any other line, and
// the first line the fast path does not take, goes through the general per-line path. Every
// defect is still an InputError naming the file, the line, the column and the text found. A file
// of 32 MiB or more is read on two threads where IMUCAL_THREADS (or the cores) allows: a worker
// parses from a line start near the middle with the same fast path (io/csv_second_half.hpp), and
// the result -- every value, line and message -- is the one a single thread gives.
//
// Syntax (docs/interfaces.md 2.1): `#` comment lines ("# key=value" -> metadata), blank lines
// skipped, one header row, then one row per line with as many comma-separated fields as the
// header (or as the header's fields with trailing empty names); fields are trimmed of spaces,
// tabs and CR; a UTF-8 byte-order mark on line 1 is skipped. Numbers: decimal or exponent
// notation, an optional leading '+', nan / inf / infinity in any case; beyond the range of a
// double is refused by name; below it reads as 0 (or a subnormal).
#include <fast_float/fast_float.h>
#include <sys/mman.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <set>
#include <string_view>
#include <thread>

#include "io/channels.hpp"
#include "io/csv_row_parser.hpp"
#include "io/csv_second_half.hpp"
#include "io/errors.hpp"
#include "io/huge_pages.hpp"
#include "io/readers/text_lines.hpp"
#include "io/recording.hpp"
#include "io/worker_threads.hpp"

namespace imucal::host {
namespace {

using csv_detail::blank;
using csv_detail::Columns;
using csv_detail::kBlockBytes;
using csv_detail::kPadBytes;
using csv_detail::RowParser;

using readers::trim_view;  // blanks, tabs and CR off both ends

std::vector<std::string> split_commas(std::string_view line) {
  std::vector<std::string> out;
  for (;;) {
    const std::size_t comma = line.find(',');
    out.emplace_back(trim_view(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return out;
}

void parse_metadata(std::string_view comment, std::map<std::string, std::string>& meta) {
  std::string_view body = trim_view(comment);
  if (body.substr(0, 7) == "imucal ") body = trim_view(body.substr(7));
  const std::size_t eq = body.find('=');
  if (eq == std::string_view::npos || eq == 0) return;
  const std::string_view key = trim_view(body.substr(0, eq));
  if (key.find(' ') != std::string_view::npos) return;
  meta[std::string(key)] = std::string(trim_view(body.substr(eq + 1)));
}

// The file as lines, read block by block; a line longer than a block grows the buffer. A regular
// file shorter than a block gets a buffer of its size (+1 byte to see the end), not 4 MiB. The
// buffered bytes are followed by kPadBytes zero bytes, so parse_plain_decimal may read past them.
class LineSource {
 public:
  LineSource(std::FILE* f, std::size_t file_bytes)
      : f_(f),
        cap_(file_bytes > 0 ? std::min(kBlockBytes, file_bytes + 1) : kBlockBytes),
        buf_(cap_ + kPadBytes, '\0') {}
  // The next line without its '\n'; false at the end of the file.
  bool next(std::string_view& line) {
    for (;;) {
      if (const void* nl = std::memchr(buf_.data() + begin_, '\n', end_ - begin_)) {
        const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.data());
        line = std::string_view(buf_.data() + begin_, at - begin_);
        begin_ = at + 1;
        return true;
      }
      if (eof_) {
        if (begin_ == end_) return false;
        line = std::string_view(buf_.data() + begin_, end_ - begin_);
        begin_ = end_;
        return true;
      }
      fill();
    }
  }
  // The buffered whole lines: [cursor(), whole_lines_end()) ends just after a '\n' (empty when no
  // '\n' is buffered); advance(p) consumes up to p, a line start within it.
  const char* cursor() const { return buf_.data() + begin_; }
  const char* whole_lines_end() const {
    const void* nl = memrchr(buf_.data() + begin_, '\n', end_ - begin_);
    return nl != nullptr ? static_cast<const char*>(nl) + 1 : cursor();
  }
  void advance(const char* p) { begin_ = static_cast<std::size_t>(p - buf_.data()); }
  // Bytes and line ends buffered after the current position (for the row estimate).
  std::size_t buffered() const { return end_ - begin_; }
  std::size_t buffered_lines() const {
    return static_cast<std::size_t>(std::count(buf_.data() + begin_, buf_.data() + end_, '\n'));
  }
  bool error() const { return std::ferror(f_) != 0; }
  // Reads no further than file offset `limit` (the end of the file's first half); next() then
  // ends there.
  // Bytes already buffered past it are dropped (limit must be after the cursor).
  void set_limit(std::uint64_t limit) {
    limit_ = limit;
    if (read_ > limit) {
      end_ -= static_cast<std::size_t>(read_ - limit);
      read_ = limit;
      std::memset(buf_.data() + end_, 0, kPadBytes);
    }
  }
  // The file offset of the cursor.
  std::uint64_t offset() const { return read_ - (end_ - begin_); }
  // Drops what is buffered and reads on from file offset `at`, up to the end of the file.
  void restart_at(std::uint64_t at) {
    begin_ = end_ = 0;
    eof_ = false;
    limit_ = UINT64_MAX;
    read_ = at;
    if (fseeko(f_, static_cast<off_t>(at), SEEK_SET) != 0) eof_ = true;
  }

 private:
  void fill() {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
    if (end_ == cap_) {
      cap_ *= 2;
      buf_.resize(cap_ + kPadBytes);
    }
    const std::size_t want =
        static_cast<std::size_t>(std::min<std::uint64_t>(cap_ - end_, limit_ - std::min(limit_, read_)));
    const std::size_t n = want > 0 ? std::fread(buf_.data() + end_, 1, want, f_) : 0;
    end_ += n;
    read_ += n;
    std::memset(buf_.data() + end_, 0, kPadBytes);
    if (n == 0) eof_ = true;
  }

  std::FILE* f_;
  std::size_t cap_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  std::uint64_t read_ = 0, limit_ = UINT64_MAX;
  bool eof_ = false;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Bytes of a regular file, else 0 (a pipe: nothing to reserve from).
std::size_t regular_file_bytes(std::FILE* f) {
  struct stat st {};
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  return static_cast<std::size_t>(st.st_size);
}

Columns read_header(std::string_view t, const std::string& path, std::size_t lineno, Recording& rec) {
  Columns c;
  c.header = split_commas(t);
  // Trailing empty names (a header ending in commas) are ignored, as other tools write them.
  c.n_fields = c.header.size();
  while (c.header.size() > 1 && c.header.back().empty()) c.header.pop_back();
  rec.header_line = lineno;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.header.size(); ++i) {
    const std::string& h = c.header[i];
    if (h.empty())
      throw InputError(where(path, lineno) + "column " + std::to_string(i + 1) + " has an empty name");
    if (!seen.insert(h).second) throw InputError(where(path, lineno) + "column '" + h + "' appears twice");
    rec.column_order.push_back(h);
  }
  for (std::size_t i = 0; i < c.header.size(); ++i) {
    const std::string& h = c.header[i];
    c.num.push_back(is_numeric_column(h) ? &rec.numeric[h] : nullptr);
    c.txt.push_back(is_numeric_column(h) ? nullptr : &rec.text[h]);
    if (h == kTimeColumn) c.t_index = i;
  }
  return c;
}

// Room for the rows still to come: the file's remaining bytes over the mean line length of what
// is buffered, plus 2 %, so no column grows by doubling (a short estimate only means one growth).
// Returns that mean (bytes a row), 0 when there is nothing to estimate from.
double reserve_rows(const LineSource& src, std::size_t file_bytes, std::size_t consumed, Columns& c) {
  const std::size_t lines = src.buffered_lines();
  if (file_bytes == 0 || lines == 0 || consumed >= file_bytes) return 0.0;
  const double mean = static_cast<double>(src.buffered()) / static_cast<double>(lines);
  const auto rows = static_cast<std::size_t>(static_cast<double>(file_bytes - consumed) / mean * 1.02) + 16;
  for (auto* col : c.num) {
    if (col == nullptr) continue;
    col->reserve(rows);
    huge_pages(col->data(), rows * sizeof(double));
  }
  return mean;
}

// The file's second half on a worker thread: started after the header, joined (or cancelled) on
// every way out of read_csv.
class SecondHalfWorker {
 public:
  ~SecondHalfWorker() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool running() const { return thread_.joinable(); }
  std::uint64_t split() const { return split_; }
  void start(int fd, std::uint64_t split, std::uint64_t file_bytes, const Columns& cols,
             const std::string& path, const CsvReadOptions& opt, std::size_t rows_hint) {
    split_ = split;
    thread_ = std::thread([=, &cols, &path, &opt] {
      try {
        csv_detail::parse_second_half(fd, split, file_bytes, cols, path, opt, rows_hint, cancel_, half_);
      } catch (...) {
        error_ = std::current_exception();
      }
    });
  }
  csv_detail::SecondHalf& finish() {
    thread_.join();
    if (error_) std::rethrow_exception(error_);
    return half_;
  }

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::exception_ptr error_;
  std::uint64_t split_ = 0;
  csv_detail::SecondHalf half_;
};

// After the header: whether to hand the file's second half to a worker, and from which line.
void maybe_split(std::FILE* f, std::size_t file_bytes, std::size_t consumed, double bytes_per_row,
                 const Columns& cols, const RowParser& rows, const std::string& path,
                 const CsvReadOptions& opt, LineSource& src, SecondHalfWorker& worker) {
  if (file_bytes < opt.split_min_bytes || bytes_per_row <= 0.0 || !rows.plain_ok() || worker_threads() < 2)
    return;
  const std::uint64_t split =
      csv_detail::line_start_after(fileno(f), consumed + (file_bytes - consumed) / 2, file_bytes);
  if (split <= src.offset()) return;  // none found
  const auto hint =
      static_cast<std::size_t>(static_cast<double>(file_bytes - split) / bytes_per_row * 1.02) + 16;
  src.set_limit(split);
  worker.start(fileno(f), split, file_bytes, cols, path, opt, hint);
}

// At the end of the first half: the worker's rows follow the calling thread's when the first of
// them may follow (t still increasing); reading goes on from the first line the worker did not
// take (or from the split, the worker's rows dropped, when they may not follow).
void join_second_half(SecondHalfWorker& worker, const Columns& cols, const CsvReadOptions& opt,
                      RowParser& rows, Recording& rec, std::size_t& lineno, LineSource& src) {
  csv_detail::SecondHalf& half = worker.finish();
  const bool t_checked = cols.t_index != SIZE_MAX;
  const bool follows =
      half.rows > 0 && (!t_checked || !opt.require_increasing_time || half.first_t > rows.last_t());
  if (!follows) {
    half = csv_detail::SecondHalf{};
    src.restart_at(worker.split());
    return;
  }
  csv_detail::append_second_half(half, cols);
  rec.line.push_run(lineno + 1, half.rows);
  lineno += half.rows;
  if (t_checked) rows.set_last_t(half.last_t);
  src.restart_at(half.stop);
}

}  // namespace

Recording read_csv(const std::string& path, const CsvReadOptions& opt) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path + ": cannot open");
  const std::size_t file_bytes = regular_file_bytes(file.get());
  Recording rec;
  rec.source = path;
  LineSource src(file.get(), file_bytes);
  Columns cols;
  std::unique_ptr<RowParser> rows;
  SecondHalfWorker worker;  // declared after what it reads, so it is joined before they go
  std::string_view line;
  std::size_t lineno = 0, consumed = 0;  // consumed: bytes up to the header, for reserve_rows
  for (;;) {
    if (rows && rows->plain_ok()) {
      const char* const stop = src.whole_lines_end();
      if (src.cursor() < stop) src.advance(rows->plain_rows(src.cursor(), stop, lineno, rec.line));
    }
    if (!src.next(line)) {
      if (!worker.running()) break;
      if (src.error()) break;
      join_second_half(worker, cols, opt, *rows, rec, lineno, src);
      continue;
    }
    ++lineno;
    consumed += line.size() + 1;
    if (lineno == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte-order mark
    std::size_t first = 0;
    while (first < line.size() && blank(line[first])) ++first;
    if (first == line.size()) continue;
    if (line[first] == '#') {
      parse_metadata(line.substr(first + 1), rec.metadata);
      continue;
    }
    if (!rows) {
      cols = read_header(trim_view(line), path, lineno, rec);
      rows = std::make_unique<RowParser>(path, opt, cols);
      const double bytes_per_row = reserve_rows(src, file_bytes, consumed, cols);
      maybe_split(file.get(), file_bytes, consumed, bytes_per_row, cols, *rows, path, opt, src, worker);
      continue;
    }
    rows->parse(line, lineno);
    rec.line.push_back(lineno);
  }
  if (src.error()) throw InputError(path + ": read error");
  if (!rows) throw InputError(path + ": no header row (empty file?)");
  if (rec.line.empty()) throw InputError(path + ": no data rows after the header");
  return rec;
}

}  // namespace imucal::host
