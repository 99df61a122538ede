// The network of a model (NnSection) prepared for inference, for every scalar type: what load()
// precomputes (1/std per input, b_ih + b_hh per LSTM layer, the weight offsets of every layer) and
// the recurrent state, at fixed capacity (capacity.hpp). network_forward() is steps 2-3 of the
// per-sample order, which correction.hpp numbers and strings together with steps 1 and 5:
//   u_k = (s[input_channel[k]] - input_mean[k]) * (1 / input_std[k])   (1/std at load)
//   the layers in list order (kernels.hpp); LSTM (h, c) carried between samples
//   y_o = v_o * output_std[o] + output_mean[o]
//
// network_forward() is written against members, not types: a Plan has mode, n_inputs, n_outputs,
// n_layers, uses_temp, packed, inputs_in_order, input_channel[k], input_mean[k], input_inv_std[k],
// output_channel[o], output_mean[o], output_std[o] and layers[l] (LayerPlan); a State has cur,
// h(b, l, H), c(b, l, H), gates() and buf(i). NetworkParams / NetworkState below are the
// fixed-capacity forms (host, benches); the target runtime's are sized by the blob and live in its
// arena (target/src/runtime_arena.hpp). Both run the same kernels in the same order: the same sums.
//
// State: every LSTM layer's (h, c) is double-buffered. A step reads buffer `cur` and writes the
// other; commit() makes the new one current. A sample that must not change the state is simply
// not committed, so nothing is ever copied. reset() zeroes both buffers (PyTorch's default h0, c0).
// Right before each h(b, l) a State keeps the layer's input slot (in floats): the packed LSTM
// kernel reads [x; h] as one vector (kernels.hpp pack_lstm_panels), so network_forward writes the
// layer's input there (the first layer's normalised u directly; a later layer's by a copy).
#pragma once

#include <cstdint>

#include "imucal/blob_layout.hpp"
#include "imucal/capacity.hpp"
#include "imucal/model.hpp"
#include "imucal/nn/activations.hpp"
#include "imucal/nn/kernels.hpp"
#include "imucal/status.h"

namespace imucal::nn {

inline constexpr std::uint32_t kSampleChannels = static_cast<std::uint32_t>(Channel::kCount);  // 7

struct LayerPlan {
  LayerType type = LayerType::kDense;
  Activation activation = Activation::kNone;
  std::uint32_t in = 0, out = 0;
  std::uint32_t w_ih = 0;  // dense: weight; lstm: weight_ih (offsets into the weight array)
  std::uint32_t w_hh = 0;  // lstm: weight_hh
  std::uint32_t bias = 0;  // dense: bias; lstm: bias_ih slot, holding b_ih + b_hh after fold
  std::uint32_t bias_hh = 0;
};

template <typename T>
struct NetworkParams {
  NnMode mode = NnMode::kNone;
  std::uint32_t n_inputs = 0, n_outputs = 0, n_layers = 0;
  bool uses_temp = false;
  std::uint32_t input_channel[kMaxNnInputs] = {};
  bool inputs_in_order = true;  // input_channel[k] = input_channel[0] + k for every k
  T input_mean[kMaxNnInputs] = {};
  T input_inv_std[kMaxNnInputs] = {};
  std::uint32_t output_channel[kMaxNnOutputs] = {};
  T output_mean[kMaxNnOutputs] = {};
  T output_std[kMaxNnOutputs] = {};
  LayerPlan layers[kMaxNnLayers] = {};
  // Layout of the weight array: false = the blob's row-major (what make_network_params leaves),
  // true = panels (pack_network, kernels.hpp). network_forward runs the matching kernels.
  bool packed = false;
};

template <typename T>
struct NetworkState {
  // Each h_[b][l]: the input slot (kInSlot floats, the input at its end), then h.
  static constexpr std::uint32_t kInSlot =
      static_cast<std::uint32_t>(kMaxNnWidth > kMaxNnInputs ? kMaxNnWidth : kMaxNnInputs);
  T h_[2][kMaxNnLayers][kInSlot + kMaxNnWidth];
  T c_[2][kMaxNnLayers][kMaxNnWidth];
  std::uint32_t cur;
  // Scratch of one step (not state): the 4H gate pre-activations and two dense ping-pong buffers.
  T gates_[4 * kMaxNnWidth];
  T buf_[2][kMaxNnWidth];

