#include "io/recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host {

bool is_numeric_column(const std::string& n) {
  static const std::set<std::string> names = [] {
    std::set<std::string> s{kTimeColumn, "counter", kTrueHeadingColumn, kTrueTempColumn};
    s.insert(kSampleColumns.begin(), kSampleColumns.end());
    s.insert(kTruthColumns.begin(), kTruthColumns.end());
    return s;
  }();
  return names.count(n) != 0;
}

std::size_t Recording::rows() const {
  if (!numeric.empty()) return numeric.begin()->second.size();
  if (!text.empty()) return text.begin()->second.size();
  return 0;
}

const std::vector<double>& Recording::col(const std::string& name) const {
  auto it = numeric.find(name);
  if (it == numeric.end()) throw InputError(source + ": no column '" + name + "'");
  return it->second;
}

std::vector<double>& Recording::col(const std::string& name) {
  auto it = numeric.find(name);
  if (it == numeric.end()) throw InputError(source + ": no column '" + name + "'");
  return it->second;
}

void Recording::require(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& n : names) {
    if (!has(n)) missing += (missing.empty() ? "" : ", ") + n;
  }
  if (!missing.empty()) {
    const std::string at = header_line > 0 ? where(source, header_line) : source + ": ";
    const std::string format = metadata_or("format", "csv");
    const bool named_by_flag = format == "column" || format == "npy";  // no header row to name them
    throw InputError(
        at + "missing column(s) " + missing +
        (named_by_flag ? " (name the fields with --column-names)" : " (the header row must name them)"));
  }
}

void Recording::set_numeric(const std::string& name, std::vector<double> values) {
  text.erase(name);
  if (std::find(column_order.begin(), column_order.end(), name) == column_order.end())
    column_order.push_back(name);
  numeric[name] = std::move(values);
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, p);
}

std::string format_float32(double v) {
  const float f = static_cast<float>(v);
  if (std::isnan(f)) return "nan";
  if (std::isinf(f)) return f > 0 ? "inf" : "-inf";
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, f);
  (void)ec;
  return std::string(buf, p);
}

std::string to_csv(const Recording& rec) {
  std::string out;
  for (const auto& [k, v] : rec.metadata) out += "# " + k + "=" + v + "\n";
  const std::size_t n = rec.rows();
  std::vector<const std::vector<double>*> num;
  std::vector<const std::vector<std::string>*> txt;
  std::vector<bool> as_float;
  for (std::size_t i = 0; i < rec.column_order.size(); ++i) {
    const std::string& c = rec.column_order[i];
    out += (i ? "," : "") + c;
    auto it = rec.numeric.find(c);
    num.push_back(it == rec.numeric.end() ? nullptr : &it->second);
    auto jt = rec.text.find(c);
    txt.push_back(jt == rec.text.end() ? nullptr : &jt->second);
    as_float.push_back(rec.float32_columns.count(c) != 0);
  }
  out += "\n";
  out.reserve(out.size() + n * rec.column_order.size() * 14);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < num.size(); ++i) {
      if (i) out += ',';
      if (num[i] != nullptr) {
        out += as_float[i] ? format_float32((*num[i])[r]) : format_number((*num[i])[r]);
      } else if (txt[i] != nullptr) {
        out += (*txt[i])[r];
      }
    }
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const Recording& rec) { write_file_atomic(path, to_csv(rec)); }

}  // namespace imucal::host
