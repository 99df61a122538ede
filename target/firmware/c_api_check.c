/* The C API (imucal_runtime.h) used from a C translation unit, as firmware written in C would:
 * caller-owned static storage, init, load, correct. The benchmark compares these outputs with the
 * C++ API's bit for bit. Compiled as ISO C11 with the embedded warning set. */
#include "c_api_check.h"

#include "bench_stream.h"
#include "imucal/imucal_runtime.h"

static imucal_runtime_t g_c_runtime; /* .bss, no heap */

int imucal_fw_c_api_run(const uint8_t* blob, size_t size, uint32_t n, float* gyro_out,
                        float* accel_out, uint32_t* flags_out) {
  imucal_bench_stream stream;
  imucal_status_t status;
  uint32_t i;
  imucal_runtime_init(&g_c_runtime);
  status = imucal_load(&g_c_runtime, blob, size);
  if (status != IMUCAL_OK) return (int)status;
  imucal_bench_stream_init(&stream, IMUCAL_BENCH_STREAM_SEED);
  for (i = 0; i < n; ++i) {
    float gyro[3], accel[3], temp;
    imucal_bench_stream_next(&stream, gyro, accel, &temp);
    flags_out[i] =
        imucal_correct(&g_c_runtime, gyro, accel, temp, gyro_out + 3 * i, accel_out + 3 * i);
  }
  return 0;
}

size_t imucal_fw_c_api_runtime_size(void) { return imucal_runtime_size(); }

int imucal_fw_c_api_meta_run(const uint8_t* blob, size_t size, imucal_fw_c_api_meta* out) {
  static imucal_runtime_t rt; /* .bss, its own inline arena */
  char other[40] = "not-";
  const char* id;
  size_t i;
  imucal_status_t status;
  const float gyro[3] = {0.0f, 0.0f, 0.0f}, accel[3] = {0.0f, 0.0f, 9.80665f};
  float gyro_out[3], accel_out[3];
  imucal_runtime_init(&rt);
  out->storage_bytes = sizeof rt;
  status = imucal_required_bytes(blob, size, &out->required_bytes);
  if (status != IMUCAL_OK) return (int)status;
  status = imucal_load(&rt, blob, size);
  if (status != IMUCAL_OK) return (int)status;
  id = imucal_sensor_id(&rt);
  for (i = 0; i < sizeof out->sensor_id - 1 && id[i] != '\0'; ++i) out->sensor_id[i] = id[i];
  out->sensor_id[i] = '\0';
  for (i = 0; i + 5 < sizeof other && id[i] != '\0'; ++i) other[4 + i] = id[i];
  other[4 + i] = '\0';
  out->sample_rate_hz = imucal_sample_rate_hz(&rt);
  out->units = (uint32_t)imucal_units(&rt);
  out->gyro_units = imucal_gyro_units(&rt);
  out->accel_units = imucal_accel_units(&rt);
  out->has_network = imucal_has_network(&rt);
  out->format_version = imucal_format_version(&rt);
  out->blob_crc = imucal_blob_crc(&rt);
  out->arena_used_bytes = imucal_arena_used_bytes(&rt);
  out->bind_ok = (int)imucal_bind(&rt, out->sensor_id);
  out->bind_other = (int)imucal_bind(&rt, other);
  out->flags_unbound = imucal_correct(&rt, gyro, accel, 25.0f, gyro_out, accel_out);
  out->bind_unloaded = (int)imucal_bind(&rt, out->sensor_id);
  out->reload = (int)imucal_load(&rt, blob, size);
  return 0;
}
