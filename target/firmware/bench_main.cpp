// imucal benchmark firmware for QEMU mps2-an386 (Cortex-M4F): loads the model blob linked in as a
// C array, corrects a deterministic sample stream (bench_stream.h) with imucal::Runtime and prints,
// through semihosting, one "key values..." line per figure:
//   runtime_size, load status, stack use of load() and of the correct() loop, the stack
//   high-water mark, instructions per sample from SysTick (exact under -icount shift=10), the C API
//   cross-check, and the corrected samples as float bits (parsed by
//   tests/hil/firmware_parity.cpp). Exit status 0 when the blob loads and the C API agrees.
#include <cstdint>
#include <cstring>
#include <new>

#include "bench_markers.h"
#include "bench_stream.h"
#include "c_api_check.h"
#include "fw_support.h"
#include "imucal/crc32.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"

#ifndef IMUCAL_FIRMWARE_BLOB_SYMBOL
#error "IMUCAL_FIRMWARE_BLOB_SYMBOL: the blob array's name (target/firmware/CMakeLists.txt)"
#endif
#define IMUCAL_CAT_(a, b) a##b
#define IMUCAL_CAT(a, b) IMUCAL_CAT_(a, b)
#define IMUCAL_STR_(a) #a
#define IMUCAL_STR(a) IMUCAL_STR_(a)

extern "C" const unsigned char IMUCAL_FIRMWARE_BLOB_SYMBOL[];
extern "C" const unsigned int IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);

namespace {

constexpr std::uint32_t kCalibRegions = 4;    // empty begin/end pairs: the marker overhead
constexpr std::uint32_t kSamples = 1000;      // measured correct() calls
constexpr std::uint32_t kPrinted = kSamples;  // samples printed for the parity test
constexpr std::uint32_t kCApi = 64;           // samples cross-checked through the C API

// SysTick runs at the 25 MHz CPU clock (40 ns); -icount shift=10 makes one instruction 1024 ns.
std::uint32_t ticks_to_insns(std::uint32_t ticks) { return (ticks * 40u + 512u) / 1024u; }

std::uint32_t region_insns() {
  return ticks_to_insns((imucal_bench_t0 - imucal_bench_t1) & 0x00FFFFFFu);
}

std::uint32_t float_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

struct Printed {
  float gyro[3];
  float accel[3];
  std::uint32_t flags;
};

alignas(imucal::Runtime) unsigned char g_runtime_storage[sizeof(imucal::Runtime)];  // .bss
// The runtime's arena: a classical blob needs at most its temperature terms (arena_required).
constexpr std::size_t kArenaBytes = 512;
alignas(imucal::kArenaAlign) unsigned char g_arena[kArenaBytes];
std::uint32_t g_insns[kSamples];
Printed g_printed[kPrinted];
float g_c_gyro[3 * kCApi];
float g_c_accel[3 * kCApi];
std::uint32_t g_c_flags[kCApi];

}  // namespace

