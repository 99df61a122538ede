// C API of the target runtime (imucal_runtime.h): a thin wrapper over imucal::Runtime living in
// caller-provided storage. Placement construction only; nothing is allocated.
#include <new>

#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"

static_assert(sizeof(imucal::Runtime) <= IMUCAL_RUNTIME_STORAGE_BYTES,
              "raise IMUCAL_RUNTIME_STORAGE_BYTES in imucal_runtime.h");
static_assert(alignof(imucal::Runtime) <= alignof(double), "runtime storage under-aligned");

namespace {
imucal::Runtime* as_runtime(imucal_runtime_t* rt) {
  return std::launder(reinterpret_cast<imucal::Runtime*>(rt->storage.bytes));
}
}  // namespace

extern "C" {

size_t imucal_runtime_size(void) { return sizeof(imucal::Runtime); }

void imucal_runtime_init(imucal_runtime_t* rt) {
  if (rt != nullptr) ::new (static_cast<void*>(rt->storage.bytes)) imucal::Runtime();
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

imucal_status_t imucal_load_identity(imucal_runtime_t* rt) {
  if (rt == nullptr) return IMUCAL_ERR_NULL;
  as_runtime(rt)->load_identity();
  return IMUCAL_OK;
}

}  // extern "C"
