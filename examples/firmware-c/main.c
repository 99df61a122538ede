/* The imucal runtime in a C firmware: the integration template (docs/firmware.md).
 *
 * At boot: load the calibration blob linked into flash (imucal_load checks its magic, version,
 * CRCs, sizes and numbers and refuses a bad one with a status), check that it is for this board's
 * sensor, then correct every raw sample as the sensor driver delivers it:
 *   accel  f = M_a^-1 (f_hat - b_a)          Eq. 2.13, m/s^2
 *   gyro   w = M_g^-1 (w_hat - b_g - G f)    Eq. 2.14, rad/s
 * (the blob's units: this one is SI). Each result comes with IMUCAL_SAMPLE_* flags (non-finite
 * input, saturation, temperature out of range). Prints through semihosting and exits 0 when the
 * blob was accepted and the stream corrected.
 *
 * Output, one line each ("bits" lines are float bits in hex, read by tests/hil/example_parity.cpp):
 *   load <status> <name>
 *   sensor <id> ok | sensor <id> mismatch, expected <id>
 *   sample <i> gyro <gx gy gz> rad/s accel <ax ay az> m/s^2 flags <f>      corrected values
 *   bits <i> <gx gy gz ax ay az temp in> <gx gy gz ax ay az out> <flags>
 *   corrected <n> flagged <k>
 *   status <s> */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "board.h"
#include "imucal/imucal_runtime.h"
#include "imucal_example_blob.h" /* imucal export --c-array imucal_example_blob */

/* The id this board's IMU answers with (a product reads it from the sensor or its EEPROM). */
#ifndef EXAMPLE_SENSOR_ID
#define EXAMPLE_SENSOR_ID "xsens-mti-g-710"
#endif

/* The runtime's storage: static (.bss), owned by the application, never heap. */
static imucal_runtime_t g_imu_cal;

/* Raw samples as the driver would deliver them (sensor frame, rad/s and m/s^2, deg C): at rest,
   then turning about z at 0.5 rad/s, tilted, then a dropped gyro reading (NaN) and an accel
   reading past the blob's 50 m/s^2 range, both of which come back flagged. */
typedef struct raw_sample {
  float gyro[3];
  float accel[3];
  float temp_c;
} raw_sample;

static const raw_sample kStream[] = {
    {{0.00339f, -0.00342f, 0.00338f}, {0.05800f, -0.04347f, 9.95383f}, 25.0f},
    {{0.00341f, -0.00340f, 0.00339f}, {0.05803f, -0.04345f, 9.95380f}, 25.0f},
    {{0.00338f, -0.00343f, 0.00337f}, {0.05798f, -0.04350f, 9.95386f}, 25.1f},
    {{0.00302f, -0.00390f, 0.50414f}, {0.36112f, -0.24172f, 9.94680f}, 25.1f},
    {{0.00304f, -0.00388f, 0.50411f}, {0.36109f, -0.24170f, 9.94683f}, 25.1f},
    {{0.00301f, -0.00391f, 0.50416f}, {0.36115f, -0.24175f, 9.94678f}, 25.2f},
    {{NAN, -0.00340f, 0.00339f}, {0.05803f, -0.04345f, 9.95380f}, 25.2f},
    {{0.00339f, -0.00342f, 0.00338f}, {60.0f, -0.04347f, 9.95383f}, 25.2f},
};
#define STREAM_LENGTH (sizeof kStream / sizeof kStream[0])

/* Is the loaded blob for this sensor? 1 if so. imucal_bind compares the blob's sensor id (exact,
   case-sensitive) with the one this firmware expects; on a mismatch it unloads the runtime
   (IMUCAL_ERR_SENSOR_MISMATCH), so a wrong blob can never correct a sample. */
static int check_sensor(imucal_runtime_t* rt, const char* expected) {
  imucal_status_t st;
  board_puts("sensor ");
  board_puts(imucal_sensor_id(rt)); /* before bind: a refused bind unloads the runtime */
  st = imucal_bind(rt, expected);
  if (st != IMUCAL_OK) {
    board_puts(" ");
    board_puts(imucal_status_name(st));
    board_puts(", expected ");
    board_puts(expected);
    board_puts("\n");
    return 0;
  }
  board_puts(" ok\n");
  return 1;
}

static uint32_t float_bits(float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  return u;
}

static void print_vector(const char* name, const float v[3], const char* unit) {
  int k;
  board_puts(name);
  for (k = 0; k < 3; ++k) {
    board_puts(" ");
    board_put_fixed(v[k]);
  }
  board_puts(" ");
  board_puts(unit);
}

static void print_float_bits(const float* v, int n) {
  int k;
  for (k = 0; k < n; ++k) {
    board_puts(" ");
    board_put_hex(float_bits(v[k]));
  }
}

static void print_bits(uint32_t i, const raw_sample* in, const float gyro[3], const float accel[3],
                       uint32_t flags) {
  board_puts("bits ");
  board_put_u32(i);
  print_float_bits(in->gyro, 3);
  print_float_bits(in->accel, 3);
  print_float_bits(&in->temp_c, 1);
  print_float_bits(gyro, 3);
  print_float_bits(accel, 3);
  board_puts(" ");
  board_put_hex(flags);
  board_puts("\n");
}

int main(void) {
  const uint8_t* blob = imucal_example_blob;
  imucal_status_t status;
  uint32_t i, flagged = 0;

  board_puts("imucal example firmware (C, Cortex-M4F, mps2-an386)\n");
  board_puts("runtime_storage ");
  board_put_u32((uint32_t)sizeof g_imu_cal);
  board_puts(" bytes, used ");
  board_put_u32((uint32_t)imucal_runtime_size());
  board_puts("\n");

  /* 1. Load: validates the whole blob; on any failure the runtime stays unloaded and every
        imucal_correct() returns IMUCAL_SAMPLE_NOT_LOADED with NaN outputs. */
  imucal_runtime_init(&g_imu_cal);
  status = imucal_load(&g_imu_cal, blob, imucal_example_blob_size);
  board_puts("load ");
  board_put_u32((uint32_t)status);
  board_puts(" ");
  board_puts(imucal_status_name(status));
  board_puts("\n");
  if (status != IMUCAL_OK) return 1;

  /* 2. Bind: a valid blob for another sensor is as wrong as a corrupt one. A product would run
        uncalibrated (raw samples, flagged) and report it; the example stops. */
  if (!check_sensor(&g_imu_cal, EXAMPLE_SENSOR_ID)) return 2;

  /* 3. Correct each sample (noexcept, allocation-free, constant time per sample). */
  for (i = 0; i < STREAM_LENGTH; ++i) {
    const raw_sample* in = &kStream[i];
    float gyro[3], accel[3];
    const uint32_t flags = imucal_correct(&g_imu_cal, in->gyro, in->accel, in->temp_c, gyro, accel);
    if (flags != IMUCAL_SAMPLE_OK) ++flagged;
    board_puts("sample ");
    board_put_u32(i);
    board_puts(" ");
    print_vector("gyro", gyro, "rad/s");
    board_puts(" ");
    print_vector("accel", accel, "m/s^2");
    board_puts(" flags ");
    board_put_u32(flags);
    board_puts("\n");
    print_bits(i, in, gyro, accel, flags);
  }
  board_puts("corrected ");
  board_put_u32((uint32_t)STREAM_LENGTH);
  board_puts(" flagged ");
  board_put_u32(flagged);
  board_puts("\nstatus 0\n");
  return 0;
}
