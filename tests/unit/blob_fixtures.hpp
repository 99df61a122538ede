// Shared fixtures for the blob tests: a typical calibration-only model and a model with a
// network, and a helper that re-seals a blob's CRCs after a deliberate edit.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "imucal/blob_codec.hpp"
#include "imucal/byte_io.hpp"
#include "imucal/crc32.hpp"

namespace fixtures {

inline imucal::Model calibration_model() {
  imucal::Model m;
  std::strcpy(m.sensor_id, "xsens-mti-g-710");
  m.sample_rate_hz = 200.0f;
  const float gm[9] = {1.0015f, 8e-4f, -5e-4f, -6e-4f, 0.9985f, 7e-4f, 4e-4f, -9e-4f, 1.0015f};
  const float am[9] = {1.01f, 6e-4f, -3e-4f, 2e-4f, 0.99f, 5e-4f, -4e-4f, 7e-4f, 1.01f};
  for (int i = 0; i < 9; ++i) {
    m.gyro.matrix[i] = gm[i];
    m.accel.matrix[i] = am[i];
  }
  const float gb[3] = {0.0034f, -0.0034f, 0.0034f}, ab[3] = {0.049f, -0.049f, 0.049f};
  for (int i = 0; i < 3; ++i) {
    m.gyro.bias[i] = gb[i];
    m.accel.bias[i] = ab[i];
  }
  m.gyro.range = 7.853982f;
  m.accel.range = 50.0f;
  return m;
}

inline imucal::Model network_model() {
  imucal::Model m = calibration_model();
  imucal::NnSection& nn = m.nn;
  nn.mode = imucal::NnMode::kResidual;
  nn.n_inputs = 6;
  nn.n_outputs = 3;
  for (std::uint32_t i = 0; i < 6; ++i) {
    nn.input_channel[i] = static_cast<imucal::Channel>(i);
    nn.input_mean[i] = 0.1f * static_cast<float>(i);
    nn.input_std[i] = 1.0f + 0.5f * static_cast<float>(i);
  }
  for (std::uint32_t i = 0; i < 3; ++i) {
    nn.output_channel[i] = static_cast<imucal::Channel>(i);
    nn.output_std[i] = 0.01f;
  }
  nn.n_layers = 2;
  nn.layers[0] = {imucal::LayerType::kLstm, 6, 4, imucal::Activation::kNone, 0};
  const std::uint32_t w0 =
      static_cast<std::uint32_t>(imucal::layer_weight_count(imucal::LayerType::kLstm, 6, 4));
  nn.layers[1] = {imucal::LayerType::kDense, 4, 3, imucal::Activation::kNone, w0};
  nn.n_weights = w0 + static_cast<std::uint32_t>(imucal::layer_weight_count(imucal::LayerType::kDense, 4, 3));
  for (std::uint32_t i = 0; i < nn.n_weights; ++i) nn.weights[i] = 0.01f * static_cast<float>(i % 17) - 0.08f;
  return m;
}

// Throws when the fixture does not encode, so no test goes on to patch bytes of an empty blob.
inline std::vector<std::uint8_t> encode(const imucal::Model& m) {
  std::vector<std::uint8_t> buf(imucal::kMaxBlobBytes);
  std::size_t n = 0;
  const imucal_status_t st = imucal::blob_write(m, buf.data(), buf.size(), &n);
  if (st != IMUCAL_OK) throw std::runtime_error(std::string("fixture blob_write: ") + imucal_status_name(st));
  buf.resize(n);
  return buf;
}

// Recomputes both CRCs so that a test reaches the check after them.
inline void reseal(std::vector<std::uint8_t>& b) {
  using namespace imucal;
  const std::uint32_t payload = read_u32_le(b.data() + header_offset::kPayloadSize);
  if (b.size() >= kHeaderSize + payload) {
    write_u32_le(b.data() + header_offset::kPayloadCrc, crc32(b.data() + kHeaderSize, payload));
  }
  write_u32_le(b.data() + header_offset::kHeaderCrc, crc32(b.data(), header_offset::kHeaderCrc));
}

}  // namespace fixtures
