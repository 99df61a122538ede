// The csv reader of io/recording.hpp (read_csv), built for recordings of 10^7 rows and more:
// the file is read in blocks of 4 MiB (no line is copied into a string), each numeric field is
// parsed in place by fast_float (correctly rounded, the same double as std::from_chars), the
// numeric columns are reserved from the file size and the first block's mean line length (so a
// column does not grow by doubling: peak memory stays near the data), and the source line of each
// row is kept as runs (io/row_lines.hpp). Rows of plain decimals (every field "[-]D+[.D*][e..]",
// no blanks, in a file of numeric columns) are parsed straight from the block into the columns
// (io/plain_decimal.hpp; RowParser::plain_rows), with no line split first; any other line, and
// the first line the fast path does not take, goes through the general per-line path. Every
// defect is still an InputError naming the file, the line, the column and the text found.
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
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <string_view>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/huge_pages.hpp"
#include "io/plain_decimal.hpp"
#include "io/readers/text_lines.hpp"
#include "io/recording.hpp"

namespace imucal::host {
namespace {

constexpr std::size_t kBlockBytes = std::size_t{4} << 20;

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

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

enum class Parsed { kNumber, kNotANumber, kOutOfRange };

// One trimmed field as a double: fast_float's general format over the whole field.
Parsed parse_double(std::string_view s, double& v) {
  if (s.empty()) return Parsed::kNotANumber;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  const auto r = fast_float::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) return Parsed::kNotANumber;
  // fast_float rounds an overflow to +-inf; only a spelled-out inf may be infinite.
  if (std::isinf(v)) {
    const char c = *b == '-' ? (b + 1 < e ? b[1] : '\0') : *b;
    if (c != 'i' && c != 'I') return Parsed::kOutOfRange;
  }
  return Parsed::kNumber;
}

// The file as lines, read block by block; a line longer than a block grows the buffer. A regular
// file shorter than a block gets a buffer of its size (+1 byte to see the end), not 4 MiB. The
// buffered bytes are followed by kPad zero bytes, so parse_plain_decimal may read past them.
class LineSource {
 public:
  static constexpr std::size_t kPad = 16;
  LineSource(std::FILE* f, std::size_t file_bytes)
      : f_(f),
        cap_(file_bytes > 0 ? std::min(kBlockBytes, file_bytes + 1) : kBlockBytes),
        buf_(cap_ + kPad, '\0') {}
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

 private:
  void fill() {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
    if (end_ == cap_) {
      cap_ *= 2;
      buf_.resize(cap_ + kPad);
    }
    const std::size_t n = std::fread(buf_.data() + end_, 1, cap_ - end_, f_);
    end_ += n;
    std::memset(buf_.data() + end_, 0, kPad);
    if (n == 0) eof_ = true;
  }

  std::FILE* f_;
  std::size_t cap_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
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

// The columns of the header row, and where each field of a row goes.
struct Columns {
  std::vector<std::string> header;
  std::size_t n_fields = 0;  // the header's fields, trailing empty names included
  std::vector<std::vector<double>*> num;
  std::vector<std::vector<std::string>*> txt;
  std::size_t t_index = SIZE_MAX;
};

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

class RowParser {
 public:
  RowParser(const std::string& path, const CsvReadOptions& opt, const Columns& c)
      : path_(path), opt_(opt), c_(c), vals_(c.header.size()) {
    plain_ok_ = std::all_of(c.num.begin(), c.num.end(), [](const auto* col) { return col != nullptr; });
  }

  // Whether plain_rows is worth trying: every column numeric, and it has not just failed on many
  // lines in a row (a file whose rows all take the general path).
  bool plain_ok() const { return plain_ok_; }

  // The fast path: whole rows in place from p (a line start) up to `stop` (just after a '\n'),
  // while each is the plain form -- every field a plain decimal (io/plain_decimal.hpp) followed
  // directly by ',' or, after the last field, "\n" or "\r\n"; finite; t increasing -- which the
  // general path would take with the same values. Returns the start of the first line it does not
  // take (the general path then reads it and says what is wrong, if anything).
  const char* plain_rows(const char* p, const char* stop, std::size_t& lineno, RowLines& lines) {
    const std::size_t nh = c_.header.size();
    double* const v = vals_.data();
    const char* const start = p;
    while (p < stop) {
      const char* q = p;
      for (std::size_t i = 0; i < nh; ++i) {
        q = parse_plain_decimal(q, v[i]);
        if (q == nullptr || std::isinf(v[i])) return missed(start, p);
        if (i + 1 < nh) {
          if (*q != ',') return missed(start, p);
          ++q;
        } else if (*q == '\n') {
          ++q;
        } else if (*q == '\r' && q[1] == '\n') {
          q += 2;
        } else {
          return missed(start, p);
        }
      }
      if (c_.t_index != SIZE_MAX) {
        const double t = v[c_.t_index];
        if (opt_.require_increasing_time && !(t > last_t_)) return missed(start, p);
        last_t_ = t;
      }
      for (std::size_t i = 0; i < nh; ++i) c_.num[i]->push_back(v[i]);
      lines.push_back(++lineno);
      p = q;
    }
    misses_ = 0;
    return p;
  }

