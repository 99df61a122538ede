// The csv reader's row parser (io/csv_read.cpp, io/csv_second_half.cpp): where each field of a
// row goes (Columns), the fast path for rows of plain decimals (RowParser::plain_rows) and the
// general per-line path with every message (RowParser::parse). Internal to the csv reader.
#pragma once

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "io/errors.hpp"
#include "io/plain_decimal.hpp"
#include "io/readers/text_lines.hpp"
#include "io/recording.hpp"

namespace imucal::host::csv_detail {

using readers::trim_view;  // blanks, tabs and CR off both ends

// Both readers' block of the file, and the zero bytes kept after a buffer's bytes (parse_plain_decimal
// reads up to 8 bytes past a number's last character).
inline constexpr std::size_t kBlockBytes = std::size_t{4} << 20;
inline constexpr std::size_t kPadBytes = 16;

inline bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

enum class Parsed { kNumber, kNotANumber, kOutOfRange };

// One trimmed field as a double: fast_float's general format over the whole field.
inline Parsed parse_double(std::string_view s, double& v) {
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

// The columns of the header row, and where each field of a row goes.
struct Columns {
  std::vector<std::string> header;
  std::size_t n_fields = 0;  // the header's fields, trailing empty names included
  std::vector<std::vector<double>*> num;
  std::vector<std::vector<std::string>*> txt;
  std::size_t t_index = SIZE_MAX;
};

class RowParser {
 public:
  RowParser(const std::string& path, const CsvReadOptions& opt, const Columns& c)
      : path_(path), opt_(opt), c_(c), vals_(c.header.size()) {
    plain_ok_ = std::all_of(c.num.begin(), c.num.end(), [](const auto* col) { return col != nullptr; });
  }

  // The last t taken (-inf before the first row); the csv reader's second half continues from it.
  double last_t() const { return last_t_; }
  void set_last_t(double t) { last_t_ = t; }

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

}  // namespace imucal::host::csv_detail
