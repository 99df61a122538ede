#include "eval/correction_error.hpp"

#include <cmath>
#include <vector>

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::eval {
namespace {

void finish_sensor(SensorError& s) {
  double m2 = 0, r2 = 0, w2 = 0;
  for (const ChannelError& a : s.axis) {
    m2 += a.mean * a.mean;
    r2 += a.rms * a.rms;
    w2 += a.rms_window * a.rms_window;
  }
  s.all = {std::sqrt(m2 / 3.0), std::sqrt(r2 / 3.0), std::sqrt(w2 / 3.0)};
}

}  // namespace

double sample_rate(const Recording& r) {
  if (r.has("t") && r.rows() > 1) {
    const std::vector<double>& t = r.col("t");
    const double span = t.back() - t.front();
    if (span > 0.0) return static_cast<double>(t.size() - 1) / span;
  }
  const std::string fs = r.metadata_or("rate_hz", "");
  if (!fs.empty()) return std::stod(fs);
  throw InputError(r.source +
                   ": no t column and no rate_hz metadata: the window length needs the sample rate");
}

CorrectionError correction_error(const Recording& rec, double window_s) {
  rec.require(sensor_and_truth_columns());
  if (!(window_s > 0.0)) throw InputError(rec.source + ": the averaging window must be > 0 s");
  const double fs = sample_rate(rec);
  const long per_window = std::lround(window_s * fs);
  if (per_window < 1) throw InputError(rec.source + ": the averaging window is shorter than one sample");

  CorrectionError out;
  out.window_s = window_s;
  const std::size_t n = rec.rows();
  const std::vector<double>* y[6];
  const std::vector<double>* truth[6];
  for (int i = 0; i < 6; ++i) {
    y[i] = &rec.col(kSensorColumns[i]);
    truth[i] = &rec.col(kTruthColumns[i]);
  }
  double sum[6] = {}, sum2[6] = {}, win_sum[6] = {}, win2[6] = {};
  long in_window = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double e[6];
    bool finite = true;
    for (int i = 0; i < 6; ++i) {
      e[i] = (*y[i])[k] - (*truth[i])[k];
      finite = finite && std::isfinite(e[i]);
    }
    if (!finite) {
      ++out.skipped;
      continue;
    }
    ++out.samples;
    for (int i = 0; i < 6; ++i) {
      sum[i] += e[i];
      sum2[i] += e[i] * e[i];
      win_sum[i] += e[i];
    }
    if (++in_window == per_window) {
      for (int i = 0; i < 6; ++i) {
        const double m = win_sum[i] / static_cast<double>(per_window);
        win2[i] += m * m;
        win_sum[i] = 0.0;
      }
      in_window = 0;
      ++out.windows;
    }
  }
  if (out.samples == 0) throw InputError(rec.source + ": no sample with finite corrected and true values");
  const double ns = static_cast<double>(out.samples);
  const double nw = static_cast<double>(out.windows);
  for (int i = 0; i < 6; ++i) {
    const double unit = i < 3 ? kDegPerHourPerRadPerS : kUgPerMPerS2;
    ChannelError& c = i < 3 ? out.gyro.axis[i] : out.accel.axis[i - 3];
    c.mean = unit * sum[i] / ns;
    c.rms = unit * std::sqrt(sum2[i] / ns);
    c.rms_window = out.windows > 0 ? unit * std::sqrt(win2[i] / nw) : NAN;
  }
  finish_sensor(out.gyro);
  finish_sensor(out.accel);
  return out;
}

}  // namespace imucal::host::eval
