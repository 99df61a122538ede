// example_parity EXAMPLE_OUTPUT.txt
// The C example firmware (examples/firmware-c) under QEMU against the x86 build of the runtime:
// every "bits i <7 inputs> <6 outputs> <flags>" line the firmware printed (float bits in hex) is
// run again here through imucal_correct() with the same blob (the example's imucal_example_blob.c,
// linked in), and must give the same flags and the same values to float rounding: the ARM build
// contracts a*b+c into vfma.f32, x86-64 (no -mfma) rounds twice, hence a few ulp of the result or
// of the channel's full scale (a small difference of large terms). NaN must meet NaN. A firmware
// built with a mismatched ABI reads garbage inputs or faults; either fails here.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "float_bits.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal_example_blob.h"

namespace {

constexpr std::int64_t kMaxUlp = 4;  // relative: ulps of the result
constexpr float kScaleUlps = 4.0f;   // absolute: ulps of the channel's largest input
imucal_runtime_t g_rt;               // as on the target: static storage

using imucal::test::from_bits;
using imucal::test::ulp_distance;

bool close(float fw, float x86, float scale) {
  if (std::isnan(fw) || std::isnan(x86)) return std::isnan(fw) && std::isnan(x86);
  if (ulp_distance(fw, x86) <= kMaxUlp) return true;
  return std::fabs(fw - x86) <= kScaleUlps * std::ldexp(1.0f, std::ilogb(scale) - 23);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: example_parity EXAMPLE_OUTPUT.txt\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "example_parity: cannot read %s\n", argv[1]);
    return 2;
  }
  imucal_runtime_init(&g_rt);
  const imucal_status_t st = imucal_load(&g_rt, imucal_example_blob, imucal_example_blob_size);
  if (st != IMUCAL_OK) {
    std::fprintf(stderr, "example_parity: x86 load: %s\n", imucal_status_name(st));
    return 1;
  }
  int samples = 0, failures = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key != "bits") continue;
    unsigned index = 0;
    ls >> index;
    std::uint32_t v[14];
    bool ok = static_cast<bool>(ls);
    for (int k = 0; k < 14 && ok; ++k) {
      std::string hex;
      ok = static_cast<bool>(ls >> hex) && hex.size() == 8;
      v[k] = static_cast<std::uint32_t>(std::strtoul(hex.c_str(), nullptr, 16));
    }
    if (!ok || index != static_cast<unsigned>(samples)) {
      std::fprintf(stderr, "example_parity: malformed or out-of-order line: %s\n", line.c_str());
      return 1;
    }
    float gin[3], ain[3], gout[3], aout[3];
    for (int k = 0; k < 3; ++k) {
      gin[k] = from_bits(v[k]);
      ain[k] = from_bits(v[3 + k]);
    }
    const std::uint32_t flags = imucal_correct(&g_rt, gin, ain, from_bits(v[6]), gout, aout);
    if (flags != v[13]) {
      std::fprintf(stderr, "sample %u: flags firmware 0x%x, x86 0x%x\n", index, v[13], flags);
      ++failures;
    }
    static const char* const names[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
    for (int k = 0; k < 6; ++k) {
      const float fw = from_bits(v[7 + k]);
      const float x86 = k < 3 ? gout[k] : aout[k - 3];
      const float* input = k < 3 ? gin : ain;
      float scale = 0.0f;
      for (int j = 0; j < 3; ++j)
        if (std::isfinite(input[j])) scale = std::fmax(scale, std::fabs(input[j]));
      if (!close(fw, x86, scale > 0.0f ? scale : 1.0f)) {
        std::fprintf(stderr, "sample %u %s: firmware %.9g, x86 %.9g (%lld ulp)\n", index, names[k],
                     static_cast<double>(fw), static_cast<double>(x86),
                     static_cast<long long>(ulp_distance(fw, x86)));
        ++failures;
      }
    }
    ++samples;
  }
  if (samples == 0) {
    std::fprintf(stderr, "example_parity: no 'bits' lines in %s\n", argv[1]);
    return 1;
  }
  std::printf("example_parity: %d samples, %d mismatches against the x86 runtime\n", samples, failures);
  return failures == 0 ? 0 : 1;
}
