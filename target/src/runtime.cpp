// imucal::Runtime, the load side: load() validates, precomputes and carves the arena
// (runtime_arena.hpp); required_bytes(), bind(), the arena. The per-sample path is
// runtime_correct.cpp (its own translation unit: a build may optimise the two differently).
#include "imucal/runtime.hpp"

#include <cmath>
#include <cstdint>
#include <new>

#include "imucal/blob_codec.hpp"
#include "imucal/crc32.hpp"
#include "runtime_arena.hpp"

#ifndef IMUCAL_RUNTIME_NN
#define IMUCAL_RUNTIME_NN 1
#endif

namespace imucal {

namespace {

// The checks load() makes before it touches the runtime: the blob (blob_parse_spec), a network
// only in a build with network code, and the arena layout it needs.
imucal_status_t check_blob(const std::uint8_t* data, std::size_t size, ModelSpec& spec,
                           detail::ArenaLayout& layout) noexcept {
#if IMUCAL_RUNTIME_NN
  imucal_status_t st = blob_parse_spec(data, size, spec);
  if (st != IMUCAL_OK) return st;
  layout = detail::arena_layout(spec);
#else
  imucal_status_t st = blob_parse_spec_classical(data, size, spec);
  if (st != IMUCAL_OK) return st;
  layout = detail::ArenaLayout{};
  if (spec.temperature_degree != 0)
    layout.total = detail::align_up(sizeof(TemperatureTerms<float>));
#endif
  return IMUCAL_OK;
}

// Step 1's parameters (M^-1 in double, rounded once) in a frame of their own: with the ModelSpec
// of the caller's they would not fit the 512-byte frame budget.
__attribute__((noinline)) bool make_classical(const ModelSpec& spec,
                                              ClassicalParams<float>& cal) noexcept {
  return make_classical_params(spec.accel.matrix, spec.accel.bias, spec.gyro.matrix, spec.gyro.bias,
                               spec.gyro_g_sensitivity, cal);
}

#if IMUCAL_RUNTIME_NN
// The network of a blob that blob_parse_spec() accepted with `nn` into the arena at `a`: plan,
// weights (LSTM biases folded, matrices packed in panels), zeroed state. The same plan and
// weights make_network_params / fold_lstm_biases / pack_network give the host's NetworkParams.
__attribute__((noinline)) detail::ArenaNetwork* load_network(const std::uint8_t* data,
                                                             const NnShape& nn,
                                                             const detail::ArenaLayout& a,
                                                             unsigned char* arena) noexcept {
  NnArrays arr;
  auto* w = reinterpret_cast<float*>(arena + a.weights);
  auto* region = reinterpret_cast<float*>(arena + a.region);
  blob_read_nn(data, nn, &arr, w);
  auto* net = ::new (static_cast<void*>(arena + a.network)) detail::ArenaNetwork{};
  auto* in_ch = reinterpret_cast<std::uint8_t*>(arena + a.input_channel);
  auto* in_mean = reinterpret_cast<float*>(arena + a.input_mean);
  auto* in_inv = reinterpret_cast<float*>(arena + a.input_inv_std);
  auto* out_ch = reinterpret_cast<std::uint8_t*>(arena + a.output_channel);
  auto* out_mean = reinterpret_cast<float*>(arena + a.output_mean);
  auto* out_std = reinterpret_cast<float*>(arena + a.output_std);
  auto* layers = reinterpret_cast<detail::ArenaLayer*>(arena + a.layers);
  bool uses_temp = false, in_order = true;
  for (std::uint32_t k = 0; k < nn.n_inputs; ++k) {
    in_ch[k] = static_cast<std::uint8_t>(arr.input_channel[k]);
    in_order = in_order && in_ch[k] == in_ch[0] + k;
    uses_temp = uses_temp || arr.input_channel[k] == Channel::kTemp;
    in_mean[k] = arr.input_mean[k];
    in_inv[k] = static_cast<float>(1.0 / static_cast<double>(arr.input_std[k]));  // as the host
  }
  for (std::uint32_t o = 0; o < nn.n_outputs; ++o) {
    out_ch[o] = static_cast<std::uint8_t>(arr.output_channel[o]);
    out_mean[o] = arr.output_mean[o];
    out_std[o] = arr.output_std[o];
  }
  std::uint32_t hc = 0;
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    detail::ArenaLayer& L = layers[l];
    L.type = d.type;
    L.activation = d.type == LayerType::kDense ? d.activation : Activation::kNone;
    L.in = static_cast<std::uint16_t>(d.in);
    L.out = static_cast<std::uint16_t>(d.out);
    L.w_ih = d.weight_offset;
    L.w_hh = 0;
    if (d.type == LayerType::kDense) {
      L.bias = d.weight_offset + d.out * d.in;
    } else {
      L.w_hh = d.weight_offset + 4 * d.out * d.in;
      L.bias = L.w_hh + 4 * d.out * d.out;
    }
    L.state = hc;
    if (d.type == LayerType::kLstm) hc += detail::lstm_state_floats(d.in, d.out);
  }
  net->mode = nn.mode;
  net->n_inputs = static_cast<std::uint8_t>(nn.n_inputs);
  net->n_outputs = static_cast<std::uint8_t>(nn.n_outputs);
  net->n_layers = static_cast<std::uint8_t>(nn.n_layers);
  net->uses_temp = uses_temp;
  net->inputs_in_order = in_order;
  net->packed = false;
  net->input_channel = in_ch;
  net->input_mean = in_mean;
  net->input_inv_std = in_inv;
  net->output_channel = out_ch;
  net->output_mean = out_mean;
  net->output_std = out_std;
  net->layers = layers;
  net->weights = w;
  nn::fold_lstm_biases(*net, w);
  nn::pack_network(*net, w, region, out_std);  // region: pack scratch now, the state after
  net->hc = region;
  net->hc_floats = static_cast<std::uint32_t>(a.hc_floats);
  net->gates_ = region + a.hc_floats;
  net->buf_[0] = net->gates_ + a.gates_floats;
  net->buf_[1] = net->buf_[0] + a.buf_floats;
  net->reset();
  return net;
}
#endif

}  // namespace

