/* imucal target runtime, C API for firmware written in C. Same code as the C++ API (runtime.hpp).
 *
 *   static imucal_runtime_t rt;                 // caller-owned storage, no heap
 *   imucal_runtime_init(&rt);                   // classical blobs (with temperature terms too)
 *   if (imucal_load(&rt, blob, blob_size) != IMUCAL_OK) { ... }
 *   if (imucal_bind(&rt, "imu0") != IMUCAL_OK) { ... }   // the blob is for this sensor
 *   uint32_t flags = imucal_correct(&rt, gyro_in, accel_in, temp_c, gyro_out, accel_out);
 *
 * A blob with a network needs an arena the application provides, sized by the blob (as TFLM's):
 *
 *   size_t need;                                // or a build-time constant from imucal inspect
 *   imucal_required_bytes(blob, blob_size, &need);
 *   static IMUCAL_ARENA(arena, 8192);           // aligned static bytes; 8192 >= need
 *   imucal_runtime_init_arena(&rt, arena, sizeof arena);
 *   imucal_load(&rt, blob, blob_size);          // IMUCAL_ERR_ARENA when the arena is too small
 *
 * Per sample: accel f = M_a^-1 (f_hat - b_a) (Eq. 2.13), gyro w = M_g^-1 (w_hat - b_g - G f)
 * (Eq. 2.14), in the blob's units (rad/s, m/s^2 for SI blobs), then the blob's network if any.
 * Returns IMUCAL_SAMPLE_* flags. */
#ifndef IMUCAL_RUNTIME_H
#define IMUCAL_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#include "imucal/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes of the runtime object itself (sizeof(imucal::Runtime), checked at compile time; pointers
 * make it larger on a 64-bit host), and of the inline arena imucal_runtime_init() gives it: what
 * any classical blob needs (its temperature terms). */
#if UINTPTR_MAX > 0xFFFFFFFFu
#define IMUCAL_RUNTIME_CORE_BYTES 288u
#else
#define IMUCAL_RUNTIME_CORE_BYTES 224u
#endif
#define IMUCAL_RUNTIME_INLINE_ARENA_BYTES 184u
#define IMUCAL_RUNTIME_STORAGE_BYTES (IMUCAL_RUNTIME_CORE_BYTES + IMUCAL_RUNTIME_INLINE_ARENA_BYTES)

typedef struct imucal_runtime {
  union {
    double align_;
    void* align_ptr_;
    unsigned char bytes[IMUCAL_RUNTIME_STORAGE_BYTES];
  } storage;
} imucal_runtime_t;

/* An arena variable: static IMUCAL_ARENA(name, bytes); aligned for the runtime. */
#define IMUCAL_ARENA(name, bytes) \
  union {                         \
    double align_;                \
    void* align_ptr_;             \
    unsigned char b[(bytes)];     \
  } name

/* Units a blob states (imucal_gyro_units / imucal_accel_units: the blob's own codes). */
typedef enum imucal_unit_system {
  IMUCAL_UNITS_SI = 0,     /* rad/s and m/s^2 */
  IMUCAL_UNITS_COUNTS = 1, /* raw sensor counts for both */
  IMUCAL_UNITS_OTHER = 2,  /* deg/s or g, or a mix: see the per-sensor codes */
  IMUCAL_UNITS_NONE = 3    /* nothing loaded */
} imucal_units_t;

size_t imucal_runtime_size(void); /* sizeof(imucal::Runtime), <= IMUCAL_RUNTIME_CORE_BYTES */
void imucal_runtime_init(imucal_runtime_t* rt); /* with the inline arena */
/* With an application arena (any alignment: rounded up inside) instead of the inline one. */
void imucal_runtime_init_arena(imucal_runtime_t* rt, void* arena, size_t arena_bytes);
/* Validates a blob and sets *arena_bytes to the arena it needs (0: none). */
imucal_status_t imucal_required_bytes(const uint8_t* blob, size_t size, size_t* arena_bytes);
imucal_status_t imucal_load(imucal_runtime_t* rt, const uint8_t* blob, size_t size);
uint32_t imucal_correct(imucal_runtime_t* rt, const float gyro_in[3], const float accel_in[3],
                        float temp_c, float gyro_out[3], float accel_out[3]);
void imucal_reset(imucal_runtime_t* rt);
/* IMUCAL_OK when the loaded blob is for expected_sensor_id; else IMUCAL_ERR_SENSOR_MISMATCH and
 * the runtime is unloaded (samples flagged IMUCAL_SAMPLE_NOT_LOADED), IMUCAL_ERR_NOT_LOADED. */
imucal_status_t imucal_bind(imucal_runtime_t* rt, const char* expected_sensor_id);

/* Metadata of the loaded blob; a null rt or nothing loaded gives "", 0, IMUCAL_UNITS_NONE. */
const char* imucal_sensor_id(const imucal_runtime_t* rt);
float imucal_sample_rate_hz(const imucal_runtime_t* rt);
imucal_units_t imucal_units(const imucal_runtime_t* rt);
uint32_t imucal_gyro_units(const imucal_runtime_t* rt);  /* 0 rad/s, 1 deg/s, 2 counts */
uint32_t imucal_accel_units(const imucal_runtime_t* rt); /* 0 m/s^2, 1 g, 2 counts */
int imucal_has_network(const imucal_runtime_t* rt);
uint32_t imucal_format_version(const imucal_runtime_t* rt);
uint32_t imucal_blob_crc(const imucal_runtime_t* rt);       /* CRC-32 (zlib's) of the whole blob */
size_t imucal_arena_bytes(const imucal_runtime_t* rt);      /* the arena it was given */
size_t imucal_arena_used_bytes(const imucal_runtime_t* rt); /* what the loaded blob uses */
/* Identity instead of a blob: outputs = inputs, every sample IMUCAL_SAMPLE_UNCALIBRATED. */
imucal_status_t imucal_load_identity(imucal_runtime_t* rt);

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_RUNTIME_H */
