// blob_parse(): validation and decoding of a version-1 or -2 blob (layout in blob_layout.hpp).
// Load checks everything so the per-sample path can run blind (DESIGN note 3).
#include <cmath>

#include "imucal/blob_codec.hpp"
#include "imucal/byte_io.hpp"
#include "imucal/crc32.hpp"
#include "imucal/error_model.hpp"

namespace imucal {
namespace {

bool finite(float v) noexcept { return std::isfinite(v); }

// M must be invertible with a float32-representable inverse (the runtime applies M^-1).
bool invertible(const float m[9]) noexcept {
  double md[9], inv[9];
  for (int i = 0; i < 9; ++i) md[i] = static_cast<double>(m[i]);
  if (!mat3_inverse_f64(md, inv, 1e-12)) return false;
  for (int i = 0; i < 9; ++i) {
    if (!(inv[i] <= 3.0e38 && inv[i] >= -3.0e38)) return false;
  }
  return true;
}

bool read_floats(ByteReader& r, float* dst, std::size_t n) noexcept {
  bool all_finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    dst[i] = r.f32();
    all_finite = all_finite && finite(dst[i]);
  }
  return all_finite;
}

imucal_status_t read_sensor(ByteReader& r, SensorCalibration& s, bool& finite_ok) noexcept {
  finite_ok = read_floats(r, s.bias, 3) && finite_ok;
  finite_ok = read_floats(r, s.matrix, 9) && finite_ok;
  return IMUCAL_OK;
}

imucal_status_t read_channels(ByteReader& r, Channel* dst, std::size_t n,
                              std::uint32_t limit) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = r.u32();
    if (c >= limit) return IMUCAL_ERR_BAD_VALUE;
    dst[i] = static_cast<Channel>(c);
  }
  return IMUCAL_OK;
}

// Floats into dst, or (dst null: a spec-only parse) only checked for finiteness.
bool read_or_check_floats(ByteReader& r, float* dst, std::size_t n) noexcept {
  if (dst != nullptr) return read_floats(r, dst, n);
  bool all_finite = true;
  for (std::size_t i = 0; i < n; ++i) all_finite = finite(r.f32()) && all_finite;
  return all_finite;
}

// weights: where the layers' weights go (kMaxNnWeights floats), or null to check them only.
imucal_status_t parse_nn(ByteReader& r, NnShape& nn, NnArrays& arr, float* weights,
                         bool& finite_ok) noexcept {
  const std::uint32_t mode = r.u32();
  nn.n_inputs = r.u32();
  nn.n_outputs = r.u32();
  nn.n_layers = r.u32();
  if (!r.ok()) return IMUCAL_ERR_SIZE;
  if (mode > static_cast<std::uint32_t>(NnMode::kReplace)) return IMUCAL_ERR_BAD_VALUE;
  nn.mode = static_cast<NnMode>(mode);
  if (nn.mode == NnMode::kNone) {
    if (nn.n_inputs != 0 || nn.n_outputs != 0 || nn.n_layers != 0) return IMUCAL_ERR_BAD_VALUE;
    return IMUCAL_OK;
  }
  if (nn.n_inputs == 0 || nn.n_outputs == 0 || nn.n_layers == 0) return IMUCAL_ERR_BAD_VALUE;
  const NnDims dims{nn.n_layers, nn.n_inputs, nn.n_outputs, 0};
  if (check_nn_capacity(dims) != IMUCAL_OK) return IMUCAL_ERR_CAPACITY;
  imucal_status_t st =
      read_channels(r, arr.input_channel, nn.n_inputs, static_cast<std::uint32_t>(Channel::kCount));
  if (st != IMUCAL_OK) return st;
  finite_ok = read_floats(r, arr.input_mean, nn.n_inputs) && finite_ok;
  finite_ok = read_floats(r, arr.input_std, nn.n_inputs) && finite_ok;
  st = read_channels(r, arr.output_channel, nn.n_outputs,
                     static_cast<std::uint32_t>(Channel::kTemp));
  if (st != IMUCAL_OK) return st;
  finite_ok = read_floats(r, arr.output_mean, nn.n_outputs) && finite_ok;
  finite_ok = read_floats(r, arr.output_std, nn.n_outputs) && finite_ok;
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) {
    if (!(arr.input_std[i] > 0.0f)) return IMUCAL_ERR_BAD_VALUE;
  }
  std::uint32_t width = nn.n_inputs;
  std::uint32_t used = 0;
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    NnLayerDesc& d = nn.layers[l];
    const std::uint32_t type = r.u32();
    d.in = r.u32();
    d.out = r.u32();
    const std::uint32_t act = r.u32();
    if (!r.ok()) return IMUCAL_ERR_SIZE;
    if (type != static_cast<std::uint32_t>(LayerType::kDense) &&
        type != static_cast<std::uint32_t>(LayerType::kLstm)) {
      return IMUCAL_ERR_BAD_VALUE;
    }
    if (act > static_cast<std::uint32_t>(Activation::kRelu)) return IMUCAL_ERR_BAD_VALUE;
    d.type = static_cast<LayerType>(type);
    d.activation = static_cast<Activation>(act);
    if (d.in == 0 || d.out == 0) return IMUCAL_ERR_BAD_VALUE;
    // Widths, and the weights of layers 0..l, before any of layer l's weights is read.
    if (check_nn_capacity(dims, nn.layers, l + 1) != IMUCAL_OK) return IMUCAL_ERR_CAPACITY;
    if (d.in != width) return IMUCAL_ERR_BAD_VALUE;  // layers chain: in == previous out
    const std::size_t count = layer_weight_count(d.type, d.in, d.out);
    d.weight_offset = used;
    finite_ok =
        read_or_check_floats(r, weights != nullptr ? weights + used : nullptr, count) && finite_ok;
    used += static_cast<std::uint32_t>(count);
    width = d.out;
  }
  if (width != nn.n_outputs) return IMUCAL_ERR_BAD_VALUE;
  nn.n_weights = used;
  return r.ok() ? IMUCAL_OK : IMUCAL_ERR_SIZE;
}

