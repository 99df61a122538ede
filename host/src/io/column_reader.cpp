// Reader of the `column` format; see column_reader.hpp.
#include "io/column_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "io/errors.hpp"

namespace imucal::host {

namespace {

// Lines in the file (a fast first pass), so the values vector is allocated once, with room for
// one more point: a long record is then never held twice while the vector grows, and the phase
// (one point longer, noise/phase.hpp) fits in place.
std::size_t count_lines(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return 0;
  std::vector<char> buf(1 << 16);
  std::size_t lines = 1, got = 0;
  while ((got = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    for (std::size_t i = 0; i < got; ++i) lines += buf[i] == '\n';
  }
  std::fclose(f);
  return lines;
}

}  // namespace

std::vector<double> read_column(const std::string& path, const ColumnReadOptions& opt) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::vector<double> out;
  out.reserve(count_lines(path) + 1);
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::size_t b = 0, e = line.size();
    while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
    while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t' || line[e - 1] == '\r')) --e;
    if (b == e || line[b] == '#') continue;
    const std::string text = line.substr(b, e - b);
    errno = 0;
    char* end = nullptr;
    const long double v = std::strtold(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
      throw InputError(where(path, lineno) + "expected one finite number per line, got '" + text + "'");
    }
    const double d = static_cast<double>((v - opt.offset) * opt.scale);
    if (!std::isfinite(d)) {  // finite in long double, beyond the range of a double
      throw InputError(where(path, lineno) + "'" + text +
                       "' is beyond the range of a double (|v| < 1.8e308)");
    }
    out.push_back(d);
  }
  if (in.bad()) throw InputError(path + ": read error");
  if (out.empty()) throw InputError(path + ": no values");
  return out;
}

}  // namespace imucal::host
