// The "fit" calibration of `imucal train` (docs/training.md): least squares of the error model
//   measured gyro  = M_g true_rate + G true_accel + b_g     (rad/s)
//   measured accel = M_a true_accel + b_a                   (m/s^2)
// over every sample of the recordings with finite values (NaN truth = the rows `imucal truth` masks), against
// their truth columns true_gx..true_az (simulated or reference-instrument data). Regularised towards M = I, b
// = 0, G = 0 so that an axis the recordings do not excite keeps its prior; G only when the true specific
// force varies on every axis.
#pragma once

#include <string>
#include <vector>

#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

// Throws InputError naming `source` when a column is missing or fewer than 8 rows are finite.
Calibration fit_truth_calibration(const std::vector<Recording>& recs, const std::string& source);

}  // namespace imucal::host::calib