// The version-2 temperature section: degree 1..3, a finite range t_min < t_max, finite
// coefficients and zeros beyond the degree, then the quadratic scale terms q (gyro, accel).
imucal_status_t parse_temperature(ByteReader& r, TemperatureTerms<float>& t,
                                  bool& finite_ok) noexcept {
  t.degree = r.u32();
  t.t_ref = r.f32();
  t.t_min = r.f32();
  t.t_max = r.f32();
  float(*const coefs[4])[kMaxTempDegree] = {t.gyro_bias, t.gyro_scale, t.accel_bias, t.accel_scale};
  for (auto* c : coefs) finite_ok = read_floats(r, &c[0][0], 3 * kMaxTempDegree) && finite_ok;
  finite_ok = read_floats(r, t.gyro_quad, 3) && finite_ok;
  finite_ok = read_floats(r, t.accel_quad, 3) && finite_ok;
  if (!r.ok()) return IMUCAL_ERR_SIZE;
  if (t.degree < 1 || t.degree > kMaxTempDegree) return IMUCAL_ERR_BAD_VALUE;
  if (!finite(t.t_ref) || !finite(t.t_min) || !finite(t.t_max)) return IMUCAL_ERR_NON_FINITE;
  if (!(t.t_min < t.t_max)) return IMUCAL_ERR_BAD_VALUE;
  for (auto* c : coefs) {
    for (int i = 0; i < 3; ++i) {
      for (std::uint32_t n = t.degree; n < kMaxTempDegree; ++n) {
        if (c[i][n] != 0.0f) return IMUCAL_ERR_RESERVED;
      }
    }
  }
  return IMUCAL_OK;
}

// The spec-only forms: the arrays and the temperature terms read into this frame, checked, and
// dropped (the runtime's load() stays within its stack budget; it copies them from the blob).
__attribute__((noinline)) imucal_status_t check_nn(ByteReader& r, NnShape& nn,
                                                   bool& finite_ok) noexcept {
  NnArrays arr;
  return parse_nn(r, nn, arr, nullptr, finite_ok);
}

__attribute__((noinline)) imucal_status_t check_temperature(ByteReader& r, std::uint32_t& degree,
                                                            bool& finite_ok) noexcept {
  TemperatureTerms<float> t;
  const imucal_status_t st = parse_temperature(r, t, finite_ok);
  degree = t.degree;
  return st;
}

