#include "io/recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host {
namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(std::string_view(line).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc() && p == e) return true;
  // from_chars rejects "inf"/"nan" spellings some tools write; accept them explicitly.
  std::string low;
  for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (low == "nan" || low == "-nan") {
    v = std::nan("");
    return true;
  }
  if (low == "inf" || low == "+inf" || low == "infinity") {
    v = INFINITY;
    return true;
  }
  if (low == "-inf" || low == "-infinity") {
    v = -INFINITY;
    return true;
  }
  return false;
}

void parse_metadata(const std::string& comment, std::map<std::string, std::string>& meta) {
  std::string body = trim(comment);
  if (body.rfind("imucal ", 0) == 0) body = trim(body.substr(7));
  const std::size_t eq = body.find('=');
  if (eq == std::string::npos || eq == 0) return;
  const std::string key = trim(body.substr(0, eq));
  if (key.find(' ') != std::string::npos) return;
  meta[key] = trim(body.substr(eq + 1));
}

}  // namespace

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
    throw InputError(at + "missing column(s) " + missing + " (the header row must name them)");
  }
}

void Recording::set_numeric(const std::string& name, std::vector<double> values) {
  text.erase(name);
  if (std::find(column_order.begin(), column_order.end(), name) == column_order.end())
    column_order.push_back(name);
  numeric[name] = std::move(values);
}

Recording read_csv(const std::string& path, const CsvReadOptions& opt) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  Recording rec;
  rec.source = path;
  std::string line;
  std::size_t lineno = 0;
  std::vector<std::string> header;
  std::size_t n_fields = 0;
  std::vector<std::vector<double>*> num_dst;
  std::vector<std::vector<std::string>*> txt_dst;
  double last_t = -INFINITY;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      parse_metadata(t.substr(1), rec.metadata);
      continue;
    }
    if (header.empty()) {
      header = split_commas(t);
      // Trailing empty names (a header ending in commas) are ignored, as other tools write them.
      n_fields = header.size();
      while (header.size() > 1 && header.back().empty()) header.pop_back();
      rec.header_line = lineno;
      std::set<std::string> seen;
      for (std::size_t i = 0; i < header.size(); ++i) {
        const std::string& h = header[i];
        if (h.empty())
          throw InputError(where(path, lineno) + "column " + std::to_string(i + 1) + " has an empty name");
        if (!seen.insert(h).second)
          throw InputError(where(path, lineno) + "column '" + h + "' appears twice");
        rec.column_order.push_back(h);
      }
      for (const auto& h : header) {
        if (is_numeric_column(h)) {
          num_dst.push_back(&rec.numeric[h]);
          txt_dst.push_back(nullptr);
        } else {
          num_dst.push_back(nullptr);
          txt_dst.push_back(&rec.text[h]);
        }
      }
      continue;
    }
    const std::vector<std::string> cells = split_commas(t);
    if (cells.size() != header.size() && cells.size() != n_fields) {
      throw InputError(where(path, lineno) + "expected " + std::to_string(header.size()) +
                       " fields as in the header, got " + std::to_string(cells.size()));
    }
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (num_dst[i] != nullptr) {
        double v;
        if (!parse_double(cells[i], v)) {
          throw InputError(where(path, lineno) + "column '" + header[i] + "': expected a number, got '" +
                           cells[i] + "'");
        }
        if (!std::isfinite(v) && !opt.allow_non_finite) {
          throw InputError(where(path, lineno) + "column '" + header[i] + "': value is " + cells[i] +
                           " (not finite)");
        }
        if (header[i] == kTimeColumn) {
          if (!std::isfinite(v)) throw InputError(where(path, lineno) + "column 't': time is not finite");
          if (opt.require_increasing_time && !(v > last_t)) {
            throw InputError(where(path, lineno) + "column 't': time goes backwards or repeats (" + cells[i] +
                             " after " + format_number(last_t) + ")");
          }
          last_t = v;
        }
        num_dst[i]->push_back(v);
      } else {
        txt_dst[i]->push_back(cells[i]);
      }
    }
    rec.line.push_back(lineno);
  }
  if (header.empty()) throw InputError(path + ": no header row (empty file?)");
  if (rec.line.empty()) throw InputError(path + ": no data rows after the header");
  return rec;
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
