// The binary model blob, format versions 1 and 2: the one file the target runtime loads.
// Everything is little-endian, 4-byte aligned; floats are IEEE-754 binary32. Read and written field
// by field (byte_io.hpp). The byte map is documented in docs/blob-format.md and frozen by
// tests/unit/blob_format_freeze_test.cpp; any change to it is a format version bump.
//
// Header (kHeaderSize = 64 bytes):
//   0  magic "IMUC"          4  u16 format_version     6  u16 header_size (64)
//   8  sensor_id[32] ASCII, NUL-padded, at least one NUL
//  40  f32 sample_rate_hz   44  u32 payload_size       48  u32 payload_crc32 (CRC-32 of payload)
//  52  u32 flags (0)        56  u32 reserved (0)       60  u32 header_crc32 (CRC-32 of bytes 0..59)
// Payload = calibration section (fixed 148 bytes), then the nn section (variable, >= 16 bytes):
//   calibration: u32 gyro_units, u32 accel_units,
//                f32 gyro_bias[3], f32 gyro_matrix[9], f32 gyro_g_sensitivity[9], f32 gyro_range,
//                f32 accel_bias[3], f32 accel_matrix[9], f32 accel_range
//   nn:          u32 mode, u32 n_inputs, u32 n_outputs, u32 n_layers,
//                u32 input_channel[n_inputs], f32 input_mean[n_inputs], f32 input_std[n_inputs],
//                u32 output_channel[n_outputs], f32 output_mean[n_outputs], f32
//                output_std[n_outputs], then per layer: u32 type, u32 in, u32 out, u32 activation,
//                then its weights:
//                  dense: f32 weight[out][in], f32 bias[out]                    (torch nn.Linear)
//                  lstm:  f32 weight_ih[4*out][in], f32 weight_hh[4*out][out],
//                         f32 bias_ih[4*out], f32 bias_hh[4*out]   (torch nn.LSTM, gates i f g o)
// Version 2 = version 1 + the temperature section after the nn section (fixed 184 bytes; the model
// of common/include/imucal/temperature.hpp):
//   temperature: u32 degree (1..3), f32 t_ref_c, f32 t_min_c, f32 t_max_c,
//                f32 gyro_bias[3][3], f32 gyro_scale[3][3], f32 accel_bias[3][3],
//                f32 accel_scale[3][3]   ([axis][n-1]: coefficient of dT^n; n > degree: 0),
//                f32 gyro_quad[3], f32 accel_quad[3]   (quadratic scale q_i, 1 per sensor unit)
// A writer uses version 1 for a model without temperature terms (so such blobs stay byte-identical
// to what earlier builds wrote) and version 2 only with them; a reader takes both.
// A range of 0 means "no saturation check"; units codes are metadata for tools.
#pragma once

#include <cstddef>
#include <cstdint>

namespace imucal {

inline constexpr std::uint8_t kMagic[4] = {'I', 'M', 'U', 'C'};
inline constexpr std::uint16_t kFormatVersion =
    2;  // the newest version this build reads and writes
inline constexpr std::uint16_t kFormatVersionTemperature =
    2;  // first version with temperature terms
inline constexpr std::size_t kHeaderSize = 64;
inline constexpr std::size_t kCalibrationSectionSize = 148;
inline constexpr std::size_t kNnSectionFixedSize = 16;
inline constexpr std::size_t kTemperatureSectionSize = 184;  // version >= 2

namespace header_offset {
inline constexpr std::size_t kMagic = 0;
inline constexpr std::size_t kVersion = 4;
inline constexpr std::size_t kHeaderSize = 6;
inline constexpr std::size_t kSensorId = 8;
inline constexpr std::size_t kSampleRate = 40;
inline constexpr std::size_t kPayloadSize = 44;
inline constexpr std::size_t kPayloadCrc = 48;
inline constexpr std::size_t kFlags = 52;
inline constexpr std::size_t kReserved = 56;
inline constexpr std::size_t kHeaderCrc = 60;
}  // namespace header_offset

// Units codes of the calibration section (metadata: the runtime corrects in whatever units M has).
enum class GyroUnits : std::uint32_t { kRadPerS = 0, kDegPerS = 1, kCounts = 2 };
enum class AccelUnits : std::uint32_t { kMPerS2 = 0, kG = 1, kCounts = 2 };

// Sample channels, the indices a network's inputs and outputs refer to.
enum class Channel : std::uint32_t { kGx = 0, kGy, kGz, kAx, kAy, kAz, kTemp, kCount };

enum class NnMode : std::uint32_t { kNone = 0, kResidual = 1, kReplace = 2 };
enum class LayerType : std::uint32_t { kDense = 1, kLstm = 2 };
enum class Activation : std::uint32_t { kNone = 0, kTanh = 1, kSigmoid = 2, kRelu = 3 };

// Weight count of one layer as stored in the blob.
constexpr std::size_t layer_weight_count(LayerType type, std::size_t in, std::size_t out) noexcept {
  return type == LayerType::kDense ? out * in + out : 4 * out * in + 4 * out * out + 8 * out;
}

}  // namespace imucal