imucal_status_t parse_nn_of(ByteReader& r, Model& out, bool& finite_ok) noexcept {
  return parse_nn(r, out.nn, out.nn, out.nn.weights, finite_ok);
}
imucal_status_t parse_nn_of(ByteReader& r, ModelSpec& out, bool& finite_ok) noexcept {
  return check_nn(r, out.nn, finite_ok);
}
// A classical-only runtime's view: a network is refused (IMUCAL_ERR_UNSUPPORTED) unread.
struct ClassicalSpec {
  ModelSpec& spec;
};
imucal_status_t parse_nn_of(ByteReader& r, ClassicalSpec& out, bool&) noexcept {
  NnShape& nn = out.spec.nn;
  const std::uint32_t mode = r.u32();
  nn.n_inputs = r.u32();
  nn.n_outputs = r.u32();
  nn.n_layers = r.u32();
  if (!r.ok()) return IMUCAL_ERR_SIZE;
  if (mode > static_cast<std::uint32_t>(NnMode::kReplace)) return IMUCAL_ERR_BAD_VALUE;
  if (mode != static_cast<std::uint32_t>(NnMode::kNone)) return IMUCAL_ERR_UNSUPPORTED;
  nn.mode = NnMode::kNone;
  if (nn.n_inputs != 0 || nn.n_outputs != 0 || nn.n_layers != 0) return IMUCAL_ERR_BAD_VALUE;
  return IMUCAL_OK;
}
imucal_status_t parse_temperature_of(ByteReader& r, Model& out, bool& finite_ok) noexcept {
  return parse_temperature(r, out.temperature, finite_ok);
}
imucal_status_t parse_temperature_of(ByteReader& r, ModelSpec& out, bool& finite_ok) noexcept {
  return check_temperature(r, out.temperature_degree, finite_ok);
}
void clear_temperature(Model& out) noexcept { out.temperature = TemperatureTerms<float>{}; }
void clear_temperature(ModelSpec& out) noexcept { out.temperature_degree = 0; }
imucal_status_t parse_temperature_of(ByteReader& r, ClassicalSpec& out, bool& finite_ok) noexcept {
  return check_temperature(r, out.spec.temperature_degree, finite_ok);
}
void clear_temperature(ClassicalSpec& out) noexcept { out.spec.temperature_degree = 0; }
ModelSpec& fields(ClassicalSpec& out) noexcept { return out.spec; }
template <typename M>
M& fields(M& out) noexcept {
  return out;
}

// M: Model, ModelSpec or ClassicalSpec; fields(out) is the struct the header and calibration go
// into, parse_nn_of / parse_temperature_of the sections' forms.
template <typename M>
imucal_status_t parse_blob(const std::uint8_t* data, std::size_t size, M& sink) noexcept {
  auto& out = fields(sink);
  if (size < 8) return IMUCAL_ERR_TRUNCATED;
  if (data == nullptr) return IMUCAL_ERR_NULL;
  for (std::size_t i = 0; i < 4; ++i) {
    if (data[header_offset::kMagic + i] != kMagic[i]) return IMUCAL_ERR_BAD_MAGIC;
  }
  const std::uint16_t version = read_u16_le(data + header_offset::kVersion);
  if (version == 0) return IMUCAL_ERR_VERSION_INVALID;
  if (version > kFormatVersion) return IMUCAL_ERR_VERSION_NEWER;
  if (read_u16_le(data + header_offset::kHeaderSize) != kHeaderSize) return IMUCAL_ERR_HEADER_SIZE;
  if (size < kHeaderSize) return IMUCAL_ERR_TRUNCATED;
  if (crc32(data, header_offset::kHeaderCrc) != read_u32_le(data + header_offset::kHeaderCrc)) {
    return IMUCAL_ERR_HEADER_CRC;
  }
  const std::uint32_t payload_size = read_u32_le(data + header_offset::kPayloadSize);
  if (size - kHeaderSize < payload_size) return IMUCAL_ERR_TRUNCATED;
  if (size - kHeaderSize != payload_size) return IMUCAL_ERR_SIZE;
  const std::uint8_t* payload = data + kHeaderSize;
  if (crc32(payload, payload_size) != read_u32_le(data + header_offset::kPayloadCrc)) {
    return IMUCAL_ERR_PAYLOAD_CRC;
  }
  if (read_u32_le(data + header_offset::kFlags) != 0 ||
      read_u32_le(data + header_offset::kReserved) != 0) {
    return IMUCAL_ERR_RESERVED;
  }
  // Sensor id: printable ASCII, then NUL padding to the end of the field.
  bool seen_nul = false;
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) {
    const std::uint8_t c = data[header_offset::kSensorId + i];
    if (c == 0) {
      seen_nul = true;
    } else if (seen_nul || c < 0x20 || c > 0x7e) {
      return IMUCAL_ERR_SENSOR_ID;
    }
    out.sensor_id[i] = static_cast<char>(c);
  }
  if (!seen_nul) return IMUCAL_ERR_SENSOR_ID;
  out.format_version = version;
  out.sample_rate_hz = read_f32_le(data + header_offset::kSampleRate);
  if (!finite(out.sample_rate_hz)) return IMUCAL_ERR_NON_FINITE;
  if (!(out.sample_rate_hz > 0.0f)) return IMUCAL_ERR_BAD_VALUE;

  ByteReader r(payload, payload_size);
  bool finite_ok = true;
  const std::uint32_t gyro_units = r.u32();
  const std::uint32_t accel_units = r.u32();
  if (gyro_units > static_cast<std::uint32_t>(GyroUnits::kCounts) ||
      accel_units > static_cast<std::uint32_t>(AccelUnits::kCounts)) {
    return IMUCAL_ERR_BAD_VALUE;
  }
  out.gyro.units = gyro_units;
  out.accel.units = accel_units;
  read_sensor(r, out.gyro, finite_ok);
  finite_ok = read_floats(r, out.gyro_g_sensitivity, 9) && finite_ok;
  out.gyro.range = r.f32();
  read_sensor(r, out.accel, finite_ok);
  out.accel.range = r.f32();
  if (!r.ok()) return IMUCAL_ERR_SIZE;
  finite_ok = finite_ok && finite(out.gyro.range) && finite(out.accel.range);
  if (!finite_ok) return IMUCAL_ERR_NON_FINITE;
  if (out.gyro.range < 0.0f || out.accel.range < 0.0f) return IMUCAL_ERR_BAD_VALUE;
  if (!invertible(out.gyro.matrix) || !invertible(out.accel.matrix)) return IMUCAL_ERR_SINGULAR;

  imucal_status_t st = parse_nn_of(r, sink, finite_ok);
  if (st != IMUCAL_OK) return st;
  clear_temperature(sink);
  if (version >= kFormatVersionTemperature) {
    st = parse_temperature_of(r, sink, finite_ok);
    if (st != IMUCAL_OK) return st;
  }
  if (!finite_ok) return IMUCAL_ERR_NON_FINITE;
  if (r.remaining() != 0) return IMUCAL_ERR_SIZE;
  return IMUCAL_OK;
}

}  // namespace

