// A blob's classical correction and network prepared as the runtime's load() prepares them (LSTM
// biases folded, matrices in panels), in the fixed-capacity forms of correction.hpp/network.hpp:
// for running the runtime's float path with another activation policy beside the runtime (whose
// working weights are private). Heap only (the Model holds kMaxNnWeights floats).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "imucal/blob_codec.hpp"
#include "imucal/correction.hpp"
#include "imucal/model.hpp"
#include "imucal/runtime.hpp"

namespace imucal::testing {

struct PreparedFloat {
  std::unique_ptr<Model> m = std::make_unique<Model>();
  CorrectionParams<float> cal{};
  SampleLimits<float> lim{};
  nn::NetworkParams<float> net{};
  std::unique_ptr<nn::NetworkState<float>> st = std::make_unique<nn::NetworkState<float>>();
  imucal_status_t status = IMUCAL_ERR_NOT_LOADED;

  // pack = false keeps the blob's row-major weights (the row-major kernels, as the host runs them).
  explicit PreparedFloat(const std::vector<std::uint8_t>& blob, bool pack = true) {
    status = blob_parse(blob.data(), blob.size(), *m);
    if (status != IMUCAL_OK) return;
    if (!make_correction_params(m->accel.matrix, m->accel.bias, m->gyro.matrix, m->gyro.bias,
                                m->gyro_g_sensitivity, cal)) {
      status = IMUCAL_ERR_SINGULAR;
      return;
    }
    convert_temperature_terms(m->temperature, cal.temp);
    lim.gyro_range = m->gyro.range;
    lim.accel_range = m->accel.range;
    status = nn::make_network_params(m->nn, net);
    if (status != IMUCAL_OK) return;
    nn::fold_lstm_biases(net, m->nn.weights);
    if (pack) nn::pack_network(net, m->nn.weights, st->load_scratch(), net.output_std);
    st->reset();
  }

  template <typename Act>
  std::uint32_t step(const ImuSample& in, CorrectedSample& out) {
    return correct_sample<float, Act>(cal, lim, net, m->nn.weights, *st, in.gyro, in.accel, in.temp, out.gyro,
                                      out.accel);
  }
};

}  // namespace imucal::testing
