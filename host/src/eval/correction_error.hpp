// How far a corrected recording is from its truth (docs/evaluation.md).
// Per sample k and channel i (gx gy gz: rad/s against true_gx..; ax ay az: m/s^2 against true_ax..):
//   e_k = corrected_k - true_k
// and per channel:
//   mean        the mean of e (what is left of the bias)
//   rms         sqrt(mean e_k^2): every sample; for a good correction this is the white noise
//   rms_window  the RMS of the means of e over consecutive windows of `window_s` seconds (a
//               trailing partial window is dropped). Averaging over a window takes the white noise
//               down by sqrt(samples per window) and keeps the slowly varying errors a calibration
//               is about (bias, scale, nonlinearity, temperature), so this is the figure that
//               separates corrections; the oracle's value of it is the noise floor (flicker, random
//               walk and the averaged white noise).
// Reported in deg/h (gyro) and ug (accel, 1 ug = 9.80665e-6 m/s^2); `all` = root of the mean of
// the three axes' squares. Samples with a non-finite value in either column are skipped (counted).
#pragma once

#include <cstddef>
#include <string>

#include "io/recording.hpp"
#include "io/units.hpp"

namespace imucal::host::eval {

struct ChannelError {
  double mean = 0.0, rms = 0.0, rms_window = 0.0;  // deg/h (gyro) or ug (accel)
};

struct SensorError {
  ChannelError axis[3];
  ChannelError all;  // RMS over the three axes (mean: RMS of the three means)
};

struct CorrectionError {
  SensorError gyro, accel;
  std::size_t samples = 0;  // rows used
  std::size_t skipped = 0;  // rows with a non-finite value
  std::size_t windows = 0;  // full windows of window_s
  double window_s = 1.0;
};

// The report units' factors (io/units.hpp).
using host::kDegPerHourPerRadPerS;
using host::kUgPerMPerS2;

// `corrected` needs t (or rate_hz metadata), gx..az and true_gx..true_az; throws InputError naming
// the recording otherwise, or when window_s is not positive or shorter than one sample.
CorrectionError correction_error(const Recording& corrected, double window_s);

// Samples per second of r: from its t column (rows - 1 over the span), else metadata rate_hz;
// InputError when it has neither (the window length needs it).
double sample_rate(const Recording& r);

}  // namespace imucal::host::eval
