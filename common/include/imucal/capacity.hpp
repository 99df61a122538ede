// What fits the target runtime, in one place (DESIGN note 6): the compile-time capacities and the
// one check of a network's dimensions against them, check_nn_capacity(), which every reader and
// writer of a network calls (blob_parse, blob_write, make_network_params, the host's JSON reader
// and trainer). A blob whose dimensions exceed these is refused at load with IMUCAL_ERR_CAPACITY;
// the runtime's RAM is what the blob needs (its arena, runtime.hpp), not these numbers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/blob_layout.hpp"
#include "imucal/status.h"

namespace imucal {

// The network capacities are a configuration: -DIMUCAL_MAX_NN_WIDTH=... etc. (CMake cache
// variables of the same names set them for the host and the firmware build alike). They bound what
// a blob may describe; the target runtime's RAM does not depend on them (the network lives in the
// arena the application gives it, sized by the blob: runtime.hpp). The host's Model holds
// kMaxNnWeights floats (4 bytes each). Defaults: the thesis's networks (a 60-100-neuron dense
// hidden layer, an LSTM of 60 feeding a dense layer of 60) fit.
#ifndef IMUCAL_MAX_NN_WIDTH
#define IMUCAL_MAX_NN_WIDTH 128
#endif
#ifndef IMUCAL_MAX_NN_WEIGHTS
#define IMUCAL_MAX_NN_WEIGHTS 32768
#endif
#ifndef IMUCAL_MAX_BLOB_BYTES
#define IMUCAL_MAX_BLOB_BYTES 262144
#endif

inline constexpr std::size_t kSensorIdBytes = 32;  // NUL-padded ASCII, at least one NUL
inline constexpr std::size_t kMaxNnInputs = 8;     // channels picked from a corrected sample
inline constexpr std::size_t kMaxNnOutputs = 6;    // gx gy gz ax ay az
inline constexpr std::size_t kMaxNnLayers = 4;
inline constexpr std::size_t kMaxNnWidth = IMUCAL_MAX_NN_WIDTH;      // dense out / LSTM hidden
inline constexpr std::size_t kMaxNnWeights = IMUCAL_MAX_NN_WEIGHTS;  // floats over all layers
inline constexpr std::size_t kMaxBlobBytes = IMUCAL_MAX_BLOB_BYTES;
static_assert(kMaxNnWidth >= 1 && kMaxNnWidth <= 4096, "IMUCAL_MAX_NN_WIDTH: 1..4096");
static_assert(kMaxNnWeights >= 1 && kMaxNnWeights <= (1u << 26), "IMUCAL_MAX_NN_WEIGHTS: 1..2^26");

// The limit a network exceeds.
enum class CapacityLimit : std::uint8_t { kNone, kLayers, kInputs, kOutputs, kWeights, kWidth };

// Where check_nn_capacity() failed.
struct CapacityFault {
  CapacityLimit limit = CapacityLimit::kNone;
  // kWidth, and kWeights summed over layers: the first layer that does not fit
  std::size_t layer = 0;
  bool input_side = false;   // kWidth: the layer's input width (true) or its output width (false)
  std::size_t value = 0;     // what the network asks for: a count, a width or a weight total
  std::size_t capacity = 0;  // the limit it exceeds (kMaxNn*)
};

// A network's counts; a count not known yet is 0 (0 always fits).
struct NnDims {
  std::size_t n_layers = 0;
  std::size_t n_inputs = 0;
  std::size_t n_outputs = 0;
  std::size_t n_weights = 0;  // the total a model states, if it states one
};

namespace detail {
struct NoLayer {
  LayerType type;
  std::size_t in, out;
};
inline imucal_status_t capacity_fault(CapacityFault* fault, CapacityLimit limit, std::size_t layer,
                                      bool input_side, std::size_t value,
                                      std::size_t capacity) noexcept {
  if (fault != nullptr) *fault = CapacityFault{limit, layer, input_side, value, capacity};
  return IMUCAL_ERR_CAPACITY;
}
}  // namespace detail

// IMUCAL_OK when the network fits, else IMUCAL_ERR_CAPACITY and *fault (if non-null) says where.
// Checks, in this order: the counts (layers, inputs, outputs, stated weights), then the input and
// output width of each of layers[0, n_described), then the weights of those layers summed in order
// (layer_weight_count). Layer: anything with .type, .in, .out (NnLayerDesc, the trainer's layers);
// layers is read only once the counts fit, so n_described <= n_layers <= kMaxNnLayers is all it
// needs to hold. A parser that reads layer by layer calls it again for each layer with the layers
// so far.
template <typename Layer>
inline imucal_status_t check_nn_capacity(const NnDims& dims, const Layer* layers,
                                         std::size_t n_described,
                                         CapacityFault* fault = nullptr) noexcept {
  using detail::capacity_fault;
  if (dims.n_layers > kMaxNnLayers) {
    return capacity_fault(fault, CapacityLimit::kLayers, 0, false, dims.n_layers, kMaxNnLayers);
  }
  if (dims.n_inputs > kMaxNnInputs) {
    return capacity_fault(fault, CapacityLimit::kInputs, 0, false, dims.n_inputs, kMaxNnInputs);
  }
  if (dims.n_outputs > kMaxNnOutputs) {
    return capacity_fault(fault, CapacityLimit::kOutputs, 0, false, dims.n_outputs, kMaxNnOutputs);
  }
  if (dims.n_weights > kMaxNnWeights) {
    return capacity_fault(fault, CapacityLimit::kWeights, 0, false, dims.n_weights, kMaxNnWeights);
  }
  for (std::size_t l = 0; l < n_described; ++l) {
    const auto in = static_cast<std::size_t>(layers[l].in),
               out = static_cast<std::size_t>(layers[l].out);
    if (in > kMaxNnWidth)
      return capacity_fault(fault, CapacityLimit::kWidth, l, true, in, kMaxNnWidth);
    if (out > kMaxNnWidth)
      return capacity_fault(fault, CapacityLimit::kWidth, l, false, out, kMaxNnWidth);
  }
  std::size_t used = 0;  // widths <= kMaxNnWidth: no overflow
  for (std::size_t l = 0; l < n_described; ++l) {
    used += layer_weight_count(layers[l].type, static_cast<std::size_t>(layers[l].in),
                               static_cast<std::size_t>(layers[l].out));
    if (used > kMaxNnWeights) {
      return capacity_fault(fault, CapacityLimit::kWeights, l, false, used, kMaxNnWeights);
    }
  }
  return IMUCAL_OK;
}

// The counts alone (no layer described yet).
inline imucal_status_t check_nn_capacity(const NnDims& dims,
                                         CapacityFault* fault = nullptr) noexcept {
  return check_nn_capacity(dims, static_cast<const detail::NoLayer*>(nullptr), 0, fault);
}

}  // namespace imucal
