// imucal::Runtime: load() validates and precomputes; correct() is the per-sample path.
#include "imucal/runtime.hpp"

#include <cmath>
#include <limits>

#include "imucal/blob_codec.hpp"

namespace imucal {
namespace {

void fill_nan3(float v[3]) noexcept {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  v[0] = nan;
  v[1] = nan;
  v[2] = nan;
}

}  // namespace

imucal_status_t Runtime::load(const std::uint8_t* data, std::size_t size) noexcept {
  loaded_ = false;
  identity_ = false;
  imucal_status_t st = blob_parse(data, size, model_);
  if (st != IMUCAL_OK) return st;
  if (!make_correction_params(model_.accel.matrix, model_.accel.bias, model_.gyro.matrix,
                              model_.gyro.bias, model_.gyro_g_sensitivity, params_)) {
    return IMUCAL_ERR_SINGULAR;
  }
  convert_temperature_terms(model_.temperature, params_.temp);
  limits_.gyro_range = model_.gyro.range;
  limits_.accel_range = model_.accel.range;
  st = nn::make_network_params(model_.nn, net_);
  if (st != IMUCAL_OK) return st;
  nn::fold_lstm_biases(net_, model_.nn.weights);
  nn::pack_network(net_, model_.nn.weights, state_.load_scratch());
  state_.reset();
  loaded_ = true;
  return IMUCAL_OK;
}

void Runtime::load_identity() noexcept {
  loaded_ = false;
  identity_ = true;
}

void Runtime::reset() noexcept { state_.reset(); }

std::uint32_t Runtime::correct(const ImuSample& in, CorrectedSample& out) noexcept {
  if (!loaded_ && identity_) {
    std::uint32_t flags = IMUCAL_SAMPLE_UNCALIBRATED;
    for (int i = 0; i < 3; ++i) {
      out.gyro[i] = in.gyro[i];
      out.accel[i] = in.accel[i];
      if (!std::isfinite(in.gyro[i])) flags |= IMUCAL_SAMPLE_GYRO_NON_FINITE;
      if (!std::isfinite(in.accel[i])) flags |= IMUCAL_SAMPLE_ACCEL_NON_FINITE;
    }
    return flags;
  }
  if (!loaded_) {
    fill_nan3(out.gyro);
    fill_nan3(out.accel);
    return IMUCAL_SAMPLE_NOT_LOADED;
  }
  return correct_sample<float, nn::TargetActivations>(params_, limits_, net_, model_.nn.weights,
                                                      state_, in.gyro, in.accel, in.temp, out.gyro,
                                                      out.accel);
}

}  // namespace imucal
