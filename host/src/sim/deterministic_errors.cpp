#include "sim/deterministic_errors.hpp"

#include "model/classical_params.hpp"

namespace imucal::host::sim {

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
    : linear_(classical_model(spec.truth())),
      reference_c_(spec.temperature.reference_c),
      gyro_(extra_of(spec.gyro)),
      accel_(extra_of(spec.accel)) {}

void DeterministicErrors::add_extra(const Extra& e, const double x[3], double dT, double y[3]) {
  for (int i = 0; i < 3; ++i) {
    if (e.bias_tc[i] != 0.0) y[i] += e.bias_tc[i] * dT;
    if (e.scale_tc[i] != 0.0) y[i] += e.scale_tc[i] * dT * x[i];
    if (e.k2[i] != 0.0) y[i] += e.k2[i] * x[i] * x[i];
  }
}

void DeterministicErrors::output(const double w[3], const double f[3], double temp_c, double gyro_out[3],
                                 double accel_out[3]) const {
  forward_classical(linear_, w, f, gyro_out, accel_out);
  const double dT = temp_c - reference_c_;
  if (gyro_.any) add_extra(gyro_, w, dT, gyro_out);
  if (accel_.any) add_extra(accel_, f, dT, accel_out);
}

void deterministic_output(const ImuSpec& spec, const double w[3], const double f[3], double temp_c,
                          double gyro_out[3], double accel_out[3]) {
  DeterministicErrors(spec).output(w, f, temp_c, gyro_out, accel_out);
}

}  // namespace imucal::host::sim
