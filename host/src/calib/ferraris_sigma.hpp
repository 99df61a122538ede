// 1-sigma of the Ferraris closed form (calib/ferraris_closed_form.hpp) from the noise of its nine
// section means, by first-order propagation: Cov(p) = J Cov(mean) J^T, J = dp / dmean (54 means:
// 6 channels x 9 sections) by central differences of the closed form (linear in the gyro means,
// smooth in the accel means through M_a^-1; step 1e-6 max(1, |mean|)).
// Noise of one channel (the six are independent), from the six static sections (the sensor sees a
// constant input there), rows [b, e) of n samples each:
//   white   s^2 = sum (x_k+1 - x_k)^2 / (2 sum (n - 1))   the one-sample Allan variance, pooled: the
//           white level, free of flicker and drift; a section mean's share s^2 / n_j
//   flicker c = max(0, mean of block_excess over the sections) (calib/block_excess.hpp: the Allan
//           variance at a quarter section beyond white), c_sigma its standard error over them. Two
//           section means covary as c + h (k(j, l) - kbar), h = c / (2 ln 2), k the 1/f window kernel
//           (calib/flicker_kernel.hpp), kbar = u^T k u for u the static sections' sample weights (b_g's):
//           every combination whose weights sum to 0 (a difference: M_a, G, the rotation's bias-
//           corrected sum) has 1/f's exact variance, whatever the constant; the constant makes the
//           static mean's own flicker c, the floor: the Allan variance at the session's length, as the
//           floor is flat (1/f alone has no finite variance; the wander the whole session shares,
//           which the sections' own scatter cannot show, is what limits b_g and b_a). c's own error is
//           paid as flicker_excess_with_level_error does per parameter.
//   walk    K^2 walk_window_cov (calib/random_walk_noise.hpp) when K is given (recording units/sqrt(s)).
// What it leaves out (the closed form's model error, not noise): the Earth's rate (ignored without a
// latitude; with one its horizontal part, calib/ferraris_earth_rate.hpp), a turn that is not exactly
// rotation_rad, and a sensor outside measured = M true + (G f) + b. The Jacobian is the closed form's
// without the Earth-rate correction (which shifts the means by constants: 1e-4 relative).
// c's own error is paid per channel, on that channel's share of a parameter's variance (for M_g's
// small accel terms this errs wide).
// Units: the recording's, squared for the variances; s for the times.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "calib/ferraris_closed_form.hpp"

namespace imucal::host::calib {

struct FerrarisChannelNoise {
  double white = 0.0;            // s^2, per sample
  double flicker_c = 0.0;        // c, a section mean's excess
  double flicker_c_sigma = 0.0;  // its 1-sigma
  double random_walk = 0.0;      // K, per sqrt(s) (0: not modelled)
};

using FerrarisNoise = std::array<FerrarisChannelNoise, 6>;  // ax ay az gx gy gz

// White and flicker of each channel from the static sections' rows (sections shorter than 40
// samples give no excess); K left 0.
FerrarisNoise ferraris_noise(const std::array<const std::vector<double>*, 6>& channels,
                             const std::array<std::pair<std::size_t, std::size_t>, 6>& static_rows);

struct FerrarisSigma {
  Eigen::Matrix<double, kFerrarisParams, 1> sigma, sigma_white;  // ferraris_param_vector's order
};

FerrarisSigma ferraris_sigma(const FerrarisSections& s, const FerrarisNoise& noise, double rate_hz,
                             double gravity, double rotation_rad);

}  // namespace imucal::host::calib
