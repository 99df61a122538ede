#include "sim/deterministic_errors.hpp"

#include "imucal/error_model.hpp"

namespace imucal::host::sim {
namespace {

void to_array(const Eigen::Matrix3d& m, double out[9]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
}

}  // namespace

DeterministicErrors::Extra DeterministicErrors::extra_of(const SensorSpec& s) {
  Extra e;
  for (int i = 0; i < 3; ++i) {
    e.k2[i] = s.scale_quadratic(i);
    e.bias_tc[i] = s.bias_tempco(i);
    e.scale_tc[i] = s.scale_tempco(i);
    e.any = e.any || e.k2[i] != 0.0 || e.bias_tc[i] != 0.0 || e.scale_tc[i] != 0.0;
  }
  return e;
}

DeterministicErrors::DeterministicErrors(const ImuSpec& spec)
    : use_g_(!spec.g_sensitivity.isZero(0.0)),
      reference_c_(spec.temperature.reference_c),
      gyro_(extra_of(spec.gyro)),
      accel_(extra_of(spec.accel)) {
  to_array(spec.gyro.matrix(), mg_);
  to_array(spec.accel.matrix(), ma_);
  to_array(spec.g_sensitivity, gs_);
  for (int i = 0; i < 3; ++i) {
    bg_[i] = spec.gyro.bias(i);
    ba_[i] = spec.accel.bias(i);
  }
}

void DeterministicErrors::add_extra(const Extra& e, const double x[3], double dT, double y[3]) {
  for (int i = 0; i < 3; ++i) {
    if (e.bias_tc[i] != 0.0) y[i] += e.bias_tc[i] * dT;
    if (e.scale_tc[i] != 0.0) y[i] += e.scale_tc[i] * dT * x[i];
    if (e.k2[i] != 0.0) y[i] += e.k2[i] * x[i] * x[i];
  }
}

void DeterministicErrors::output(const double w[3], const double f[3], double temp_c, double gyro_out[3],
                                 double accel_out[3]) const {
  sensor_forward(mg_, bg_, w, gyro_out, use_g_ ? gs_ : nullptr, use_g_ ? f : nullptr);
  sensor_forward(ma_, ba_, f, accel_out);
  const double dT = temp_c - reference_c_;
  if (gyro_.any) add_extra(gyro_, w, dT, gyro_out);
  if (accel_.any) add_extra(accel_, f, dT, accel_out);
}

void deterministic_output(const ImuSpec& spec, const double w[3], const double f[3], double temp_c,
                          double gyro_out[3], double accel_out[3]) {
  DeterministicErrors(spec).output(w, f, temp_c, gyro_out, accel_out);
}

}  // namespace imucal::host::sim
