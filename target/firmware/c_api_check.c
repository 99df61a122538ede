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
