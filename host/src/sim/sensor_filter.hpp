// The sensor's own low-pass filter (a MEMS part's anti-aliasing / digital low-pass, e.g. the
// MPU-6050's DLPF), applied by the simulator to every output axis, signal plus noise, before
// quantisation and clipping (simulate.hpp) when ScenarioOptions::sensor_filter_hz = F > 0:
// a 2nd-order Butterworth low-pass (Q = 1/sqrt 2), bilinear transform pre-warped at F
// (R. Bristow-Johnson's cookbook), at the sample rate fs:
//   w0 = 2 pi F / fs, alpha = sin(w0) / (2 Q), a0 = 1 + alpha
//   b0 = b2 = (1 - cos w0) / (2 a0), b1 = (1 - cos w0) / a0, a1 = -2 cos w0 / a0, a2 = (1 - alpha) / a0
//   y_k = b0 x_k + s1;  s1 <- b1 x_k - a1 y_k + s2;  s2 <- b2 x_k - a2 y_k   (transposed direct form II)
// |H| = 1 at DC (the white density N below F is kept), -3 dB at F, -40 dB/decade above, 0 at
// Nyquist. The state starts at the steady state of the first input (no start-up transient).
// Requires 0 < F < fs / 2 (InputError otherwise).
#pragma once

namespace imucal::host::sim {

class SensorFilter {
 public:
  SensorFilter(double cutoff_hz, double rate_hz);
  double next(double x);

 private:
  double b0_, b1_, b2_, a1_, a2_;
  double s1_ = 0.0, s2_ = 0.0;
  bool started_ = false;
};

// Throws InputError naming the flag unless 0 < cutoff_hz < rate_hz / 2 (both finite).
void check_sensor_filter(double cutoff_hz, double rate_hz);

}  // namespace imucal::host::sim
