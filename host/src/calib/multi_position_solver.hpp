// The Ceres settings both multi-position fits (accel: multi_position_accel.hpp, gyro:
// multi_position_gyro.hpp) solve with: Levenberg-Marquardt on a dense QR, up to 200 iterations,
// function / parameter tolerance 1e-14, gradient tolerance 1e-16, silent.
#pragma once

#include <ceres/ceres.h>

namespace imucal::host::calib {

ceres::Solver::Options multi_position_solver_options();

}  // namespace imucal::host::calib
