// 2nd-order Butterworth sensor low-pass; see sensor_filter.hpp.
#include "sim/sensor_filter.hpp"

#include <cmath>

#include "io/errors.hpp"
#include "io/recording.hpp"

namespace imucal::host::sim {

void check_sensor_filter(double cutoff_hz, double rate_hz) {
  if (!std::isfinite(cutoff_hz) || !(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * rate_hz)) {
    throw InputError("simulate: --sensor-filter-hz must be above 0 and below Nyquist (" +
                     format_number(0.5 * rate_hz) + " Hz at the spec's rate " + format_number(rate_hz) +
                     " Hz), got " + format_number(cutoff_hz));
  }
}

SensorFilter::SensorFilter(double cutoff_hz, double rate_hz) {
  check_sensor_filter(cutoff_hz, rate_hz);
  const double w0 = 2.0 * 3.14159265358979323846 * cutoff_hz / rate_hz;
  const double alpha = std::sin(w0) / std::sqrt(2.0);  // sin(w0) / (2 Q), Q = 1/sqrt(2)
  const double a0 = 1.0 + alpha, c = std::cos(w0);
  b0_ = (1.0 - c) / (2.0 * a0);
  b1_ = (1.0 - c) / a0;
  b2_ = b0_;
  a1_ = -2.0 * c / a0;
  a2_ = (1.0 - alpha) / a0;
}

double SensorFilter::next(double x) {
  if (!started_) {
    // Steady state for a constant input x (DC gain 1).
    s1_ = (1.0 - b0_) * x;
    s2_ = (b2_ - a2_) * x;
    started_ = true;
  }
  const double y = b0_ * x + s1_;
  s1_ = b1_ * x - a1_ * y + s2_;
  s2_ = b2_ * x - a2_ * y;
  return y;
}

}  // namespace imucal::host::sim
