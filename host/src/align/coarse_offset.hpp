// The coarse time offset of two recordings from the cross-correlation of their angular-rate norms
// (rotation between the frames does not matter), then a sub-sample refinement:
//   1. each norm |w| (rad/s) is averaged into cells of a common grid of step h_c (s) from its own
//      first sample (empty cells interpolated), the mean removed;
//   2. c(L) = sum_j a_j b_j+L (FFT, zero-padded) over every lag L with an overlap of at least
//      min_overlap of the shorter recording and, when given, |lag - lag_centre| <= max_lag (s);
//      of its 9 highest local maxima, the one with the highest overlap-normalised (Pearson)
//      correlation is the peak L0; the ambiguity ratio = the best Pearson of the others outside the
//      main lobe (twice the width where c first falls below half of c(L0)) / the Pearson at L0;
//   3. on a fine grid (step h_f = the smaller median sample step; norms linearly interpolated) the
//      overlap-normalised (Pearson) correlation at integer lags within 2 h_c + 2 h_f of L0 h_c, and
//      a 3-point parabola through its maximum gives the lag to a fraction of h_f.
// Lag convention: the reference's time since its first stamp = IMU time since its first sample + lag.
#pragma once

#include <optional>
#include <vector>

namespace imucal::host::align {

struct CoarseOptions {
  double min_overlap = 0.5;          // fraction of the shorter recording
  std::optional<double> lag_centre;  // s (relative lag); with max_lag
  std::optional<double> max_lag;     // s
  double max_cells = 262144.0;       // coarse grid cells per recording at most
};

struct CoarseResult {
  double lag_coarse = 0.0;   // s, L0 h_c
  double lag = 0.0;          // s, refined
  double coarse_step = 0.0;  // s, h_c
  double fine_step = 0.0;    // s, h_f
  double pearson = 0.0;      // normalised correlation at the refined peak's integer lag
  double ambiguity = 0.0;    // Pearson of the second peak / of the main peak, 0 if none
  double second_lag = 0.0;   // s, where the second peak is
};

// The initial skew of a long recording: the record cut into chunks of chunk_s (at least 2 of them),
// each chunk's lag found as in step 3 within +-(max_skew T + 2 h_c) of `lag` (T the IMU's span), and a
// straight line lag(t) = lag_mid + skew (t - t_mid) fitted to the chunks whose Pearson peak is at
// least 0.5, each within 3 median absolute deviations of the line of the others' median slope.
// Returns skew 0 and the coarse lag with fewer than 3 such chunks.
struct SkewStart {
  double skew = 0.0;
  double lag_at_half = 0.0;  // s, the line's lag at half the IMU's span (T / 2)
  int chunks = 0;
};
SkewStart chunk_skew(const std::vector<double>& t_imu, const std::vector<double>& n_imu,
                     const std::vector<double>& t_ref, const std::vector<double>& n_ref,
                     const CoarseResult& coarse, double chunk_s, double max_skew);

// t_*: increasing times (s since each recording's first sample); n_*: the norms there (rad/s).
CoarseResult coarse_offset(const std::vector<double>& t_imu, const std::vector<double>& n_imu,
                           const std::vector<double>& t_ref, const std::vector<double>& n_ref,
                           const CoarseOptions& opt);

}  // namespace imucal::host::align
