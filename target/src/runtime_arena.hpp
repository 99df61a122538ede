// What the runtime keeps in the application's arena, sized by the blob (runtime.hpp), and where:
//   [temperature terms]  TemperatureTerms<float>, only when the blob has them (184 bytes)
//   [network]            only when the blob has one:
//     ArenaNetwork       the plan (counts, pointers) and the state's bookkeeping
//     inputs             channel (u8) x n_in, mean x n_in, 1/std x n_in          (floats: 4 bytes)
//     outputs            channel (u8) x n_out, mean x n_out, std x n_out
//     layers             ArenaLayer x n_layers
//     weights            n_weights floats: the blob's, LSTM biases folded, matrices in panels
//     state              per LSTM layer (h with its input slot before it, c) double-buffered:
//                        2 (I + H) + 2 H floats; gates 4 max(H); two ping-pong buffers of
//                        max(n_in unless layer 0 is an LSTM, dense outs) floats each. load() uses
//                        the same bytes first as the packing's scratch (panel_rows(rows) x cols
//                        floats of the largest matrix block), so the region is the larger of both.
// Every block starts at a multiple of kArenaAlign. arena_layout() is the one computation of these
// offsets; Runtime::required_bytes() returns its total, load() carves the arena with it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/model.hpp"
#include "imucal/nn/kernels.hpp"
#include "imucal/nn/network.hpp"
#include "imucal/runtime.hpp"

namespace imucal::detail {

// A layer of the plan (LayerPlan's members, in/out narrowed: widths are <= kMaxNnWidth <= 4096).
struct ArenaLayer {
  LayerType type;
  Activation activation;
  std::uint16_t in, out;
  std::uint32_t w_ih, w_hh, bias;  // offsets into the weights (LayerPlan)
  std::uint32_t state;             // LSTM: offset of its state in the state floats (ArenaNetwork)
};

// The network of a loaded blob: a Plan and a State for nn::network_forward (network.hpp).
struct ArenaNetwork {
  NnMode mode;
  std::uint8_t n_inputs, n_outputs, n_layers;
  bool uses_temp;
  bool packed;
  bool inputs_in_order;  // input_channel[k] = input_channel[0] + k for every k (network.hpp)
  const std::uint8_t* input_channel;
  const float* input_mean;
  const float* input_inv_std;
  const std::uint8_t* output_channel;
  const float* output_mean;
  const float* output_std;
  const ArenaLayer* layers;
  const float* weights;
  // State of LSTM layer l (I = its in, H its out), from hc + layers[l].state: [x slot, h[0]],
  // [x slot, h[1]] (I + H floats each: network.hpp's input slot before h), c[0], c[1] (H each).
  std::uint32_t cur;
  std::uint32_t hc_floats;
  float* hc;
  float* gates_;
  float* buf_[2];

  float* h(std::uint32_t b, std::uint32_t l, std::uint32_t H) noexcept {
    const ArenaLayer& L = layers[l];
    return hc + L.state + L.in + b * (L.in + H);
  }
  float* c(std::uint32_t b, std::uint32_t l, std::uint32_t H) noexcept {
    const ArenaLayer& L = layers[l];
    return hc + L.state + 2u * (L.in + H) + b * H;
  }
  float* gates() noexcept { return gates_; }
  float* buf(std::uint32_t i) noexcept { return buf_[i]; }
  void commit() noexcept { cur ^= 1u; }
  void reset() noexcept {
    for (std::uint32_t i = 0; i < hc_floats; ++i) hc[i] = 0.0f;
    cur = 0;
  }
};

// Byte offsets into the arena (0: absent), and the total (32-bit: load() keeps it in its frame).
struct ArenaLayout {
  std::uint32_t temperature = 0;
  std::uint32_t network = 0;
  std::uint32_t input_channel = 0, input_mean = 0, input_inv_std = 0;
  std::uint32_t output_channel = 0, output_mean = 0, output_std = 0;
  std::uint32_t layers = 0;
  std::uint32_t weights = 0;
  std::uint32_t region = 0;         // state (and load-time pack scratch)
  std::uint32_t hc_floats = 0;      // (h, c) of every LSTM layer, both buffers
  std::uint32_t gates_floats = 0;   // 4 max(H)
  std::uint32_t buf_floats = 0;     // each of the two buffers
  std::uint32_t region_floats = 0;  // max(state, scratch)
  std::uint32_t total = 0;
};

constexpr std::uint32_t align_up(std::size_t n) noexcept {
  return static_cast<std::uint32_t>((n + (kArenaAlign - 1)) & ~(kArenaAlign - 1));
}

// Floats of one LSTM layer's state (ArenaNetwork::h, c): [x slot, h] and c, each double-buffered.
constexpr std::uint32_t lstm_state_floats(std::uint32_t in, std::uint32_t out) noexcept {
  return 2u * (in + out) + 2u * out;
}

// The layout for a blob that blob_parse_spec() accepted (spec.nn within the compiled capacity,
// so every offset fits 32 bits: kMaxArenaBytes).
inline ArenaLayout arena_layout(const ModelSpec& spec) noexcept {
  ArenaLayout a;
  std::uint32_t at = 0;
  if (spec.temperature_degree != 0) {
    a.temperature = at;
    at += align_up(sizeof(TemperatureTerms<float>));
  }
  const NnShape& nn = spec.nn;
  if (nn.mode == NnMode::kNone) {
    a.total = at;
    return a;
  }
  const std::uint32_t n_in = nn.n_inputs, n_out = nn.n_outputs;
  a.network = at;
  at += align_up(sizeof(ArenaNetwork));
  a.input_channel = at;
  at += align_up(n_in);
  a.input_mean = at;
  at += align_up(4u * n_in);
  a.input_inv_std = at;
  at += align_up(4u * n_in);
  a.output_channel = at;
  at += align_up(n_out);
  a.output_mean = at;
  at += align_up(4u * n_out);
  a.output_std = at;
  at += align_up(4u * n_out);
  a.layers = at;
  at += align_up(sizeof(ArenaLayer) * nn.n_layers);
  a.weights = at;
  at += align_up(4u * nn.n_weights);
  // u goes to the first layer's input slot when it is an LSTM (network_forward), else to buf 0.
  std::uint32_t max_h = 0, max_buf = nn.layers[0].type == LayerType::kLstm ? 0u : n_in;
  std::uint32_t scratch = 0;
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    const std::uint32_t in = d.in, out = d.out;
    std::uint32_t s = 0;
    if (d.type == LayerType::kLstm) {
      a.hc_floats += lstm_state_floats(in, out);
      max_h = out > max_h ? out : max_h;
      s = nn::panel_rows(4u * out) * (in > out ? in : out);
    } else {
      max_buf = out > max_buf ? out : max_buf;
      s = nn::panel_rows(out) * in;
    }
    scratch = s > scratch ? s : scratch;
  }
  a.gates_floats = 4u * max_h;
  a.buf_floats = max_buf;
  const std::uint32_t state = a.hc_floats + a.gates_floats + 2u * a.buf_floats;
  a.region_floats = state > scratch ? state : scratch;
  a.region = at;
  at += align_up(4u * static_cast<std::size_t>(a.region_floats));
  a.total = at;
  return a;
}

}  // namespace imucal::detail
