// Joint least squares of the clock offset and skew between an IMU and a reference, with the
// stretches where the two disagree found and masked (docs/align.md).
// Model, per IMU sample i at t_i (s since the IMU's first sample), u_i = t_i - t_mid:
//   tau_i = c + (1 + s) u_i                          reference time (s since its first stamp)
//   r_i   = w_i - A v(tau_i) - b                     rad/s, 3 components
// w: the IMU gyro; v: the reference signal (reference_signal.hpp, d = 3 or 1 channels); A (3 x d)
// and b (3) are nuisance terms that absorb the IMU's scale, misalignment and bias errors and the
// rotation between the frames, so that only the timing is left to explain the shape of the signal.
// Gauss-Newton on (c, s, A, b): dr/dc = -A v'(tau), dr/ds = -A v'(tau) u, dr/dA_jk = -e_j v_k,
// dr/db = -I; s is fixed when `fixed_skew` is given.
// Masking: the residual's mean square over windows of `window_s` of IMU time; a window whose RMS
// exceeds `mask_factor` times the median window RMS is masked; refit and recompute the mask from
// every covered sample until it no longer changes (at most `max_rounds`), first with the skew held
// (at skew0, the chunks' estimate, or fixed_skew), then with it free.
// 1-sigma: sqrt of the (c, s) block of sigma_r^2 (J'J)^-1, sigma_r^2 = sum |r|^2 / (3 N - P), times
// sqrt((1 + rho) / (1 - rho)) with rho the lag-1 autocorrelation of the residual (AR(1): residuals
// of neighbouring samples are not independent). It covers the noise in the residual, not a model
// error (a clock that is not linear over the recording, frames that are not rigidly connected, a
// lever arm).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "align/reference_signal.hpp"

namespace imucal::host::align {

struct FitOptions {
  double window_s = 0.25;    // masking window, s of IMU time
  double mask_factor = 3.0;  // window RMS above this times the median window RMS is masked
  int max_rounds = 10;
  std::optional<double> fixed_skew;  // dimensionless (ppm * 1e-6)
  double edge_s = 0.0;               // IMU samples this close (s) to its ends are not used
};

struct Stretch {
  double t_start = 0.0, t_end = 0.0;  // s since the IMU's first sample
  std::size_t samples = 0;
  double rms = 0.0;  // rad/s, residual RMS over the stretch
};

enum class SampleState : char { kUncovered, kMasked, kUsed };

struct ClockFit {
  double c = 0.0, skew = 0.0, t_mid = 0.0;               // s, dimensionless, s
  double sigma_c = 0.0, sigma_skew = 0.0, cov_cs = 0.0;  // s, dimensionless, s
  double residual_rms = 0.0;  // rad/s over the used samples (3 components: |r| RMS)
  double signal_rms = 0.0;    // rad/s, |A v| RMS over the used samples
  double rho = 0.0, inflation = 1.0;
  Eigen::MatrixXd A;  // 3 x d
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::vector<SampleState> state;  // per IMU sample
  std::vector<double> residual;    // |r_i| per IMU sample, rad/s (NaN when uncovered)
  std::vector<Stretch> masked;
  std::size_t used = 0, covered = 0;
  int rounds = 0;
  // tau of IMU sample time t (s since its first sample).
  double tau(double t) const { return c + (1.0 + skew) * (t - t_mid); }
};

// t: IMU times (s since its first sample); w: the gyro, 3 x N (rad/s); lag: the initial guess of
// tau - t at t = T / 2 (coarse_offset.hpp), the lag then changing by skew0 per s. Throws InputError when too
// few samples are covered or most of the overlap is masked. skew0: the skew held in the first stages
// (coarse_offset.hpp chunk_skew; fixed_skew overrides it).
ClockFit fit_clock(const std::vector<double>& t, const Eigen::Matrix3Xd& w, const ReferenceSignal& ref,
                   double lag, double skew0, const FitOptions& opt);

}  // namespace imucal::host::align