  void reset() noexcept {
    for (std::uint32_t b = 0; b < 2; ++b) {
      for (std::uint32_t l = 0; l < kMaxNnLayers; ++l) {
        for (std::uint32_t j = 0; j < kInSlot + kMaxNnWidth; ++j) h_[b][l][j] = T(0);
        for (std::uint32_t j = 0; j < kMaxNnWidth; ++j) c_[b][l][j] = T(0);
      }
    }
    cur = 0;
  }
  void commit() noexcept { cur ^= 1u; }
  T* h(std::uint32_t b, std::uint32_t l, std::uint32_t) noexcept { return h_[b][l] + kInSlot; }
  T* c(std::uint32_t b, std::uint32_t l, std::uint32_t) noexcept { return c_[b][l]; }
  T* gates() noexcept { return gates_; }
  T* buf(std::uint32_t i) noexcept { return buf_[i]; }
  // The h buffers as pack_network's scratch at load time (kPanelScratch elements); reset() after.
  T* load_scratch() noexcept { return &h_[0][0][0]; }
  static_assert(2 * kMaxNnLayers * (kInSlot + kMaxNnWidth) >= kPanelScratch,
                "h must hold a panel block");
};

// Checks `nn` against the compiled capacity and its own consistency (blob_parse() already does for
// a blob; a host-built Model gets the same checks) and fills `p`. IMUCAL_ERR_CAPACITY or
// IMUCAL_ERR_BAD_VALUE on failure.
template <typename T>
inline imucal_status_t make_network_params(const NnSection& nn, NetworkParams<T>& p) noexcept {
  p = NetworkParams<T>{};
  if (nn.mode == NnMode::kNone) return IMUCAL_OK;
  if (nn.mode != NnMode::kResidual && nn.mode != NnMode::kReplace) return IMUCAL_ERR_BAD_VALUE;
  if (nn.n_inputs == 0 || nn.n_outputs == 0 || nn.n_layers == 0) return IMUCAL_ERR_BAD_VALUE;
  const NnDims dims{nn.n_layers, nn.n_inputs, nn.n_outputs, nn.n_weights};
  if (check_nn_capacity(dims) != IMUCAL_OK) return IMUCAL_ERR_CAPACITY;
  p.mode = nn.mode;
  p.n_inputs = nn.n_inputs;
  p.n_outputs = nn.n_outputs;
  p.n_layers = nn.n_layers;
  for (std::uint32_t k = 0; k < nn.n_inputs; ++k) {
    const auto ch = static_cast<std::uint32_t>(nn.input_channel[k]);
    if (ch >= kSampleChannels || !(nn.input_std[k] > 0.0f)) return IMUCAL_ERR_BAD_VALUE;
    p.input_channel[k] = ch;
    p.inputs_in_order = p.inputs_in_order && ch == p.input_channel[0] + k;
    p.uses_temp = p.uses_temp || nn.input_channel[k] == Channel::kTemp;
    p.input_mean[k] = static_cast<T>(nn.input_mean[k]);
    p.input_inv_std[k] = static_cast<T>(1.0 / static_cast<double>(nn.input_std[k]));
  }
  for (std::uint32_t o = 0; o < nn.n_outputs; ++o) {
    const auto ch = static_cast<std::uint32_t>(nn.output_channel[o]);
    if (ch >= static_cast<std::uint32_t>(Channel::kTemp)) return IMUCAL_ERR_BAD_VALUE;
    p.output_channel[o] = ch;
    p.output_mean[o] = static_cast<T>(nn.output_mean[o]);
    p.output_std[o] = static_cast<T>(nn.output_std[o]);
  }
  std::uint32_t width = nn.n_inputs;
  std::uint32_t used = 0;
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    LayerPlan& L = p.layers[l];
    if (d.in == 0 || d.out == 0) return IMUCAL_ERR_BAD_VALUE;
    if (check_nn_capacity(dims, nn.layers, l + 1) != IMUCAL_OK) return IMUCAL_ERR_CAPACITY;
    if (d.in != width || d.weight_offset != used) return IMUCAL_ERR_BAD_VALUE;
    if (d.type != LayerType::kDense && d.type != LayerType::kLstm) return IMUCAL_ERR_BAD_VALUE;
    const std::size_t count = layer_weight_count(d.type, d.in, d.out);
    L.type = d.type;
    L.activation = d.type == LayerType::kDense ? d.activation : Activation::kNone;
    L.in = d.in;
    L.out = d.out;
    L.w_ih = used;
    if (d.type == LayerType::kDense) {
      L.bias = used + d.out * d.in;
    } else {
      L.w_hh = used + 4 * d.out * d.in;
      L.bias = L.w_hh + 4 * d.out * d.out;
      L.bias_hh = L.bias + 4 * d.out;
    }
    used += static_cast<std::uint32_t>(count);
    width = d.out;
  }
  if (width != nn.n_outputs || used != nn.n_weights) return IMUCAL_ERR_BAD_VALUE;
  return IMUCAL_OK;
}

