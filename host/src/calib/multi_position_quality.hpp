// The "quality" object a multi-position calibration writes into CAL.json (multi_position.hpp):
// method and reference, gravity (m/s^2), the detector's settings and chosen threshold
// ((recording units)^2), every multiplier tried, the poses (start/end s, samples, unit gravity
// direction), the pose-geometry condition, per sensor the residual RMS (accel m/s^2, gyro rad), the
// iterations and the 1-sigma of M and b (b in the recording's units, M in counts per m/s2 / per
// rad/s for counts, else dimensionless), the gyro bias prior, how far the unit turned (rad) and
// the notes (the Earth's rate is not modelled; weak excitation; ill-conditioned geometry).
#pragma once

#include <nlohmann/json.hpp>

#include "calib/multi_position.hpp"
#include "calib/multi_position_accel.hpp"
#include "calib/multi_position_gyro.hpp"
#include "calib/static_detector.hpp"

namespace imucal::host::calib {

// `res` with its poses, search, threshold, estimates, residuals, warning and the calibration's
// units filled.
nlohmann::json multi_position_quality(const MultiPositionOptions& opt, const StaticNoise& noise,
                                      const MultiPositionResult& res, const AccelResult& accel,
                                      const GyroResult& gyro);

}  // namespace imucal::host::calib
