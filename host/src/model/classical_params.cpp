// A host Calibration copied into common/'s ClassicalModel / CorrectionParams (classical_params.hpp).
#include "model/classical_params.hpp"

#include "io/errors.hpp"

namespace imucal::host {
namespace {

void to_array(const Eigen::Matrix3d& m, double out[9]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
}

}  // namespace

ClassicalModel<double> classical_model(const Calibration& cal) {
  ClassicalModel<double> m{};
  to_array(cal.accel.matrix, m.accel_matrix);
  to_array(cal.gyro.matrix, m.gyro_matrix);
  const Eigen::Matrix3d g = cal.has_g_sensitivity ? cal.g_sensitivity : Eigen::Matrix3d::Zero().eval();
  to_array(g, m.gyro_g_sens);
  for (int i = 0; i < 3; ++i) {
    m.accel_bias[i] = cal.accel.bias(i);
    m.gyro_bias[i] = cal.gyro.bias(i);
  }
  m.use_g_sens = false;
  for (double v : m.gyro_g_sens) m.use_g_sens = m.use_g_sens || v != 0.0;
  return m;
}

CorrectionParams<double> correction_params(const Calibration& cal) {
  CorrectionParams<double> p{};
  if (!make_correction_params(classical_model(cal), p)) throw InputError("calibration: a matrix is singular");
  p.temp = cal.temperature;
  return p;
}

}  // namespace imucal::host