// In place: b_ih += b_hh and b_hh = 0 for every LSTM layer (the same function, PyTorch's
// equations; one addition fewer per gate per sample). Call once, after make_network_params().
// Plan: NetworkParams or the runtime's arena plan (bias_hh = bias + 4 out, the blob's order).
template <typename T, typename Plan>
inline void fold_lstm_biases(const Plan& p, T* weights) noexcept {
  for (std::uint32_t l = 0; l < p.n_layers; ++l) {
    const auto& L = p.layers[l];
    if (L.type != LayerType::kLstm) continue;
    const std::uint32_t bias_hh = L.bias + 4u * L.out;
    for (std::uint32_t r = 0; r < 4u * L.out; ++r) {
      weights[L.bias + r] += weights[bias_hh + r];
      weights[bias_hh + r] = T(0);
    }
  }
}

// In place: every layer's weight matrices (dense W; LSTM W_ih and W_hh, as the one [W_ih | W_hh])
// from row-major to panels (kernels.hpp), and p.packed = true. On the way, all exact (powers of two
// and permutations): the LSTM sigmoid-gate rows of W_ih, W_hh and the bias halved
// (halve_sigmoid_gate_rows); where kInterleavedGates the gate rows unit-interleaved
// (interleave_gate_rows); and, since the panel path's LSTM holds 2 h (lstm_cell kHalved), every
// weight that reads an LSTM's h halved (its W_hh, the next layer's input weights: halve_all) and,
// when the last layer is an LSTM, output_std (n_outputs floats) too. Biases stay where they are.
// Call once, after make_network_params() and fold_lstm_biases() (the halving takes the folded
// bias); a second call does nothing. scratch: kPanelScratch elements (or panel_rows(rows) x cols
// of the largest block, runtime_arena.hpp), not overlapping `weights`.
template <typename T, typename Plan>
inline void pack_network(Plan& p, T* weights, T* scratch, T* output_std) noexcept {
  if (p.packed) return;
  for (std::uint32_t l = 0; l < p.n_layers; ++l) {
    const auto& L = p.layers[l];
    const bool reads_h = l > 0 && p.layers[l - 1].type == LayerType::kLstm;
    if (reads_h) halve_all(weights + L.w_ih, (L.type == LayerType::kLstm ? 4u : 1u) * L.out * L.in);
    if (L.type == LayerType::kLstm) {
      halve_sigmoid_gate_rows(weights + L.w_ih, L.out, L.in);
      halve_sigmoid_gate_rows(weights + L.w_hh, L.out, L.out);
      halve_sigmoid_gate_rows(weights + L.bias, L.out, 1);
      halve_all(weights + L.w_hh, 4u * L.out * L.out);
      if constexpr (kInterleavedGates) {
        interleave_gate_rows(weights + L.w_ih, L.out, L.in, scratch);
        interleave_gate_rows(weights + L.w_hh, L.out, L.out, scratch);
        interleave_gate_rows(weights + L.bias, L.out, 1u, scratch);
      }
      pack_lstm_panels(weights + L.w_ih, 4 * L.out, L.in, L.out, scratch);  // W_hh follows W_ih
    } else {
      pack_panels(weights + L.w_ih, L.out, L.in, scratch);
    }
  }
  if (p.n_layers > 0 && p.layers[p.n_layers - 1].type == LayerType::kLstm)
    halve_all(output_std, p.n_outputs);
  p.packed = true;
}

