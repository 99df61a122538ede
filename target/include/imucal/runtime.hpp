// The target runtime: load a blob once, then correct every sample (C++ API; C API in
// imucal_runtime.h). Allocation-free, exception-free, RTTI-free; the object lives in storage the
// caller provides (a static or an arena): sizeof(imucal::Runtime) bytes, reported by
// imucal_runtime_size().
//
//   imucal::Runtime rt;                       // e.g. static
//   if (rt.load(blob, blob_size) != IMUCAL_OK) { ... }   // validates everything
//   uint32_t flags = rt.correct(in, out);     // per sample: noexcept, bounded, float32
//
// correct() applies Eq. 2.13 / 2.14 in the calibration's units (SI for SI blobs), then the blob's
// network if it has one (normalise, dense / LSTM layers, de-normalise, residual or replace), in
// the order correction.hpp defines once (correct_sample). LSTM state is kept from sample to
// sample until reset(). A sample whose input is NaN/inf (or whose temp is, when the network reads
// temp) is flagged, its affected outputs are NaN and the network is skipped; a sample at or beyond
// the blob's range on any axis is corrected (network included) but flagged saturated. Neither
// changes any state. Activations: on the Cortex-M4F the fast rational ones (nn/activations.hpp
// states and tests their error bound against libm), on x86 libm (expf, tanhf);
// -DIMUCAL_FAST_ACTIVATIONS=1 / =0 chooses either on either.
//
// After load(), model().nn.weights holds each LSTM layer's b_ih + b_hh in its bias_ih slot and
// zeros in bias_hh (the same network, one addition fewer per gate), and every weight matrix in
// the panel layout of nn/kernels.hpp (repacked in place, no second copy): read it together with
// network(), whose `packed` says so, not with a fresh make_network_params().
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/correction.hpp"
#include "imucal/model.hpp"
#include "imucal/status.h"

namespace imucal {

struct ImuSample {
  float gyro[3];   // measured angular rate (blob's gyro units, rad/s for SI)
  float accel[3];  // measured specific force (blob's accel units, m/s^2 for SI)
  float temp;      // deg C; NaN when the recording has none
};

struct CorrectedSample {
  float gyro[3];
  float accel[3];
};

class Runtime {
 public:
  // Validates and loads a blob of exactly `size` bytes. The runtime keeps its own copy of every
  // parameter, so the bytes may be freed afterwards. On failure the runtime is left unloaded.
  imucal_status_t load(const std::uint8_t* data, std::size_t size) noexcept;

  // Corrects one sample; returns IMUCAL_SAMPLE_* flags (0 = normal).
  std::uint32_t correct(const ImuSample& in, CorrectedSample& out) noexcept;

  // Identity instead of a blob (nothing valid for this sensor): outputs = inputs, every sample
  // flagged IMUCAL_SAMPLE_UNCALIBRATED (+ the non-finite flags); loaded() stays false.
  void load_identity() noexcept;

  // Clears sample-to-sample state (the NN's recurrent state); the loaded model stays.
  void reset() noexcept;

  bool loaded() const noexcept { return loaded_; }
  bool identity() const noexcept { return identity_; }
  const Model& model() const noexcept { return model_; }
  // The prepared network (offsets, 1/std, layout) that goes with model().nn.weights.
  const nn::NetworkParams<float>& network() const noexcept { return net_; }

 private:
  Model model_;
  CorrectionParams<float> params_{};
  SampleLimits<float> limits_{};
  nn::NetworkParams<float> net_{};
  nn::NetworkState<float> state_{};
  bool loaded_ = false;
  bool identity_ = false;
};

}  // namespace imucal