  // One data row (the line untrimmed, not blank, not a comment).
  void parse(std::string_view line, std::size_t lineno) {
    lineno_ = lineno;
    line_ = line;
    const char* p = line.data();
    const char* const end = p + line.size();
    const std::size_t nh = c_.header.size();
    for (std::size_t i = 0; i < nh; ++i) {
      const char* next = c_.num[i] != nullptr ? fast_number(p, end, i) : nullptr;
      if (next == nullptr) next = slow_field(p, end, i);
      if (next == end && i + 1 < nh) check_field_count();   // too few fields: throws
      if (next != end && i + 1 == nh) check_field_count();  // more fields than the header names
      p = next == end ? end : next + 1;
    }
  }

 private:
  // The common case in place: blanks, a finite number (or nan), blanks, then ',' or the end of
  // the line. Returns where the field ends (its ',' or `end`), nullptr for anything else (the
  // slow path judges it and says why). Leaves out t, whose order it checks.
  const char* fast_number(const char* p, const char* end, std::size_t i) {
    if (i == c_.t_index) return nullptr;
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    if (p < end && *p == '+') ++p;
    double v;
    const auto r = fast_float::from_chars(p, end, v);
    if (r.ec != std::errc() || std::isinf(v) || (std::isnan(v) && !opt_.allow_non_finite)) return nullptr;
    const char* z = r.ptr;
    while (z < end && blank(*z)) ++z;
    if (z != end && *z != ',') return nullptr;
    c_.num[i]->push_back(v);
    return z;
  }
  // Any field: cut at its comma, trimmed, judged with every message.
  const char* slow_field(const char* p, const char* end, std::size_t i) {
    const char* comma = static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
    if (comma == nullptr) comma = end;
    const std::string_view cell = trim_view(std::string_view(p, static_cast<std::size_t>(comma - p)));
    if (c_.num[i] != nullptr)
      c_.num[i]->push_back(number(cell, i));
    else
      c_.txt[i]->emplace_back(cell);
    return comma;
  }

  std::size_t fields() const {
    return 1 + static_cast<std::size_t>(std::count(line_.begin(), line_.end(), ','));
  }
  // The count is checked before any value (as a row of the wrong width is reported first).
  void check_field_count() const {
    const std::size_t n = fields();
    if (n != c_.header.size() && n != c_.n_fields) {
      // A cuyo (ImuCalibration) file opens with `Fs,HZ` key rows, which read as a 2-field header.
      const bool cuyo = c_.header.size() == 2 && c_.header[0] == "Fs";
      throw InputError(where(path_, lineno_) + "expected " + std::to_string(c_.header.size()) +
                       " fields as in the header, got " + std::to_string(n) +
                       (cuyo ? " (the file opens with 'Fs,...' rows, as a cuyo recording does: read it "
                               "with --format cuyo)"
                             : ""));
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    check_field_count();
    throw InputError(where(path_, lineno_) + what);
  }

  double number(std::string_view cell, std::size_t i) {
    double v = 0.0;
    const Parsed r = parse_double(cell, v);
    const std::string& name = c_.header[i];
    if (r == Parsed::kNotANumber)
      fail("column '" + name + "': expected a number, got '" + std::string(cell) + "'");
    if (r == Parsed::kOutOfRange)
      fail("column '" + name + "': " + std::string(cell) + " is beyond the range of a double");
    if (!std::isfinite(v) && !opt_.allow_non_finite)
      fail("column '" + name + "': value is " + std::string(cell) + " (not finite)");
    if (i == c_.t_index) {
      if (!std::isfinite(v)) fail("column 't': time is not finite");
      if (opt_.require_increasing_time && !(v > last_t_)) {
        fail("column 't': time goes backwards or repeats (" + std::string(cell) + " after " +
             format_number(last_t_) + ")");
      }
      last_t_ = v;
    }
    return v;
  }

  // Where plain_rows stopped; after many calls in a row that took no row, it is not tried again.
  const char* missed(const char* start, const char* p) {
    misses_ = p == start ? misses_ + 1 : 0;
    if (misses_ > 32) plain_ok_ = false;
    return p;
  }

  const std::string& path_;
  const CsvReadOptions& opt_;
  const Columns& c_;
  std::vector<double> vals_;
  bool plain_ok_ = false;
  int misses_ = 0;
  std::string_view line_;
  std::size_t lineno_ = 0;
  double last_t_ = -INFINITY;
};

// Room for the rows still to come: the file's remaining bytes over the mean line length of what
// is buffered, plus 2 %, so no column grows by doubling (a short estimate only means one growth).
void reserve_rows(const LineSource& src, std::size_t file_bytes, std::size_t consumed, Columns& c) {
  const std::size_t lines = src.buffered_lines();
  if (file_bytes == 0 || lines == 0 || consumed >= file_bytes) return;
  const double mean = static_cast<double>(src.buffered()) / static_cast<double>(lines);
  const auto rows = static_cast<std::size_t>(static_cast<double>(file_bytes - consumed) / mean * 1.02) + 16;
  for (auto* col : c.num) {
    if (col == nullptr) continue;
    col->reserve(rows);
    huge_pages(col->data(), rows * sizeof(double));
  }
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
  std::string_view line;
  std::size_t lineno = 0, consumed = 0;  // consumed: bytes up to the header, for reserve_rows
  for (;;) {
    if (rows && rows->plain_ok()) {
      const char* const stop = src.whole_lines_end();
      if (src.cursor() < stop) src.advance(rows->plain_rows(src.cursor(), stop, lineno, rec.line));
    }
    if (!src.next(line)) break;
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
      reserve_rows(src, file_bytes, consumed, cols);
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
