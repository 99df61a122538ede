// The start time of a commanded rate ramp between two holds, fitted to the recording.
//   profile (cycloidal, duration D s, from w0 to w1 rad/s):
//       w(tau) = w0                                     tau < 0
//              = w0 + (w1 - w0) (u - sin(2 pi u) / 2 pi)  u = tau / D in [0, 1]
//              = w1                                     tau > D
//   data: the gyro along the table axis, hold-calibrated by the two adjacent holds (bias and scale
//       from their means g0, g1 against their commanded rates): w_i = w0 + (g_i - g0) (w1 - w0) / (g1 - g0)
//   fit:  t0 = argmin sum_i (w_i - w(t_i - t0))^2 over t0 in [t_first, t_last - D] (a grid at the
//       sample spacing, then a golden-section search in +-1 sample around the best)
//   precision: sigma_t0 = sigma / sqrt(sum_i w'(t_i - t0)^2) (Gauss-Newton, white noise sigma
//       rad/s per sample); the truth error on the ramp is then about |w'| sigma_t0 <= 2 |w1 - w0| / D
//       sigma_t0
//   check: the RMS residual over the m samples of the ramp [t0, t0 + D] against the limit
//       sigma (1 + 5 / sqrt(2 m)) + 0.01 |w1 - w0|: white noise alone gives an RMS of sigma within
//       a relative 1 / sqrt(2 m), so the first term is 5 of those above it; the second allows 1 % of
//       the step for what the two-point calibration leaves (scale nonlinearity, drift). A wrong
//       profile or duration leaves about 0.1 |w1 - w0| (a cycloid of half the duration: 0.15).
// Units: t s, rates rad/s.
#pragma once

#include <cstddef>
#include <vector>

namespace imucal::host::protocol {

double cycloidal_rate(double w0, double w1, double duration_s, double tau);
double cycloidal_slope(double w0, double w1, double duration_s, double tau);  // dw/dtau, rad/s^2

struct RampFit {
  double t0 = 0.0;        // s
  double sigma_t0 = 0.0;  // s
  double rms = 0.0;       // rad/s, residual over [t0, t0 + D]
  double limit = 0.0;     // rad/s
  bool ok() const { return rms <= limit; }
};

// t and w: the samples of the fit window (t increasing, t.back() - t.front() >= D).
RampFit fit_ramp_start(const std::vector<double>& t, const std::vector<double>& w, double w0, double w1,
                       double duration_s, double sigma);

}  // namespace imucal::host::protocol
