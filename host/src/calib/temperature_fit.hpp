// Temperature terms of the classical calibration (`imucal calibrate --method lsq --temp-degree N`),
// fitted on the static and rate segments of recordings made at several temperatures or over a
// temperature ramp. The model (common/include/imucal/temperature.hpp), per sensor and output axis i:
//   y_i = b_i + beta_i(dT) + (u_i + q_i u_i^2) / (1 + kappa_i(dT)),   u_i = M_i . x (+ G_i . f),
//   dT = T - T_ref (deg C); G_i . f only on gyro rows, f the window's true specific force (m/s^2)
//   beta_i = sum_{n=1..N} beta_in dT^n,  kappa_i = sum_{n=1..N} kappa_in dT^n
// x the true input of the segment (observations.hpp: gravity / table rate + Earth rate), y the
// mean of one window of it and T the window's mean temp. Each segment is cut into windows of about
// kTemperatureWindowS (a rate segment into whole turns, so the horizontal Earth rate still averages
// out), so a segment recorded during a ramp gives one observation per window. Per output row the
// 5 + 2N parameters (b_i, M_i, beta_i, kappa_i, q_i; 4 + 2N without `quadratic`; + 3 for a gyro
// row's G_i when its windows' specific forces span three directions) are fitted by
// Gauss-Newton on the sample-weighted squared residuals, from the linear solution with kappa = q = 0
// (q is observable from the six-position poses at +g, -g, 0 on each accel axis and the rate test's
// +K, -K, 0 on each gyro axis); dT is scaled to [-1, 1] inside the solver so that the columns are comparable.
// Refused (InputError naming the files, the row and the span needed) when the windows used by a row
// span less than kMinSpanPerDegreeK * N kelvin, overall or among the windows that excite its scale
// (|x_i| above half its largest value), or when the columns are rank-deficient.
// T_ref: --temp-ref, else the middle of the fitted range [T_min, T_max] (the windows' mean temps).
// Units: gyro rad/s, accel m/s^2 (the recording's), T deg C; coefficients per degC^n.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/calibrate.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

inline constexpr double kTemperatureWindowS = 10.0;  // s, the length of one observation
inline constexpr double kMinSpanPerDegreeK = 5.0;    // K of temperature span needed per degree

struct TemperatureFitOptions {
  int degree = 1;                 // N, 1..3
  std::optional<double> t_ref_c;  // deg C; unset: middle of the fitted range
  double rate_ref_rad_s = 1.0;    // K of the rate test (as the linear fit's)
  double rate_tolerance = 0.05;   // as the linear fit's
  double window_s = kTemperatureWindowS;
  bool quadratic = true;  // fit the quadratic scale q_i too (always from the CLI's --temp-degree)
  // fit the gyro g-sensitivity G too (rows whose windows' specific forces span three directions;
  // always from the CLI's --temp-degree)
  bool g_sensitivity = true;
};

struct TemperatureFitResult {
  Calibration calibration;  // `linear`'s with M, b at T_ref and the temperature terms
  std::string summary;      // lines for the console (units named)
};

// `linear` is calibrate_detailed()'s result on the same recordings (segments, site, calibration);
// its quality gets a "temperature" object (fitted range, windows, residual RMS per axis with and
// without the terms, units).
TemperatureFitResult fit_temperature_terms(const std::vector<Recording>& recs,
                                           const CalibrationResult& linear, const TemperatureFitOptions& opt);

}  // namespace imucal::host::calib
