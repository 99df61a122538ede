// blob_write(): encodes a Model as a version-1 blob, or version 2 when it has temperature terms
// (layout in blob_layout.hpp), the exact inverse of blob_parse() for every model it accepts.
#include "imucal/blob_codec.hpp"
#include "imucal/byte_io.hpp"
#include "imucal/crc32.hpp"

namespace imucal {
namespace {

class ByteWriter {
 public:
  explicit ByteWriter(std::uint8_t* p) noexcept : p_(p) {}
  void u32(std::uint32_t v) noexcept {
    write_u32_le(p_, v);
    p_ += 4;
  }
  void f32(float v) noexcept {
    write_f32_le(p_, v);
    p_ += 4;
  }
  void floats(const float* v, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) f32(v[i]);
  }

 private:
  std::uint8_t* p_;
};

// Within capacity, and the weight offsets and total what blob_parse() will recompute from the
// layers.
bool dims_fit(const NnSection& nn) noexcept {
  if (nn.mode == NnMode::kNone) return true;
  const NnDims dims{nn.n_layers, nn.n_inputs, nn.n_outputs, nn.n_weights};
  if (check_nn_capacity(dims, nn.layers, nn.n_layers) != IMUCAL_OK) return false;
  std::size_t used = 0;
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    if (d.weight_offset != used) return false;
    used += layer_weight_count(d.type, d.in, d.out);
  }
  return used == nn.n_weights;
}

}  // namespace

imucal_status_t blob_write(const Model& model, std::uint8_t* buf, std::size_t cap,
                           std::size_t* written) noexcept {
  if (buf == nullptr || written == nullptr) return IMUCAL_ERR_NULL;
  const NnSection& nn = model.nn;
  if (!dims_fit(nn)) return IMUCAL_ERR_CAPACITY;
  const TemperatureTerms<float>& temp = model.temperature;
  if (temp.degree > kMaxTempDegree) return IMUCAL_ERR_BAD_VALUE;
  const std::size_t payload_size = blob_payload_size(model);
  const std::size_t total = kHeaderSize + payload_size;
  if (total > cap) return IMUCAL_ERR_CAPACITY;
  bool id_terminated = false;
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) id_terminated |= model.sensor_id[i] == '\0';
  if (!id_terminated) return IMUCAL_ERR_SENSOR_ID;

  std::uint8_t* payload = buf + kHeaderSize;
  ByteWriter w(payload);
  w.u32(model.gyro.units);
  w.u32(model.accel.units);
  w.floats(model.gyro.bias, 3);
  w.floats(model.gyro.matrix, 9);
  w.floats(model.gyro_g_sensitivity, 9);
  w.f32(model.gyro.range);
  w.floats(model.accel.bias, 3);
  w.floats(model.accel.matrix, 9);
  w.f32(model.accel.range);
  w.u32(static_cast<std::uint32_t>(nn.mode));
  if (nn.mode == NnMode::kNone) {
    w.u32(0);
    w.u32(0);
    w.u32(0);
  } else {
    w.u32(nn.n_inputs);
    w.u32(nn.n_outputs);
    w.u32(nn.n_layers);
    for (std::uint32_t i = 0; i < nn.n_inputs; ++i)
      w.u32(static_cast<std::uint32_t>(nn.input_channel[i]));
    w.floats(nn.input_mean, nn.n_inputs);
    w.floats(nn.input_std, nn.n_inputs);
    for (std::uint32_t i = 0; i < nn.n_outputs; ++i)
      w.u32(static_cast<std::uint32_t>(nn.output_channel[i]));
    w.floats(nn.output_mean, nn.n_outputs);
    w.floats(nn.output_std, nn.n_outputs);
    for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
      const NnLayerDesc& d = nn.layers[l];
      w.u32(static_cast<std::uint32_t>(d.type));
      w.u32(d.in);
      w.u32(d.out);
      w.u32(static_cast<std::uint32_t>(d.activation));
      w.floats(nn.weights + d.weight_offset, layer_weight_count(d.type, d.in, d.out));
    }
  }

  if (temp.degree != 0) {
    w.u32(temp.degree);
    w.f32(temp.t_ref);
    w.f32(temp.t_min);
    w.f32(temp.t_max);
    w.floats(&temp.gyro_bias[0][0], 3 * kMaxTempDegree);
    w.floats(&temp.gyro_scale[0][0], 3 * kMaxTempDegree);
    w.floats(&temp.accel_bias[0][0], 3 * kMaxTempDegree);
    w.floats(&temp.accel_scale[0][0], 3 * kMaxTempDegree);
    w.floats(temp.gyro_quad, 3);
    w.floats(temp.accel_quad, 3);
  }

  for (std::size_t i = 0; i < kHeaderSize; ++i) buf[i] = 0;
  for (std::size_t i = 0; i < 4; ++i) buf[header_offset::kMagic + i] = kMagic[i];
  write_u16_le(buf + header_offset::kVersion, blob_version_for(model));
  write_u16_le(buf + header_offset::kHeaderSize, static_cast<std::uint16_t>(kHeaderSize));
  bool past_nul = false;
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) {
    past_nul = past_nul || model.sensor_id[i] == '\0';
    buf[header_offset::kSensorId + i] =
        past_nul ? 0 : static_cast<std::uint8_t>(model.sensor_id[i]);
  }
  write_f32_le(buf + header_offset::kSampleRate, model.sample_rate_hz);
  write_u32_le(buf + header_offset::kPayloadSize, static_cast<std::uint32_t>(payload_size));
  write_u32_le(buf + header_offset::kPayloadCrc, crc32(payload, payload_size));
  write_u32_le(buf + header_offset::kHeaderCrc, crc32(buf, header_offset::kHeaderCrc));
  *written = total;
  return IMUCAL_OK;
}

}  // namespace imucal
