#include "reference/forward_pass.hpp"

#include <string>

#include "io/errors.hpp"

namespace imucal::host {

ForwardPass::ForwardPass(const Model& m) : state_(std::make_unique<nn::NetworkState<double>>()) {
  if (!make_correction_params(m.accel.matrix, m.accel.bias, m.gyro.matrix, m.gyro.bias, m.gyro_g_sensitivity,
                              cal_)) {
    throw InputError("model: a calibration matrix is singular");
  }
  convert_temperature_terms(m.temperature, cal_.temp);
  limits_.gyro_range = static_cast<double>(m.gyro.range);
  limits_.accel_range = static_cast<double>(m.accel.range);
  const imucal_status_t st = nn::make_network_params(m.nn, net_);
  if (st != IMUCAL_OK) {
    throw InputError(std::string("model: network refused: ") + imucal_status_name(st));
  }
  weights_.assign(m.nn.weights, m.nn.weights + m.nn.n_weights);
  nn::fold_lstm_biases(net_, weights_.data());
  state_->reset();
}

void ForwardPass::reset() { state_->reset(); }

std::uint32_t ForwardPass::correct(const Sample7& in, double gyro_out[3], double accel_out[3]) {
  return correct_sample<double, nn::ExactActivations>(cal_, limits_, net_, weights_.data(), *state_, in.gyro,
                                                      in.accel, in.temp, gyro_out, accel_out);
}

}  // namespace imucal::host