void Runtime::unload() noexcept {
  loaded_ = false;
  identity_ = false;
  temp_ = nullptr;
  net_ = nullptr;
  arena_used_ = 0;
  blob_crc_ = 0;
  sample_rate_hz_ = 0.0f;
  format_version_ = 0;
  gyro_units_ = 0;
  accel_units_ = 0;
  sensor_id_[0] = '\0';
}

void Runtime::set_arena(void* arena, std::size_t bytes) noexcept {
  unload();
  arena_ = nullptr;
  arena_bytes_ = 0;
  if (arena == nullptr) return;
  const auto addr = reinterpret_cast<std::uintptr_t>(arena);
  const std::size_t pad = (kArenaAlign - addr % kArenaAlign) % kArenaAlign;
  if (bytes <= pad) return;
  arena_ = static_cast<unsigned char*>(arena) + pad;
  arena_bytes_ = bytes - pad;
}

imucal_status_t Runtime::required_bytes(const std::uint8_t* data, std::size_t size,
                                        std::size_t* bytes) noexcept {
  if (bytes == nullptr) return IMUCAL_ERR_NULL;
  *bytes = 0;
  ModelSpec spec;
  detail::ArenaLayout layout;
  const imucal_status_t st = check_blob(data, size, spec, layout);
  if (st != IMUCAL_OK) return st;
  ClassicalParams<float> cal;
  if (!make_classical(spec, cal)) return IMUCAL_ERR_SINGULAR;
  *bytes = layout.total;
  return IMUCAL_OK;
}

imucal_status_t Runtime::load(const std::uint8_t* data, std::size_t size) noexcept {
  unload();
  ModelSpec spec;
  detail::ArenaLayout layout;
  imucal_status_t st = check_blob(data, size, spec, layout);
  if (st != IMUCAL_OK) return st;
  if (!make_classical(spec, cal_)) return IMUCAL_ERR_SINGULAR;
  if (layout.total > arena_bytes_) return IMUCAL_ERR_ARENA;
  limits_.gyro_range = spec.gyro.range;
  limits_.accel_range = spec.accel.range;
  if (spec.temperature_degree != 0) {
    auto* t = ::new (static_cast<void*>(arena_ + layout.temperature)) TemperatureTerms<float>{};
    blob_read_temperature(data, size, *t);
    temp_ = t;
  }
#if IMUCAL_RUNTIME_NN
  if (spec.nn.mode != NnMode::kNone) net_ = load_network(data, spec.nn, layout, arena_);
#endif
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) sensor_id_[i] = spec.sensor_id[i];
  sample_rate_hz_ = spec.sample_rate_hz;
  format_version_ = spec.format_version;
  gyro_units_ = static_cast<std::uint8_t>(spec.gyro.units);
  accel_units_ = static_cast<std::uint8_t>(spec.accel.units);
  blob_crc_ = crc32(data, size);
  arena_used_ = layout.total;
  loaded_ = true;
  return IMUCAL_OK;
}

void Runtime::load_identity() noexcept {
  unload();
  identity_ = true;
}

imucal_status_t Runtime::bind(const char* expected_sensor_id) noexcept {
  if (expected_sensor_id == nullptr) return IMUCAL_ERR_NULL;
  if (!loaded_) return IMUCAL_ERR_NOT_LOADED;
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) {
    if (sensor_id_[i] != expected_sensor_id[i]) {
      unload();
      return IMUCAL_ERR_SENSOR_MISMATCH;
    }
    if (sensor_id_[i] == '\0') return IMUCAL_OK;
  }
  return IMUCAL_OK;  // not reached: the id has a NUL within kSensorIdBytes
}

}  // namespace imucal
