// The `column` format; see format_readers.hpp.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "io/channels.hpp"
#include "io/column_reader.hpp"
#include "io/errors.hpp"
#include "io/readers/format_readers.hpp"
#include "io/readers/text_lines.hpp"
#include "io/readers/time_base.hpp"

namespace imucal::host::readers {
namespace {

std::vector<std::string> default_names(std::size_t fields, const LineSource& src) {
  std::vector<std::string> n = names_by_count(fields);
  if (!n.empty()) return n;
  throw InputError(
      src.here() + "column format: " + std::to_string(fields) +
      " numbers a line; name them with --column-names (e.g. t,gx,gy,gz,ax,ay,az; '-' skips one)");
}

long double parse_long(const LineSource& src, std::string_view f, const std::string& name, std::size_t i) {
  const std::string text(f);
  errno = 0;
  char* end = nullptr;
  const long double v = std::strtold(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(src.here() + "column '" + name + "' (" + std::to_string(i + 1) +
                     "): expected a finite number, got '" + text + "'");
  }
  return v;
}

}  // namespace

std::vector<std::string> names_by_count(std::size_t fields) {
  if (fields == 1) return {"value"};
  std::vector<std::string> n = column_list(kSensorColumns);
  if (fields == 6) return n;
  if (fields == 7) {
    n.insert(n.begin(), kTimeColumn);
    return n;
  }
  return {};
}

Recording read_column_table(const std::string& path, const std::vector<std::string>& names_in,
                            long double offset, long double scale) {
  Recording rec;
  rec.source = path;
  rec.metadata["format"] = "column";
  if (names_in.empty() || (names_in.size() == 1 && names_in[0] == "value")) {
    // One number a line: the extended-precision single-series reader (io/column_reader.hpp).
    LineSource probe(path);
    std::string line;
    std::vector<std::string_view> f;
    bool single = true;
    while (probe.next(line)) {
      const std::string_view t = trim_view(line);
      if (t.empty() || t[0] == '#' || t[0] == '%') continue;
      split_fields(t, guess_delimiter(t), f);
      single = f.size() == 1;
      break;
    }
    if (single) {
      ColumnReadOptions c;
      c.offset = offset;
      c.scale = scale;
      rec.numeric["value"] = read_column(path, c);
      rec.column_order = {"value"};
      return rec;
    }
  }
  LineSource src(path);
  std::string line;
  std::vector<std::string_view> f;
  std::vector<std::string> names = names_in;
  std::vector<std::vector<double>*> dst;
  std::vector<std::string>* label = nullptr;  // the text field named `label`, if any
  std::size_t label_at = 0;
  std::vector<bool> transformed;
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (t.empty() || t[0] == '#' || t[0] == '%') continue;
    split_fields(t, guess_delimiter(t), f);
    if (dst.empty()) {
      if (names.empty()) names = default_names(f.size(), src);
      std::set<std::string> seen;
      for (const std::string& n : names) {
        if (n == "-") {
          dst.push_back(nullptr);
          transformed.push_back(false);
          continue;
        }
        if (!seen.insert(n).second) throw InputError("--column-names: '" + n + "' appears twice");
        rec.column_order.push_back(n);
        if (n == kLabelColumn) {  // segment labels stay text (docs/interfaces.md 2.4)
          label = &rec.text[n];
          label_at = dst.size();
          dst.push_back(nullptr);
          transformed.push_back(false);
          continue;
        }
        dst.push_back(&rec.numeric[n]);
        transformed.push_back(n != kTimeColumn && n != kCounterColumn);
      }
    }
    if (f.size() != names.size()) {
      throw InputError(src.here() + "expected " + std::to_string(names.size()) + " numbers (" +
                       (names_in.empty() ? "as on the first data line" : "one per --column-names") +
                       "), got " + std::to_string(f.size()));
    }
    if (label) label->emplace_back(f[label_at]);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (dst[i] == nullptr) continue;
      const long double v = parse_long(src, f[i], names[i], i);
      const double d = transformed[i] ? static_cast<double>((v - offset) * scale) : static_cast<double>(v);
      if (!std::isfinite(d)) {  // finite in long double, beyond the range of a double
        throw InputError(src.here() + "column '" + names[i] + "' (" + std::to_string(i + 1) +
                         "): " + std::string(f[i]) + " is beyond the range of a double (|v| < 1.8e308)");
      }
      dst[i]->push_back(d);
    }
    rec.line.push_back(src.line_number());
  }
  if (rec.line.empty()) throw InputError(path + ": no values");
  return rec;
}

}  // namespace imucal::host::readers
