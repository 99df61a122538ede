/* imucal target runtime, C API for firmware written in C. Same code as the C++ API (runtime.hpp).
 *
 *   static imucal_runtime_t rt;                 // caller-owned storage, no heap
 *   imucal_runtime_init(&rt);
 *   if (imucal_load(&rt, blob, blob_size) != IMUCAL_OK) { ... }
 *   uint32_t flags = imucal_correct(&rt, gyro_in, accel_in, temp_c, gyro_out, accel_out);
 *
 * Per sample: accel f = M_a^-1 (f_hat - b_a) (Eq. 2.13), gyro w = M_g^-1 (w_hat - b_g - G f)
 * (Eq. 2.14), in the blob's units (rad/s, m/s^2 for SI blobs). Returns IMUCAL_SAMPLE_* flags. */
#ifndef IMUCAL_RUNTIME_H
#define IMUCAL_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#include "imucal/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes of storage one runtime needs; checked against the C++ object at compile time. */
#define IMUCAL_RUNTIME_STORAGE_BYTES 20736u

typedef struct imucal_runtime {
  union {
    double align_;
    unsigned char bytes[IMUCAL_RUNTIME_STORAGE_BYTES];
  } storage;
} imucal_runtime_t;

size_t imucal_runtime_size(void); /* bytes the runtime object actually uses */
void imucal_runtime_init(imucal_runtime_t* rt);
imucal_status_t imucal_load(imucal_runtime_t* rt, const uint8_t* blob, size_t size);
uint32_t imucal_correct(imucal_runtime_t* rt, const float gyro_in[3], const float accel_in[3],
                        float temp_c, float gyro_out[3], float accel_out[3]);
void imucal_reset(imucal_runtime_t* rt);
/* Identity instead of a blob: outputs = inputs, every sample IMUCAL_SAMPLE_UNCALIBRATED. */
imucal_status_t imucal_load_identity(imucal_runtime_t* rt);

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_RUNTIME_H */