// Steps 2-3 on a classically corrected sample s (gx gy gz ax ay az temp): returns the last
// layer's outputs v (normalised; step 4, y_o = v_o output_std[o] + output_mean[o], is the
// caller's: correction.hpp correct_network fuses it with step 5). v lives in the state's buffers
// until the next step. Writes the LSTM layers' next state; the caller commits it (or not).
template <typename T, typename Act, typename Plan, typename State>
IMUCAL_NN_FLATTEN inline const T* network_forward(const Plan& p, const T* w, State& st,
                                                  const T s[kSampleChannels]) noexcept {
  const std::uint32_t cur = st.cur & 1u, nxt = cur ^ 1u;
  T* const buf0 = st.buf(0);
  T* const buf1 = st.buf(1);
  // u straight into the first layer's input slot when that layer is a packed LSTM.
  const auto& L0 = p.layers[0];
  T* u = p.packed && L0.type == LayerType::kLstm ? st.h(cur, 0, L0.out) - L0.in : buf0;
  if (p.inputs_in_order) {  // the usual case: no index per input
    const T* const sk = s + p.input_channel[0];
    for (std::uint32_t k = 0; k < p.n_inputs; ++k)
      u[k] = (sk[k] - p.input_mean[k]) * p.input_inv_std[k];
  } else {
    for (std::uint32_t k = 0; k < p.n_inputs; ++k) {
      u[k] = (s[p.input_channel[k]] - p.input_mean[k]) * p.input_inv_std[k];
    }
  }
  const T* x = u;
  for (std::uint32_t l = 0; l < p.n_layers; ++l) {
    const auto& L = p.layers[l];
    if (L.type == LayerType::kLstm) {
      T* const h_nxt = st.h(nxt, l, L.out);
      if (p.packed) {
        T* const xh = st.h(cur, l, L.out) - L.in;  // [x; h]: x into the slot before h
        if (x != xh) {
          for (std::uint32_t k = 0; k < L.in; ++k) xh[k] = x[k];
        }
        const T* const c_cur = st.c(cur, l, L.out);
        T* const c_nxt = st.c(nxt, l, L.out);
        with_width(L.out, [&](auto hidden) IMUCAL_NN_LAMBDA_INLINE {
          lstm_forward_panels<T, Act>(w + L.w_ih, w + L.bias, L.in, hidden, xh, c_cur, h_nxt, c_nxt,
                                      st.gates());
        });
      } else {
        lstm_forward<T, Act>(w + L.w_ih, w + L.w_hh, w + L.bias, L.in, L.out, x,
                             st.h(cur, l, L.out), st.c(cur, l, L.out), h_nxt, st.c(nxt, l, L.out),
                             st.gates());
      }
      x = h_nxt;
    } else {
      T* out = x == buf0 ? buf1 : buf0;
      if (p.packed) {
        with_width(L.in, [&](auto in) IMUCAL_NN_LAMBDA_INLINE {
          dense_forward_panels<T, Act>(w + L.w_ih, w + L.bias, in, L.out, L.activation, x, out);
        });
      } else {
        dense_forward<T, Act>(w + L.w_ih, w + L.bias, L.in, L.out, L.activation, x, out);
      }
      x = out;
    }
  }
  return x;
}

}  // namespace imucal::nn
