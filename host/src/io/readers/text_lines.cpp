#include "io/readers/text_lines.hpp"

#include <charconv>
#include <cmath>

#include "io/errors.hpp"

namespace imucal::host::readers {

std::string_view trim_view(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

Delimiter guess_delimiter(std::string_view line) {
  if (line.find('\t') != std::string_view::npos && line.find(',') == std::string_view::npos &&
      line.find(';') == std::string_view::npos) {
    return Delimiter::kTab;
  }
  if (line.find(';') != std::string_view::npos) return Delimiter::kSemicolon;
  if (line.find(',') != std::string_view::npos) return Delimiter::kComma;
  return Delimiter::kBlanks;
}

void split_fields(std::string_view line, Delimiter d, std::vector<std::string_view>& out) {
  out.clear();
  if (d == Delimiter::kBlanks) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  const char c = d == Delimiter::kComma ? ',' : d == Delimiter::kSemicolon ? ';' : '\t';
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = line.find(c, start);
    out.push_back(
        trim_view(line.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start)));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
}

LineSource::LineSource(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw InputError(path + ": cannot open");
}

bool LineSource::next(std::string& line) {
  if (!std::getline(in_, line)) return false;
  ++line_no_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::string LineSource::here() const { return where(path_, line_no_); }

bool try_parse_number(std::string_view f, double& v) {
  if (f.empty()) return false;
  const char* b = f.data();
  const char* e = b + f.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e;
}

double parse_number(const LineSource& src, std::string_view field, const std::string& column,
                    std::size_t index) {
  double v = 0.0;
  if (!try_parse_number(field, v)) {
    throw InputError(src.here() + "column '" + column + "' (" + std::to_string(index + 1) +
                     "): expected a number, got '" + std::string(field) + "'");
  }
  if (!std::isfinite(v)) {
    throw InputError(src.here() + "column '" + column + "' (" + std::to_string(index + 1) +
                     "): value is not finite");
  }
  return v;
}

}  // namespace imucal::host::readers
