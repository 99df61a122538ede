// firmware_parity BENCH_OUTPUT.txt
// HIL parity: re-runs the firmware's blob (the same C array, linked in here too) and the same
// input stream (target/firmware/bench_stream.h) through the x86 build of imucal::Runtime and
// compares with the corrected samples the Cortex-M4F firmware printed under QEMU
// ("sample i gx gy gz ax ay az flags", float bits in hex). Flags must be equal; NaN must meet NaN;
// values must agree to float rounding: the ARM build contracts a*b+c into vfma.f32, x86-64 (no
// -mfma) rounds twice, so a few ulp of the result, or of the channel's full scale where the
// result is a small difference of large terms.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/test_runtime.hpp"
#include "bench_stream.h"
#include "float_bits.hpp"
#include "imucal/crc32.hpp"
#include "imucal/runtime.hpp"

#ifndef IMUCAL_FIRMWARE_BLOB_SYMBOL
#error "IMUCAL_FIRMWARE_BLOB_SYMBOL must name the blob array (cmake/ImucalFirmware.cmake)"
#endif
#define IMUCAL_CAT_(a, b) a##b
#define IMUCAL_CAT(a, b) IMUCAL_CAT_(a, b)
extern "C" const unsigned char IMUCAL_FIRMWARE_BLOB_SYMBOL[];
extern "C" const unsigned int IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);

namespace {

constexpr std::int64_t kMaxUlp = 4;  // relative: ulps of the result
constexpr float kScaleUlps = 4.0f;   // absolute: ulps of the channel's full scale

struct FwSample {
  std::uint32_t index;
  std::uint32_t bits[6];
  std::uint32_t flags;
};

using imucal::test::from_bits;
using imucal::test::to_bits;
using imucal::test::ulp_distance;

imucal::testing::TestRuntime g_rt;  // ~17 KiB: static, as on the target

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: firmware_parity BENCH_OUTPUT.txt\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "firmware_parity: cannot read %s (run test firmware_qemu_bench first)\n", argv[1]);
    return 2;
  }
  std::vector<FwSample> fw;
  bool fw_loaded = false;
  std::string fw_blob_crc;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "blob") {
      std::string name, size, crc_key;
      ls >> name >> size >> crc_key >> fw_blob_crc;
    } else if (key == "load") {
      int st = -1;
      ls >> st;
      fw_loaded = st == 0;
    } else if (key == "sample") {
      FwSample s{};
      std::string hex;
      ls >> s.index;
      bool ok = static_cast<bool>(ls);
      for (int k = 0; k < 7 && ok; ++k) {
        ok = static_cast<bool>(ls >> hex) && hex.size() == 8;
        const auto v = static_cast<std::uint32_t>(std::strtoul(hex.c_str(), nullptr, 16));
        if (k < 6)
          s.bits[k] = v;
        else
          s.flags = v;
      }
      if (!ok || s.index != fw.size()) {
        std::fprintf(stderr, "firmware_parity: malformed or out-of-order line: %s\n", line.c_str());
        return 1;
      }
      fw.push_back(s);
    }
  }
  if (!fw_loaded || fw.empty()) {
    std::fprintf(stderr, "firmware_parity: %s has no successful load or no samples\n", argv[1]);
    return 1;
  }

  const unsigned char* blob = IMUCAL_FIRMWARE_BLOB_SYMBOL;
  const std::size_t blob_size = IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08" PRIx32, imucal::crc32(blob, blob_size));
  if (fw_blob_crc != crc) {
    std::fprintf(stderr,
                 "firmware_parity: the firmware ran a different blob (crc32 %s) from this "
                 "program's (%s): rebuild both (the blob C file changed?)\n",
                 fw_blob_crc.c_str(), crc);
    return 1;
  }
  const imucal_status_t st = g_rt.load(blob, blob_size);
  if (st != IMUCAL_OK) {
    std::fprintf(stderr, "firmware_parity: x86 load: %s\n", imucal_status_name(st));
    return 1;
  }
  const float full_scale[6] = {IMUCAL_BENCH_GYRO_FULL_SCALE,  IMUCAL_BENCH_GYRO_FULL_SCALE,
                               IMUCAL_BENCH_GYRO_FULL_SCALE,  IMUCAL_BENCH_ACCEL_FULL_SCALE,
                               IMUCAL_BENCH_ACCEL_FULL_SCALE, IMUCAL_BENCH_ACCEL_FULL_SCALE};
  static const char* const names[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
  imucal_bench_stream stream;
  imucal_bench_stream_init(&stream, IMUCAL_BENCH_STREAM_SEED);
  std::size_t exact = 0, nan_pairs = 0, close = 0, failures = 0, flagged = 0;
  std::int64_t max_ulp = 0;
  float max_abs = 0.0f;
  for (const FwSample& s : fw) {
    imucal::ImuSample x{};
    imucal::CorrectedSample y{};
    imucal_bench_stream_next(&stream, x.gyro, x.accel, &x.temp);
    const std::uint32_t flags = g_rt.correct(x, y);
    if (flags != 0) ++flagged;
    if (flags != s.flags) {
      std::fprintf(stderr, "sample %u: flags x86 %08" PRIx32 " firmware %08" PRIx32 "\n", s.index, flags,
                   s.flags);
      ++failures;
    }
    const float host[6] = {y.gyro[0], y.gyro[1], y.gyro[2], y.accel[0], y.accel[1], y.accel[2]};
    for (int k = 0; k < 6; ++k) {
      const float a = host[k], b = from_bits(s.bits[k]);
      if (std::isnan(a) || std::isnan(b)) {
        if (std::isnan(a) && std::isnan(b)) {
          ++nan_pairs;
          continue;
        }
      } else if (to_bits(a) == s.bits[k]) {
        ++exact;
        continue;
      } else {
        const std::int64_t du = ulp_distance(a, b);
        const float da = std::fabs(a - b);
        if (du > max_ulp) max_ulp = du;
        if (da > max_abs) max_abs = da;
        const float scale_tol =
            kScaleUlps * std::nextafter(full_scale[k], 2.0f * full_scale[k]) - kScaleUlps * full_scale[k];
        if (du <= kMaxUlp || da <= scale_tol) {
          ++close;
          continue;
        }
      }
      std::fprintf(stderr, "sample %u %s: x86 %.9g (%08" PRIx32 ") firmware %.9g (%08" PRIx32 ")\n", s.index,
                   names[k], static_cast<double>(a), to_bits(a), static_cast<double>(b), s.bits[k]);
      ++failures;
    }
  }
  const std::size_t values = 6 * fw.size();
  std::printf(
      "firmware_parity: %zu samples (%zu flagged), %zu values: %zu bit-exact, %zu NaN/NaN, "
      "%zu within tolerance (max %" PRId64 " ulp, max |diff| %.3g); %zu failures\n",
      fw.size(), flagged, values, exact, nan_pairs, close, max_ulp, static_cast<double>(max_abs), failures);
  return failures == 0 ? 0 : 1;
}
