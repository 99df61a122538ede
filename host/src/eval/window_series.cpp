// Window means of corrected and true samples: see window_series.hpp.
#include "eval/window_series.hpp"

#include "eval/correction_error.hpp"

#include <cmath>
#include <cstdio>

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::eval {
namespace {

std::string cell(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string no_commas(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n') c = ';';
  return s;
}

}  // namespace

WindowSeries window_series(const Recording& rec, double window_s) {
  rec.require(sensor_and_truth_columns());
  if (!(window_s > 0.0)) throw InputError(rec.source + ": the averaging window must be > 0 s");
  const double fs = sample_rate(rec);
  const long per_window = std::lround(window_s * fs);
  if (per_window < 1) throw InputError(rec.source + ": the averaging window is shorter than one sample");
  const std::vector<double>* y[6];
  const std::vector<double>* truth[6];
  for (int i = 0; i < 6; ++i) {
    y[i] = &rec.col(kSensorColumns[i]);
    truth[i] = &rec.col(kTruthColumns[i]);
  }
  const bool has_t = rec.has("t");
  WindowSeries out;
  double sy[6] = {}, st[6] = {}, stime = 0.0;
  long in_window = 0;
  for (std::size_t k = 0; k < rec.rows(); ++k) {
    bool finite = true;
    for (int i = 0; i < 6; ++i) finite = finite && std::isfinite((*y[i])[k]) && std::isfinite((*truth[i])[k]);
    if (!finite) continue;
    for (int i = 0; i < 6; ++i) {
      sy[i] += (*y[i])[k];
      st[i] += (*truth[i])[k];
    }
    stime += has_t ? rec.col("t")[k] : static_cast<double>(k) / fs;
    if (++in_window == per_window) {
      const double n = static_cast<double>(per_window);
      out.t.push_back(stime / n);
      for (int i = 0; i < 6; ++i) {
        out.y[i].push_back(sy[i] / n);
        out.truth[i].push_back(st[i] / n);
        sy[i] = st[i] = 0.0;
      }
      stime = 0.0;
      in_window = 0;
    }
  }
  return out;
}

std::string window_series_csv(const std::vector<NamedSeries>& all, double window_s) {
  std::string s = "# imucal evaluate --series: means over consecutive windows of " + cell(window_s) +
                  " s of finite samples; t_s the window's mean time (s); gx gy gz and true_g* in rad/s, "
                  "ax ay az and true_a* in m/s^2; error = corrected - true\n"
                  "test,row,t_s,gx,gy,gz,ax,ay,az,true_gx,true_gy,true_gz,true_ax,true_ay,true_az\n";
  for (const NamedSeries& n : all) {
    const std::string head = no_commas(n.test) + "," + no_commas(n.row) + ",";
    for (std::size_t k = 0; k < n.series.t.size(); ++k) {
      std::string line = head + cell(n.series.t[k]);
      for (int i = 0; i < 6; ++i) line += "," + cell(n.series.y[i][k]);
      for (int i = 0; i < 6; ++i) line += "," + cell(n.series.truth[i][k]);
      s += line + "\n";
    }
  }
  return s;
}

}  // namespace imucal::host::eval