int main() {
  fw_line l;
  fw_line_reset(&l);
  fw_write0("imucal-bench 1 mps2-an386 cortex-m4f\n");
  const unsigned char* blob = IMUCAL_FIRMWARE_BLOB_SYMBOL;
  const std::size_t blob_size = IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);
  fw_line_str(&l, "blob " IMUCAL_STR(IMUCAL_FIRMWARE_BLOB_SYMBOL) " ");
  fw_line_u32(&l, static_cast<std::uint32_t>(blob_size));
  fw_line_str(&l, " crc32 ");
  fw_line_hex(&l, imucal::crc32(blob, blob_size));  // parity test: same blob on both sides
  fw_line_end(&l);
  fw_print_kv("runtime_size", static_cast<std::uint32_t>(sizeof(imucal::Runtime)));
  fw_print_kv("c_runtime_storage", static_cast<std::uint32_t>(sizeof(imucal_runtime_t)));

  std::size_t required = 0;
  const imucal_status_t req_status = imucal::Runtime::required_bytes(blob, blob_size, &required);
  fw_print_kv("arena_required", static_cast<std::uint32_t>(required));
  auto* rt = ::new (static_cast<void*>(g_runtime_storage)) imucal::Runtime(g_arena, kArenaBytes);
  const std::uint32_t sp = fw_stack_pointer();

  fw_stack_paint();
  const imucal_status_t status = rt->load(blob, blob_size);
  const std::uint32_t stack_load = sp - fw_stack_lowest_used();
  fw_line_str(&l, "load ");
  fw_line_u32(&l, static_cast<std::uint32_t>(status));
  fw_line_str(&l, " ");
  fw_line_str(&l, imucal_status_name(status));
  fw_line_end(&l);
  fw_print_kv("stack_load", stack_load);
  // RAM of the runtime: the object and the part of its arena the blob uses.
  fw_print_kv("arena_used", static_cast<std::uint32_t>(rt->arena_used_bytes()));
  fw_print_kv("runtime_ram",
              static_cast<std::uint32_t>(sizeof(imucal::Runtime) + rt->arena_used_bytes()));
  if (status != IMUCAL_OK || req_status != IMUCAL_OK || required != rt->arena_used_bytes()) {
    fw_write0("status 1\n");
    return 1;
  }

  fw_systick_start();
  std::uint32_t calib_min = 0xFFFFFFFFu, calib_max = 0;
  for (std::uint32_t i = 0; i < kCalibRegions; ++i) {
    imucal_bench_begin();
    imucal_bench_end();
    const std::uint32_t n = region_insns();
    calib_min = n < calib_min ? n : calib_min;
    calib_max = n > calib_max ? n : calib_max;
  }

  imucal_bench_stream stream;
  imucal_bench_stream_init(&stream, IMUCAL_BENCH_STREAM_SEED);
  fw_stack_paint();
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    imucal::ImuSample in;
    imucal::CorrectedSample out;
    imucal_bench_stream_next(&stream, in.gyro, in.accel, &in.temp);
    imucal_bench_begin();
    const std::uint32_t flags = rt->correct(in, out);
    imucal_bench_end();
    const std::uint32_t n = region_insns();
    g_insns[i] = n > calib_min ? n - calib_min : 0u;
    if (i < kPrinted) {
      Printed& p = g_printed[i];
      for (int k = 0; k < 3; ++k) {
        p.gyro[k] = out.gyro[k];
        p.accel[k] = out.accel[k];
      }
      p.flags = flags;
    }
  }
  const std::uint32_t stack_correct = sp - fw_stack_lowest_used();

  fw_sort_u32(g_insns, kSamples);
  fw_line_str(&l, "calib_insns min ");
  fw_line_u32(&l, calib_min);
  fw_line_str(&l, " max ");
  fw_line_u32(&l, calib_max);
  fw_line_end(&l);
  fw_line_str(&l, "insns_per_sample min ");
  fw_line_u32(&l, g_insns[0]);
  fw_line_str(&l, " median ");
  fw_line_u32(&l, g_insns[kSamples / 2]);
  fw_line_str(&l, " max ");
  fw_line_u32(&l, g_insns[kSamples - 1]);
  fw_line_str(&l, " samples ");
  fw_line_u32(&l, kSamples);
  fw_line_str(&l, " source systick");
  fw_line_end(&l);
  fw_print_kv("stack_correct", stack_correct);

  // The same first samples through the C API, from C (c_api_check.c): must agree bit for bit.
  int c_status = imucal_fw_c_api_run(blob, blob_size, kCApi, g_c_gyro, g_c_accel, g_c_flags);
  std::uint32_t c_mismatch = 0;
  for (std::uint32_t i = 0; c_status == 0 && i < kCApi; ++i) {
    bool same = g_c_flags[i] == g_printed[i].flags;
    for (int k = 0; k < 3; ++k) {
      same = same && float_bits(g_c_gyro[3 * i + k]) == float_bits(g_printed[i].gyro[k]) &&
             float_bits(g_c_accel[3 * i + k]) == float_bits(g_printed[i].accel[k]);
    }
    if (!same) ++c_mismatch;
  }
  fw_line_str(&l, "c_api ");
  fw_line_str(&l, c_status == 0 && c_mismatch == 0 ? "ok" : "mismatch");
  fw_line_str(&l, " load ");
  fw_line_i32(&l, c_status);
  fw_line_str(&l, " mismatched ");
  fw_line_u32(&l, c_mismatch);
  fw_line_str(&l, " of ");
  fw_line_u32(&l, kCApi);
  fw_line_end(&l);

  // The boot-check getters and bind through the C API against the C++ API's.
  imucal_fw_c_api_meta meta{};
  const int meta_status = imucal_fw_c_api_meta_run(blob, blob_size, &meta);
  const bool meta_ok =
      meta_status == 0 && std::strcmp(meta.sensor_id, rt->sensor_id()) == 0 &&
      float_bits(meta.sample_rate_hz) == float_bits(rt->sample_rate_hz()) &&
      meta.gyro_units == static_cast<std::uint32_t>(rt->gyro_units()) &&
      meta.accel_units == static_cast<std::uint32_t>(rt->accel_units()) &&
      (meta.has_network != 0) == rt->has_network() && meta.format_version == rt->format_version() &&
      meta.blob_crc == rt->blob_crc() && meta.blob_crc == imucal::crc32(blob, blob_size) &&
      meta.required_bytes == required && meta.arena_used_bytes == rt->arena_used_bytes() &&
      meta.bind_ok == IMUCAL_OK && meta.bind_other == IMUCAL_ERR_SENSOR_MISMATCH &&
      meta.flags_unbound == IMUCAL_SAMPLE_NOT_LOADED &&
      meta.bind_unloaded == IMUCAL_ERR_NOT_LOADED && meta.reload == IMUCAL_OK;
  fw_line_str(&l, "c_api_meta ");
  fw_line_str(&l, meta_ok ? "ok" : "mismatch");
  fw_line_str(&l, " sensor_id ");
  fw_line_str(&l, meta.sensor_id);
  fw_line_str(&l, " units ");
  fw_line_u32(&l, meta.units);
  fw_line_str(&l, " network ");
  fw_line_i32(&l, meta.has_network);
  fw_line_str(&l, " version ");
  fw_line_u32(&l, meta.format_version);
  fw_line_str(&l, " crc32 ");
  fw_line_hex(&l, meta.blob_crc);
  fw_line_str(&l, " bind ");
  fw_line_i32(&l, meta.bind_ok);
  fw_line_str(&l, " ");
  fw_line_i32(&l, meta.bind_other);
  fw_line_str(&l, " storage ");
  fw_line_u32(&l, static_cast<std::uint32_t>(meta.storage_bytes));
  fw_line_end(&l);

  for (std::uint32_t i = 0; i < kPrinted; ++i) {
    const Printed& p = g_printed[i];
    fw_line_str(&l, "sample ");
    fw_line_u32(&l, i);
    for (int k = 0; k < 3; ++k) {
      fw_line_str(&l, " ");
      fw_line_hex(&l, float_bits(p.gyro[k]));
    }
    for (int k = 0; k < 3; ++k) {
      fw_line_str(&l, " ");
      fw_line_hex(&l, float_bits(p.accel[k]));
    }
    fw_line_str(&l, " ");
    fw_line_hex(&l, p.flags);
    fw_line_end(&l);
  }

  // Last: everything above (load, the loop, the C API, printing) has run on this stack.
  fw_line_str(&l, "stack_high_water ");
  fw_line_u32(&l, fw_stack_top() - fw_stack_lowest_used());
  fw_line_str(&l, " of ");
  fw_line_u32(&l, fw_stack_size());
  fw_line_end(&l);
  const int rc = c_status == 0 && c_mismatch == 0 && meta_ok ? 0 : 2;
  fw_line_str(&l, "status ");
  fw_line_i32(&l, rc);
  fw_line_end(&l);
  return rc;
}