imucal_status_t blob_parse(const std::uint8_t* data, std::size_t size, Model& out) noexcept {
  return parse_blob(data, size, out);
}

imucal_status_t blob_parse_spec(const std::uint8_t* data, std::size_t size,
                                ModelSpec& out) noexcept {
  return parse_blob(data, size, out);
}

imucal_status_t blob_parse_spec_classical(const std::uint8_t* data, std::size_t size,
                                          ModelSpec& out) noexcept {
  ClassicalSpec sink{out};
  return parse_blob(data, size, sink);
}

void blob_read_nn(const std::uint8_t* data, const NnShape& nn, NnArrays* arrays,
                  float* weights) noexcept {
  if (nn.mode == NnMode::kNone) return;
  // The nn section (blob_layout.hpp): 16 fixed bytes, the input and output arrays, then per layer
  // a 16-byte header and its weights.
  const std::uint8_t* p = data + kHeaderSize + kCalibrationSectionSize + kNnSectionFixedSize;
  const std::size_t n_in = nn.n_inputs, n_out = nn.n_outputs;
  if (arrays != nullptr) {
    for (std::size_t k = 0; k < n_in; ++k) {
      arrays->input_channel[k] = static_cast<Channel>(read_u32_le(p + 4 * k));
      arrays->input_mean[k] = read_f32_le(p + 4 * (n_in + k));
      arrays->input_std[k] = read_f32_le(p + 4 * (2 * n_in + k));
    }
    const std::uint8_t* q = p + 12 * n_in;
    for (std::size_t o = 0; o < n_out; ++o) {
      arrays->output_channel[o] = static_cast<Channel>(read_u32_le(q + 4 * o));
      arrays->output_mean[o] = read_f32_le(q + 4 * (n_out + o));
      arrays->output_std[o] = read_f32_le(q + 4 * (2 * n_out + o));
    }
  }
  p += 12 * (n_in + n_out);
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    p += 16;
    const std::size_t count = layer_weight_count(d.type, d.in, d.out);
    if (weights != nullptr) {
      float* w = weights + d.weight_offset;
      for (std::size_t i = 0; i < count; ++i) w[i] = read_f32_le(p + 4 * i);
    }
    p += 4 * count;
  }
}

void blob_read_temperature(const std::uint8_t* data, std::size_t size,
                           TemperatureTerms<float>& t) noexcept {
  ByteReader r(data + (size - kTemperatureSectionSize), kTemperatureSectionSize);
  bool finite_ok = true;
  parse_temperature(r, t, finite_ok);
}

std::size_t blob_payload_size(const NnShape& nn) noexcept {
  std::size_t size = kCalibrationSectionSize + kNnSectionFixedSize;
  if (nn.mode == NnMode::kNone) return size;
  size +=
      4 * (3 * static_cast<std::size_t>(nn.n_inputs) + 3 * static_cast<std::size_t>(nn.n_outputs));
  for (std::uint32_t l = 0; l < nn.n_layers && l < kMaxNnLayers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    size += 16 + 4 * layer_weight_count(d.type, d.in, d.out);
  }
  return size;
}

std::size_t blob_payload_size(const Model& model) noexcept {
  return blob_payload_size(model.nn) +
         (model.temperature.degree != 0 ? kTemperatureSectionSize : std::size_t{0});
}

std::uint16_t blob_version_for(const Model& model) noexcept {
  return model.temperature.degree != 0 ? kFormatVersionTemperature : std::uint16_t{1};
}

}  // namespace imucal
