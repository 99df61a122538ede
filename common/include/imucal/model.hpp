// The decoded contents of a blob, at fixed capacity (capacity.hpp, no heap): what blob_parse()
// fills and blob_write() encodes (blob_codec.hpp), what the host's `imucal inspect` reads. Units as
// in error_model.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/blob_layout.hpp"
#include "imucal/capacity.hpp"
#include "imucal/temperature.hpp"

namespace imucal {

struct SensorCalibration {
  std::uint32_t units = 0;
  float bias[3] = {0, 0, 0};
  float matrix[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // M of Eq. 2.11/2.12, row-major
  float range = 0.0f;                             // |input| at which a sample is saturated; 0: none
};

struct NnLayerDesc {
  LayerType type = LayerType::kDense;
  std::uint32_t in = 0;
  std::uint32_t out = 0;
  Activation activation = Activation::kNone;
  std::uint32_t weight_offset = 0;  // into NnSection::weights
};

// The nn section: its shape (counts and layers), its arrays (channels, normalisation) and its
// weights.
struct NnShape {
  NnMode mode = NnMode::kNone;
  std::uint32_t n_inputs = 0;
  std::uint32_t n_outputs = 0;
  std::uint32_t n_layers = 0;
  NnLayerDesc layers[kMaxNnLayers] = {};
  std::uint32_t n_weights = 0;
};

struct NnArrays {
  Channel input_channel[kMaxNnInputs] = {};
  float input_mean[kMaxNnInputs] = {};
  float input_std[kMaxNnInputs] = {};
  Channel output_channel[kMaxNnOutputs] = {};
  float output_mean[kMaxNnOutputs] = {};
  float output_std[kMaxNnOutputs] = {};
};

struct NnSection : NnShape, NnArrays {
  float weights[kMaxNnWeights] = {};
};

struct Model {
  std::uint16_t format_version = kFormatVersion;
  char sensor_id[kSensorIdBytes] = {};
  float sample_rate_hz = 0.0f;
  SensorCalibration gyro;
  float gyro_g_sensitivity[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // G, rad/s per m/s^2
  SensorCalibration accel;
  NnSection nn;
  TemperatureTerms<float> temperature;  // degree 0: none (a version-1 blob)
};

// A blob's contents without the network's arrays and weights and the temperature terms (about
// 300 bytes): what blob_parse_spec() gives the target runtime's load() before it copies the rest
// from the blob into its arena.
struct ModelSpec {
  std::uint16_t format_version = kFormatVersion;
  char sensor_id[kSensorIdBytes] = {};
  float sample_rate_hz = 0.0f;
  SensorCalibration gyro;
  float gyro_g_sensitivity[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  SensorCalibration accel;
  NnShape nn;
  std::uint32_t temperature_degree = 0;  // 0: none
};

}  // namespace imucal
