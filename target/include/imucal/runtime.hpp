// The target runtime: load a blob once, then correct every sample (C++ API; C API in
// imucal_runtime.h). Allocation-free, exception-free, RTTI-free.
//
// Memory is sized by the blob (as TFLM's arena): the Runtime object itself is small and fixed
// (the classical correction, the metadata; sizeof(imucal::Runtime), a few hundred bytes), and
// everything a blob may add lives in an arena the application gives it: the temperature terms
// (when the blob has them) and the network (its plan, its weights, its state). How many bytes a
// blob needs is known before loading it (required_bytes()) and after (arena_used_bytes()).
//
//   alignas(imucal::kArenaAlign) static unsigned char arena[N];   // N >= required_bytes(blob)
//   static imucal::Runtime rt(arena, sizeof arena);
//   if (rt.load(blob, blob_size) != IMUCAL_OK) { ... }      // validates everything
//   if (rt.bind("imu0") != IMUCAL_OK) { ... }               // the blob is for this sensor
//   uint32_t flags = rt.correct(in, out);                  // per sample: noexcept, bounded,
//   float32
//
// or with the arena inside: static imucal::StaticRuntime<N> rt; a Runtime without an arena loads
// classical blobs without temperature terms. A blob that needs more than the arena is refused with
// IMUCAL_ERR_ARENA. A build configured with -DIMUCAL_RUNTIME_NN=0 (CMake option of the same
// name) has no network code at all and refuses a blob with a network (IMUCAL_ERR_UNSUPPORTED).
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
// The network's working weights (LSTM biases folded, matrices repacked in panels) stay private;
// the accessors give the metadata and the classical correction as loaded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/blob_layout.hpp"
#include "imucal/capacity.hpp"
#include "imucal/correction.hpp"
#include "imucal/status.h"
#include "imucal/temperature.hpp"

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

// Alignment the arena must have (its blocks hold pointers and floats).
inline constexpr std::size_t kArenaAlign = alignof(void*) > 4 ? alignof(void*) : 4;

// Arena bytes that suffice for every blob within the compiled capacities (capacity.hpp): the
// weights, 30 floats per unit of width (four LSTM layers' double-buffered state of 6 each: h with
// its input slot before it, and c; the gates, 4; two buffers, 2) and 1 KiB for the temperature
// terms and the plan. tests/unit/runtime_memory_test.cpp holds arena_layout() to it.
inline constexpr std::size_t kMaxArenaBytes = 1024 + 4 * kMaxNnWeights + 4 * 30 * kMaxNnWidth;

namespace detail {
struct ArenaNetwork;
}

class Runtime {
 public:
  Runtime() noexcept = default;  // no arena: classical blobs without temperature terms only
  // arena: `bytes` bytes aligned to kArenaAlign, owned by the caller, alive as long as the runtime.
  Runtime(void* arena, std::size_t bytes) noexcept { set_arena(arena, bytes); }
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // Another arena (null/0: none); unloads. A misaligned pointer is rounded up (bytes shrink).
  void set_arena(void* arena, std::size_t bytes) noexcept;

  // Validates a blob as load() does and sets *bytes to the arena bytes it needs (0 for a classical
  // blob without temperature terms). IMUCAL_ERR_NULL when bytes is null.
  static imucal_status_t required_bytes(const std::uint8_t* data, std::size_t size,
                                        std::size_t* bytes) noexcept;

  // Validates and loads a blob of exactly `size` bytes. The runtime keeps its own copy of every
  // parameter (in itself and its arena), so the bytes may be freed afterwards. On failure the
  // runtime is left unloaded.
  imucal_status_t load(const std::uint8_t* data, std::size_t size) noexcept;

  // Corrects one sample; returns IMUCAL_SAMPLE_* flags (0 = normal).
  std::uint32_t correct(const ImuSample& in, CorrectedSample& out) noexcept;

  // Identity instead of a blob (nothing valid for this sensor): outputs = inputs, every sample
  // flagged IMUCAL_SAMPLE_UNCALIBRATED (+ the non-finite flags); loaded() stays false. A load()
  // or a refused bind() ends it.
  void load_identity() noexcept;

  // Clears sample-to-sample state (the NN's recurrent state); the loaded model stays.
  void reset() noexcept;

  // IMUCAL_OK when the loaded blob's sensor id is `expected_sensor_id` (exact, case-sensitive);
  // else IMUCAL_ERR_SENSOR_MISMATCH and the runtime is unloaded (every sample flagged
  // IMUCAL_SAMPLE_NOT_LOADED), IMUCAL_ERR_NOT_LOADED when nothing is loaded, IMUCAL_ERR_NULL.
  imucal_status_t bind(const char* expected_sensor_id) noexcept;

  bool loaded() const noexcept { return loaded_; }
  // Whether load_identity() is in force (outputs = inputs, flagged uncalibrated).
  bool identity() const noexcept { return identity_; }
  // Metadata of the loaded blob ("", 0 when nothing is loaded).
  const char* sensor_id() const noexcept { return sensor_id_; }
  float sample_rate_hz() const noexcept { return sample_rate_hz_; }  // the blob's nominal rate
  GyroUnits gyro_units() const noexcept { return static_cast<GyroUnits>(gyro_units_); }
  AccelUnits accel_units() const noexcept { return static_cast<AccelUnits>(accel_units_); }
  bool has_network() const noexcept { return net_ != nullptr; }
  std::uint32_t format_version() const noexcept { return format_version_; }
  std::uint32_t blob_crc() const noexcept { return blob_crc_; }  // CRC-32 of the whole blob
  // The classical correction as loaded: M^-1, b and G of both sensors (Eq. 2.13/2.14), the
  // temperature terms (nullptr: the blob has none) and the saturation ranges.
  const ClassicalParams<float>& classical() const noexcept { return cal_; }
  const TemperatureTerms<float>* temperature() const noexcept { return temp_; }
  const SampleLimits<float>& limits() const noexcept { return limits_; }

  std::size_t arena_bytes() const noexcept { return arena_bytes_; }
  // Bytes of the arena the loaded blob uses (= required_bytes of that blob), 0 when none.
  std::size_t arena_used_bytes() const noexcept { return arena_used_; }

 private:
  void unload() noexcept;

  ClassicalParams<float> cal_{};
  SampleLimits<float> limits_{};
  const TemperatureTerms<float>* temp_ = nullptr;  // in the arena; nullptr: none
  detail::ArenaNetwork* net_ = nullptr;
  unsigned char* arena_ = nullptr;
  std::size_t arena_bytes_ = 0;
  std::size_t arena_used_ = 0;
  std::uint32_t blob_crc_ = 0;
  float sample_rate_hz_ = 0.0f;
  std::uint16_t format_version_ = 0;
  std::uint8_t gyro_units_ = 0, accel_units_ = 0;
  bool loaded_ = false;
  bool identity_ = false;
  char sensor_id_[kSensorIdBytes] = {};
};

// A Runtime with its arena inside (compile-time capacity): ArenaBytes >= required_bytes() of every
// blob it is to load.
template <std::size_t ArenaBytes>
class StaticRuntime : public Runtime {
 public:
  StaticRuntime() noexcept : Runtime(arena_, ArenaBytes) {}

 private:
  alignas(kArenaAlign) unsigned char arena_[ArenaBytes];
};

}  // namespace imucal
