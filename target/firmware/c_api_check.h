/* c_api_check.c: the first n samples of the bench stream through the C API. */
#ifndef IMUCAL_FW_C_API_CHECK_H
#define IMUCAL_FW_C_API_CHECK_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Loads blob into a static imucal_runtime_t and corrects samples 0..n-1 of the bench stream into
 * gyro_out[3n], accel_out[3n], flags_out[n]. Returns 0, or the load status. */
int imucal_fw_c_api_run(const uint8_t* blob, size_t size, uint32_t n, float* gyro_out,
                        float* accel_out, uint32_t* flags_out);
size_t imucal_fw_c_api_runtime_size(void);

/* What a boot check reads through the C API, for the benchmark to compare with the C++ API. */
typedef struct imucal_fw_c_api_meta {
  char sensor_id[32];
  float sample_rate_hz;
  uint32_t units, gyro_units, accel_units;
  int has_network;
  uint32_t format_version, blob_crc;
  size_t required_bytes, arena_used_bytes, storage_bytes;
  int bind_ok;            /* imucal_bind(own id) */
  int bind_other;         /* imucal_bind("not-<id>"): IMUCAL_ERR_SENSOR_MISMATCH */
  uint32_t flags_unbound; /* imucal_correct after the refused bind: IMUCAL_SAMPLE_NOT_LOADED */
  int bind_unloaded;      /* imucal_bind after it: IMUCAL_ERR_NOT_LOADED */
  int reload;             /* imucal_load again: IMUCAL_OK */
} imucal_fw_c_api_meta;

/* Loads blob into a fresh static runtime (inline arena) and fills *out; 0, or the load status. */
int imucal_fw_c_api_meta_run(const uint8_t* blob, size_t size, imucal_fw_c_api_meta* out);

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_FW_C_API_CHECK_H */
