/* Deterministic IMU input stream for the benchmark firmware and its x86 parity test.
 *
 * Freestanding C (C99 and C++ alike): no libc, integer state only, so the ARM firmware and the
 * host program produce bit-identical float inputs. Each channel is an integer random walk
 * (reflected at full scale) plus white noise, driven by xorshift32 (Marsaglia 2003: x ^= x<<13,
 * x>>17, x<<5): gyro  in [-5, 5] rad/s,  accel in [-20, 20] m/s^2 (z starts at +g),  temp 25 +- 2
 * deg C. A walk value v in [-2^23, 2^23] maps to v * (full_scale / 2^23): one exact int->float
 * conversion and one rounded multiply, so no contraction (FMA) can change a bit.
 * Every 50 samples, sample 17 has gyro x = NaN and sample 33 accel y = +inf (the flagged paths).
 *
 *   imucal_bench_stream s;
 *   imucal_bench_stream_init(&s, IMUCAL_BENCH_STREAM_SEED);
 *   imucal_bench_stream_next(&s, gyro, accel, &temp);   // sample 0, 1, 2, ...
 */
#ifndef IMUCAL_BENCH_STREAM_H
#define IMUCAL_BENCH_STREAM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define IMUCAL_BENCH_STREAM_SEED 0x1D2C3B4Au
#define IMUCAL_BENCH_GYRO_FULL_SCALE 5.0f   /* rad/s */
#define IMUCAL_BENCH_ACCEL_FULL_SCALE 20.0f /* m/s^2 */
#define IMUCAL_BENCH_WALK_MAX 8388608       /* 2^23 */

typedef struct imucal_bench_stream {
  uint32_t x;      /* xorshift32 state, never 0 */
  uint32_t index;  /* samples produced so far */
  int32_t walk[7]; /* gx gy gz ax ay az temp, in units of full_scale / 2^23 */
} imucal_bench_stream;

static inline uint32_t imucal_bench_xorshift32(uint32_t* x) {
  uint32_t v = *x;
  v ^= v << 13;
  v ^= v >> 17;
  v ^= v << 5;
  *x = v;
  return v;
}

static inline void imucal_bench_stream_init(imucal_bench_stream* s, uint32_t seed) {
  int i;
  s->x = seed != 0u ? seed : 0x9E3779B9u;
  s->index = 0u;
  for (i = 0; i < 7; ++i) s->walk[i] = 0;
  s->walk[5] = 4113038; /* +9.80665 m/s^2 = 9.80665 / 20 * 2^23 (rounded) */
}

/* One step of channel c: walk by up to +-step, reflect at +-2^23, add noise up to +-noise. */
static inline int32_t imucal_bench_channel(imucal_bench_stream* s, int c, int32_t step,
                                           int32_t noise) {
  const int32_t max = IMUCAL_BENCH_WALK_MAX;
  const uint32_t r = imucal_bench_xorshift32(&s->x);
  int32_t w = s->walk[c] + (int32_t)(r % (uint32_t)(2 * step + 1)) - step;
  int32_t v;
  if (w > max) w = 2 * max - w;
  if (w < -max) w = -2 * max - w;
  s->walk[c] = w;
  v = w + (int32_t)((r >> 16) % (uint32_t)(2 * noise + 1)) - noise;
  if (v > max) v = max;
  if (v < -max) v = -max;
  return v;
}

static inline float imucal_bench_special(int positive_inf) {
  union {
    uint32_t u;
    float f;
  } bits;
  bits.u = positive_inf ? 0x7F800000u : 0x7FC00000u;
  return bits.f;
}

static inline void imucal_bench_stream_next(imucal_bench_stream* s, float gyro[3], float accel[3],
                                            float* temp_c) {
  const float gyro_lsb = IMUCAL_BENCH_GYRO_FULL_SCALE / (float)IMUCAL_BENCH_WALK_MAX;
  const float accel_lsb = IMUCAL_BENCH_ACCEL_FULL_SCALE / (float)IMUCAL_BENCH_WALK_MAX;
  int i;
  for (i = 0; i < 3; ++i) {
    gyro[i] = (float)imucal_bench_channel(s, i, 200000, 20000) * gyro_lsb;
  }
  for (i = 0; i < 3; ++i) {
    accel[i] = (float)imucal_bench_channel(s, 3 + i, 150000, 30000) * accel_lsb;
  }
  /* temperature: 25 deg C +- 2 deg C; the product (walk * 2^-22) is exact, so a fused and an
     unfused multiply-add round identically */
  *temp_c = 25.0f + (float)imucal_bench_channel(s, 6, 20000, 2000) * (1.0f / 4194304.0f);
  if (s->index % 50u == 17u) gyro[0] = imucal_bench_special(0);
  if (s->index % 50u == 33u) accel[1] = imucal_bench_special(1);
  ++s->index;
}

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_BENCH_STREAM_H */
