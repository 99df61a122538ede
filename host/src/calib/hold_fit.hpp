// `imucal calibrate --method holds`: the structured classical model (structured_row_fit.hpp: bias,
// M, the quadratic scale q, the gyro g-sensitivity G and temperature polynomials of degree N in
// T - T_ref) fitted on the means of holds against the recording's truth columns (true_gx..true_az:
// a rate table's protocol through `imucal truth`, an aligned reference, or the simulator). A hold
// is a run of rows whose truth stays within kHoldTolerance of its first row (rad/s, m/s^2); each
// hold loses `guard_s` at both ends and is cut into windows of ~`window_s`, and each window gives
// one observation per row: the mean measured value against the mean truth and mean temperature.
// Means of holds, not samples: the noise averages out of the inputs (errors-in-variables), and
// the fit learns the sensor's error function rather than the training levels' distribution.
// Per row, q is fitted when its true input takes three or more distinct levels, G (gyro rows) when
// the windows' specific forces span three directions; the console names what was not fitted.
// A rate table with each axis up in turn gives three directions of f but only one sign each: row i
// sees b_i + G_i . f at three f, four unknowns, so G is not fitted. A six-position recording with
// truth (`imucal truth` from its protocol) among the inputs adds each axis down: its static holds
// observe G (and the accelerometer) jointly with the rate holds, at its own temperature.
// A row whose remaining parameters are not observable (e.g. an accelerometer row from poses with
// every axis up but none down: bias and scale confounded) is refused with what to record, unless
// `accel_from` supplies the accelerometer part (a CAL.json from a six-position test).
// G's 1-sigma (quality.gyro.g_sensitivity_sigma) is from the windows' residual scatter
// (structured_row_fit.hpp).
// Units: the recording's (rad/s, m/s^2), T deg C.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

inline constexpr double kHoldToleranceRadS = 1e-3;  // truth rate within this of the hold's start, rad/s
inline constexpr double kHoldToleranceMS2 = 2e-2;   // truth specific force within this, m/s^2

struct HoldFitOptions {
  int degree = 1;                 // N of the temperature polynomials, 0..3 (q needs N >= 1: blob format)
  std::optional<double> t_ref_c;  // deg C; unset: middle of the fitted range
  double window_s = 10.0;         // s, the length of one observation
  double guard_s = 0.5;           // s left out at each end of a hold (sensor filters, servo settling)
  const Calibration* accel_from = nullptr;  // accelerometer part (with its temperature terms) taken from here
};

struct HoldFitResult {
  Calibration calibration;
  std::string summary;  // console lines, units named
};

// Throws InputError naming the files on missing columns, no holds, a span too narrow for the degree
// or an unobservable row.
HoldFitResult fit_on_holds(const std::vector<Recording>& recs, const HoldFitOptions& opt);

}  // namespace imucal::host::calib
