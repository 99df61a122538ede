// Column reader and window means for experiment summaries (csv_columns.hpp).
#include "experiment/csv_columns.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"

namespace imucal::host::experiment {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::size_t p = 0;
  while (true) {
    const std::size_t c = line.find(',', p);
    std::string s = line.substr(p, c == std::string::npos ? std::string::npos : c - p);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\t')) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
    f.push_back(s.substr(b));
    if (c == std::string::npos) break;
    p = c + 1;
  }
  return f;
}

bool parse(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

Columns read_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open for reading");
  std::string line;
  std::vector<std::string> header;
  std::size_t ln = 0;
  std::vector<int> idx;
  Columns out;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const auto f = split(line);
    if (header.empty()) {
      header = f;
      for (const auto& n : names) {
        int k = -1;
        for (std::size_t i = 0; i < header.size(); ++i)
          if (header[i] == n) k = int(i);
        if (k < 0) throw InputError(path + ": no column '" + n + "' (the summary needs it)");
        idx.push_back(k);
        out[n];
      }
      continue;
    }
    for (std::size_t j = 0; j < names.size(); ++j) {
      double v = 0;
      if (std::size_t(idx[j]) >= f.size() || !parse(f[std::size_t(idx[j])], v))
        throw InputError(where(path, ln) + "column '" + names[j] + "': expected a number");
      out[names[j]].push_back(v);
    }
  }
  if (header.empty()) throw InputError(path + ": no header row");
  return out;
}

std::size_t write_window_means(const std::string& in_path, const std::string& out_path, std::size_t w) {
  std::ifstream in(in_path);
  if (!in) throw InputError(in_path + ": cannot open for reading");
  std::ostringstream out;
  std::string line;
  std::vector<std::string> header;
  std::vector<double> tol;  // > 0: truth column and its tolerance
  std::vector<bool> text;   // column kept as text (first row of the run)
  std::vector<double> sum, first;
  std::vector<std::string> first_text;
  std::size_t n = 0, rows = 0, ln = 0;
  bool rate_written = false;  // window_means_samples written beside rate_hz, else before the header
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {  // metadata kept; the rate becomes the means' (one per w samples)
      const std::string key = "# rate_hz=";
      if (line.rfind(key, 0) == 0) {
        double r = 0.0;
        if (parse(line.substr(key.size()), r) && r > 0.0) {
          out << key << format_number(r / double(w)) << '\n' << "# window_means_samples=" << w << '\n';
          rate_written = true;
          continue;
        }
      }
      out << line << '\n';
      continue;
    }
    const auto f = split(line);
    if (header.empty()) {
      header = f;
      if (!rate_written) out << "# window_means_samples=" << w << '\n';
      out << line << '\n';
      tol.assign(f.size(), 0.0);
      text.assign(f.size(), false);
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (f[i].size() == 7 && f[i].rfind("true_g", 0) == 0) tol[i] = 1e-3;
        if (f[i].size() == 7 && f[i].rfind("true_a", 0) == 0) tol[i] = 2e-2;
        if (f[i] == "label") text[i] = true;
      }
      sum.assign(f.size(), 0.0);
      first.assign(f.size(), 0.0);
      first_text.assign(f.size(), "");
      continue;
    }
    if (f.size() != header.size())
      throw InputError(where(in_path, ln) + "expected " + std::to_string(header.size()) + " fields");
    std::vector<double> v(f.size(), 0.0);
    bool finite_truth = true;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (text[i]) continue;
      if (!parse(f[i], v[i])) {
        text[i] = true;  // a text column we did not know: kept like label
        continue;
      }
      if (tol[i] > 0 && !std::isfinite(v[i])) finite_truth = false;
    }
    if (!finite_truth) {
      n = 0;
      continue;
    }
    if (n > 0)
      for (std::size_t i = 0; i < f.size(); ++i)
        if (tol[i] > 0 && std::fabs(v[i] - first[i]) > tol[i]) n = 0;
    if (n == 0)
      for (std::size_t i = 0; i < f.size(); ++i) {
        sum[i] = 0;
        first[i] = v[i];
        first_text[i] = f[i];
      }
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!text[i]) sum[i] += v[i];
    if (++n == w) {
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (i) out << ',';
        if (text[i]) {
          out << first_text[i];
        } else {
          char buf[40];
          std::snprintf(buf, sizeof buf, "%.12g", sum[i] / double(n));
          out << buf;
        }
      }
      out << '\n';
      ++rows;
      n = 0;
    }
  }
  if (rows == 0)
    throw InputError(in_path + ": no run of " + std::to_string(w) + " rows with constant truth to average");
  write_file_atomic(out_path, out.str());
  return rows;
}

}  // namespace imucal::host::experiment
