// Gaussian smoothing of a signal on its own (non-uniform) time stamps, applied alike to the IMU and
// the reference before the clock fit:
//   y_s(t_k) = sum_j g(t_j - t_k) y(t_j) / sum_j g(t_j - t_k),  g(d) = exp(-d^2 / (2 sigma^2)), |d| <= 3
//   sigma
// The kernel is symmetric, so it delays neither signal, and it is the same in s on both clocks (the
// skew changes it by < 1e-3). Why: white noise in the reference, splined between its samples, has a
// variance that depends on where between two samples an IMU sample falls, which biases the timing
// toward phases where it is low; smoothed over a few samples, that variance no longer depends on the
// phase. Within 3 sigma of either end the kernel is one-sided: callers drop those samples.
#pragma once

#include <vector>

namespace imucal::host::align {

std::vector<double> gaussian_smooth(const std::vector<double>& t, const std::vector<double>& y, double sigma);

}  // namespace imucal::host::align
