// `imucal align` in process: the clock of a reference recorded on its own clock estimated against
// an IMU recording, and the IMU recording with truth columns from the reference (docs/align.md).
// Convention: t_ref = (1 + skew) * t_imu + offset, both in s on each file's own clock (t as the
// files give it, after --time-unit), skew dimensionless (reported in ppm). Because the offset is
// defined at t_imu = 0, it carries skew * t_imu of the skew's uncertainty; offset_mid (t_ref - t_imu
// at t_mid, the mean IMU time of the samples used) is the better-determined figure.
// Steps: reference signal (reference_signal.hpp) -> motion check (std of the reference's rate norm
// at least min_motion) -> both smoothed (gaussian_smooth.hpp) -> coarse_offset (refused if ambiguous) ->
// chunk_skew -> fit_clock (masking) -> sigma check (sigma of offset_mid at most max_sigma_periods IMU sample
// periods) -> frame (same: the rotation R fitted anyway must be within max_frame_deg of identity; fit: R =
// Kabsch) -> truth columns:
//   rate        true_gx..gz = R v(tau); with ax..az in the reference true_ax..az = R a(tau), else NaN
//   quaternion  true_g = R (w_nb^b + R_bn w_ie^n), true_a = R R_bn [0, 0, g]   (attitude-derived:
//               gravity only, the linear acceleration is not in a quaternion)
//   angle       q_nb = Rz(heading0 + theta) q_up (q_up turns the body axis to Up);
//               true_g = axis dtheta/dt + R_bn w_ie^n, true_a = R_bn [0, 0, g],
//               true_heading = heading0 + theta (rad)
//   w_ie^n = Omega [0, cos lat, sin lat] (ENU), g = normal gravity at lat or the IMU's
//   gravity_m_s2; every row the reference does not cover or that is masked gets NaN truth; the
//   column align_residual (|r|, rad/s, clock_fit.hpp) and the text column align_state
//   (used | masked | uncovered) are added.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "align/clock_fit.hpp"
#include "align/coarse_offset.hpp"
#include "align/reference_series.hpp"
#include "io/recording.hpp"

namespace imucal::host::align {

struct AlignOptions {
  CoarseOptions coarse;  // lag_centre / max_lag are set from offset_guess / max_offset
  FitOptions fit;
  std::optional<double> offset_guess;  // s, absolute (the convention's offset at skew 0)
  std::optional<double> max_offset;    // s, search |offset - offset_guess| <= max_offset
  std::string frame = "same";          // same | fit (rate and quaternion references)
  double min_motion = 0.05;            // rad/s
  double max_ambiguity = 0.9;
  double max_sigma_periods = 0.5;
  double max_frame_deg = 5.0;
  double chunk_s = 60.0;
  std::optional<double> smooth_s;  // s, Gaussian sigma of the fit's smoothing; default the
                                   // longer sample period; 0: none             // initial skew from chunks of
                                   // this length (coarse_offset.hpp)
  std::optional<double> latitude_deg;  // deg; default: the IMU's latitude_deg metadata
  double heading0_deg = 0.0;
  bool replace = false;
};

struct AlignResult {
  Recording recording;
  CoarseResult coarse;
  ClockFit fit;
  long double offset_s = 0.0L, offset_mid_s = 0.0L, t_mid_s = 0.0L;
  double offset_sigma_s = 0.0, offset_mid_sigma_s = 0.0, skew_ppm = 0.0, skew_sigma_ppm = 0.0;
  double coarse_offset_s = 0.0;  // the coarse estimate (refined lag, skew 0), absolute
  double skew_start_ppm = 0.0;   // the chunks' initial skew
  int skew_chunks = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // reference frame -> IMU frame
  double rotation_deg = 0.0;
  double smooth_s = 0.0;
  double imu_period_s = 0.0, reference_period_s = 0.0, motion_rad_s = 0.0;
  std::size_t rows_truth = 0, rows_masked = 0, rows_uncovered = 0;
};

// imu: t (s), gx gy gz (rad/s). Throws InputError with the reason when it cannot align.
AlignResult align_recording(const Recording& imu, const ReferenceSeries& ref, const AlignOptions& opt);

}  // namespace imucal::host::align
