// Weighted linear least squares of one sensor (thesis Eq. 3.4-3.10, Eq. 3.10 in its corrected form),
// one output row at a time (rows are independent):
//   y_k = M x_k + b,   A = [x_k; 1] (4 x K),  A~ = [y_k] (3 x K),  W = diag(n_k) samples per pose
//   [M b] = A~ W A^T (A W A^T)^-1            (Eq. 3.10 corrected, weighted)
// solved per row with a column-pivoting QR of W^1/2 A^T (never forming the normal equations).
// Uncertainty: a pose mean has variance v_k = sigma_ki^2 / n_k + c_ki (sigma_ki^2 the sample variance
// within the pose, c_ki the correlated excess of correlated_noise.hpp), so row i's parameters have
// covariance (sandwich through the normal equations, weights n_k)
//   C_i = (A W A^T)^-1 (sum_k n_k^2 v_k a_k a_k^T) (A W A^T)^-1
// The scale and cross-axis terms, when every row gives its segments' windows and the recordings'
// excess c (flicker_c): the excess is flicker with the generalised covariance of
// flicker_kernel.hpp, exact for every combination of window means whose weights sum to zero within
// a recording (the two-point slopes of classical.cpp are such differences); the level of each
// recording (its sample-weighted mean over its windows), which a term of poses pooled from several
// recordings also weighs, has the pooled pose's variance c sum_j mbar_j^2 (correlated_noise.hpp):
//   cov(z_j, z_m) = h (k(j, m) + kappa_f)   (windows j, m of recording f; 0 across recordings)
//   h = c / (2 ln 2),  kappa_f = c |mbar_f|^2 / h - mbar_f^T K_f mbar_f,  mbar_f,j = n_j / N_f
//   C_i = (A W A^T)^-1 (sum_k n_k sigma_ki^2 a_k a_k^T + V Sigma V^T) (A W A^T)^-1,
//   V_pj = n_k a_k,p n_j / N_k   (window j of pose k: its share of the pose mean)
// When the rows give where the flicker's band ends (flicker_tau_max > 0, calibrate's
// --gyro-flicker-tau-max: flicker_band_kernel.hpp) the window means' covariance is a proper one,
//   cov(z_j, z_m) = h k_band(j, m)   (within a recording; 0 across), no level convention,
// and it gives every term its variance, the bias included (a bias is a combination whose weights sum
// to 1: the flicker below the recordings' frequencies, which the band's end bounds). c is an
// estimate (flicker_c_sigma its 1-sigma, from the static segments' scatter); its error is paid for
// as in session_flicker.hpp: per term, U the flicker's variance per unit c and W the rest (white +
// walk),   var = W + c U + U^2 sigma_c^2 / (W + (c + sigma_c) U).
// Without the band's end a bias is no such difference: its flicker about the true bias depends on the
// flicker below the recordings' frequencies, which they do not show. It (and every term when a row
// has no windows)
// keeps the excess either independent from pose to pose or common to all poses of one recording
// (slow flicker, drift: files independent; each pose's share of a file by its samples),
//   C_i,common = (A W A^T)^-1 (sum_k n_k sigma_ki^2 a_k a_k^T + sum_f g_f g_f^T) (A W A^T)^-1,
//   g_f = sum_k n_k share_kf sqrt(c_ki) a_k,
// the larger variance of the two per parameter; plus (when the rows carry a random walk K) the walk's
//   (A W A^T)^-1 (sum_k sum_l n_k n_l K^2 G_kl a_k a_l^T) (A W A^T)^-1     (random_walk_noise.hpp)
// -> matrix_sigma / bias_sigma; with c = 0 (white noise
// alone) -> matrix_sigma_white / bias_sigma_white. Units: M dimensionless, b and residuals in the sensor's
// units (rad/s, m/s^2).
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace imucal::host::calib {

// One segment of a pose (a window of a recording; calib/observations.hpp PoseWindow).
struct FitWindow {
  std::size_t file = 0;
  double t_start = 0.0, t_end = 0.0;  // s
  double samples = 0.0;
};

struct FitRow {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // true input
  double y = 0.0;                               // pose mean of this output axis
  double var = 0.0;                             // per-sample variance of this output axis
  double n = 0.0;                               // samples (the weight)
  double excess = 0.0;  // variance of the pose mean beyond white noise (correlated_noise.hpp)
  std::vector<std::pair<std::size_t, double>> file_share;  // (recording, fraction of the samples)
  // The bias's rate random walk (random_walk_noise.hpp): cov(y_k, y_l) += walk2 walk_kernel_k[pose_l].
  std::size_t pose = 0;             // the pose's index (into walk_kernel)
  std::vector<double> walk_kernel;  // G(this pose, q) over every pose q, s; empty: no walk
  double walk2 = 0.0;               // K^2 of this output axis, units^2 / s
  // The flicker from where the pose's segments lie (flicker_kernel.hpp): its windows and the
  // recordings' excess c of this output axis (units^2); empty: the independent / common excess.
  std::vector<FitWindow> windows;
  double flicker_c = 0.0;
  double flicker_tau_max = 0.0;  // s: where the flicker's band ends (flicker_band_kernel.hpp); 0: unbounded
  double flicker_c_sigma = 0.0;  // 1-sigma of flicker_c (units^2; used with flicker_tau_max only)
};
using SensorRows = std::array<std::vector<FitRow>, 3>;  // by output axis

struct SensorEstimate {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();    // M = I + S + N
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // b
  Eigen::Matrix3d matrix_sigma = Eigen::Matrix3d::Zero();  // 1-sigma of each M_ij (0: not estimated)
  Eigen::Vector3d bias_sigma = Eigen::Vector3d::Zero();    // 1-sigma of b
  // The same from white noise alone (sigma_white: the within-pose variance / samples); <= the above.
  Eigen::Matrix3d matrix_sigma_white = Eigen::Matrix3d::Zero();
  Eigen::Vector3d bias_sigma_white = Eigen::Vector3d::Zero();
};

struct FitQuality {
  Eigen::Vector3d residual_rms = Eigen::Vector3d::Zero();  // sample-weighted RMS of y - (M x + b)
  double condition = 0.0;                                  // largest over rows of cond(W^1/2 A^T), 2-norm
  // sqrt(chi^2 / (K - 4)), chi^2 = sum_k r_k^2 n_k / sigma_k^2: ~1 when the residuals are white
  // noise; larger means unmodelled errors or correlated noise (then sigma is optimistic). 0: K <= 4.
  Eigen::Vector3d birge_ratio = Eigen::Vector3d::Zero();
  // Whether the poses fit y = M x + b at all, whatever the method (the classical ones leave terms
  // out by design): the generalised least squares fit of the rows that carry a noise estimate
  // (var > 0), each weighted by its pose mean's variance
  //   v_k = var_k / n_k + excess_k + K^2 G_kk + (1e-6 max_l |y_l|)^2
  // (white + the correlated excess of correlated_noise.hpp + a given random walk, G_kk its pose's
  // own term from the recording's start (random_walk_noise.hpp), + a resolution of 1 ppm of the
  // largest pose mean, in the output's units: ~1e-6 rad/s at a 1 rad/s table, ~1e-5 m/s^2 under
  // gravity, 0.016 counts at 16384 counts/g; a misfit below it is none anyone can act on, and a
  // noise-free recording's deterministic 1e-8 is not one), units^2;
  //   chi2 = sum_k r_k^2 / v_k,  misfit_ratio = sqrt(chi2 / (K' - 4)),
  //   misfit_p = P(chi^2(K' - 4) >= chi2),   K' = misfit_poses, the rows used.
  // NaN (not tested) when K' <= 4 or the design has rank < 4. A small p means the poses miss the
  // linear model by more than their noise (poses off level, truth inputs wrong, a nonlinear sensor,
  // temperature): a systematic error no sigma covers. Conservative where the poses of one recording
  // share slow flicker or a walk (the fit's bias absorbs their common part, G_kk counts it); the
  // band floors of --noise-from / --*-flicker-tau-max are not in v_k.
  Eigen::Vector3d misfit_ratio = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d misfit_p = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::array<int, 3> misfit_poses{{0, 0, 0}};
  std::array<int, 3> poses{{0, 0, 0}};
};

// Throws std::invalid_argument naming the output axis when its 4 parameters are not observable.
SensorEstimate fit_rows(const SensorRows& rows);
// Whether fit_rows' sigma of this output row has a flicker part: its c > 0 (the excess, or the
// band's floor), or the band's end with every row's windows pays for c's own error (c_sigma > 0).
// Else the sigma is white noise (and a given random walk) only: no_flicker_axes in CAL.json.
bool sigma_has_flicker(const std::vector<FitRow>& rows);
FitQuality assess(const SensorEstimate& est, const SensorRows& rows);

}  // namespace imucal::host::calib
