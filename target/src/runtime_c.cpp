// C API of the target runtime (imucal_runtime.h): a thin wrapper over imucal::Runtime living in
// caller-provided storage, followed by its inline arena. Placement construction only; nothing is
// allocated.
#include <new>

#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"

static_assert(sizeof(imucal::Runtime) <= IMUCAL_RUNTIME_CORE_BYTES,
              "raise IMUCAL_RUNTIME_CORE_BYTES in imucal_runtime.h");
static_assert(IMUCAL_RUNTIME_CORE_BYTES % imucal::kArenaAlign == 0, "inline arena misaligned");
static_assert(alignof(imucal::Runtime) <= alignof(imucal_runtime_t),
              "runtime storage under-aligned");
static_assert(sizeof(imucal::TemperatureTerms<float>) <= IMUCAL_RUNTIME_INLINE_ARENA_BYTES,
              "the inline arena must hold a classical blob's temperature terms");

namespace {
imucal::Runtime* as_runtime(imucal_runtime_t* rt) {
  return std::launder(reinterpret_cast<imucal::Runtime*>(rt->storage.bytes));
}
const imucal::Runtime* as_runtime(const imucal_runtime_t* rt) {
  return std::launder(reinterpret_cast<const imucal::Runtime*>(rt->storage.bytes));
}
}  // namespace

extern "C" {

size_t imucal_runtime_size(void) { return sizeof(imucal::Runtime); }

void imucal_runtime_init(imucal_runtime_t* rt) {
  if (rt == nullptr) return;
  ::new (static_cast<void*>(rt->storage.bytes)) imucal::Runtime(
      rt->storage.bytes + IMUCAL_RUNTIME_CORE_BYTES, IMUCAL_RUNTIME_INLINE_ARENA_BYTES);
}

void imucal_runtime_init_arena(imucal_runtime_t* rt, void* arena, size_t arena_bytes) {
  if (rt != nullptr)
    ::new (static_cast<void*>(rt->storage.bytes)) imucal::Runtime(arena, arena_bytes);
}

imucal_status_t imucal_required_bytes(const uint8_t* blob, size_t size, size_t* arena_bytes) {
  return imucal::Runtime::required_bytes(blob, size, arena_bytes);
}

imucal_status_t imucal_load(imucal_runtime_t* rt, const uint8_t* blob, size_t size) {
  if (rt == nullptr) return IMUCAL_ERR_NULL;
  return as_runtime(rt)->load(blob, size);
}

uint32_t imucal_correct(imucal_runtime_t* rt, const float gyro_in[3], const float accel_in[3],
                        float temp_c, float gyro_out[3], float accel_out[3]) {
  if (rt == nullptr || gyro_in == nullptr || accel_in == nullptr || gyro_out == nullptr ||
      accel_out == nullptr) {
    return IMUCAL_SAMPLE_NOT_LOADED;
  }
  imucal::ImuSample in{
      {gyro_in[0], gyro_in[1], gyro_in[2]}, {accel_in[0], accel_in[1], accel_in[2]}, temp_c};
  imucal::CorrectedSample out{};
  const uint32_t flags = as_runtime(rt)->correct(in, out);
  for (int i = 0; i < 3; ++i) {
    gyro_out[i] = out.gyro[i];
    accel_out[i] = out.accel[i];
  }
  return flags;
}

void imucal_reset(imucal_runtime_t* rt) {
  if (rt != nullptr) as_runtime(rt)->reset();
}

imucal_status_t imucal_bind(imucal_runtime_t* rt, const char* expected_sensor_id) {
  if (rt == nullptr) return IMUCAL_ERR_NULL;
  return as_runtime(rt)->bind(expected_sensor_id);
}

const char* imucal_sensor_id(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->sensor_id() : "";
}

float imucal_sample_rate_hz(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->sample_rate_hz() : 0.0f;
}

uint32_t imucal_gyro_units(const imucal_runtime_t* rt) {
  return rt != nullptr ? static_cast<uint32_t>(as_runtime(rt)->gyro_units()) : 0u;
}

uint32_t imucal_accel_units(const imucal_runtime_t* rt) {
  return rt != nullptr ? static_cast<uint32_t>(as_runtime(rt)->accel_units()) : 0u;
}

imucal_units_t imucal_units(const imucal_runtime_t* rt) {
  if (rt == nullptr || !as_runtime(rt)->loaded()) return IMUCAL_UNITS_NONE;
  const imucal::GyroUnits g = as_runtime(rt)->gyro_units();
  const imucal::AccelUnits a = as_runtime(rt)->accel_units();
  if (g == imucal::GyroUnits::kRadPerS && a == imucal::AccelUnits::kMPerS2) return IMUCAL_UNITS_SI;
  if (g == imucal::GyroUnits::kCounts && a == imucal::AccelUnits::kCounts)
    return IMUCAL_UNITS_COUNTS;
  return IMUCAL_UNITS_OTHER;
}

int imucal_has_network(const imucal_runtime_t* rt) {
  return rt != nullptr && as_runtime(rt)->has_network() ? 1 : 0;
}

uint32_t imucal_format_version(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->format_version() : 0u;
}

uint32_t imucal_blob_crc(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->blob_crc() : 0u;
}

size_t imucal_arena_bytes(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->arena_bytes() : 0u;
}

size_t imucal_arena_used_bytes(const imucal_runtime_t* rt) {
  return rt != nullptr ? as_runtime(rt)->arena_used_bytes() : 0u;
}

imucal_status_t imucal_load_identity(imucal_runtime_t* rt) {
  if (rt == nullptr) return IMUCAL_ERR_NULL;
  as_runtime(rt)->load_identity();
  return IMUCAL_OK;
}

}  // extern "C"
