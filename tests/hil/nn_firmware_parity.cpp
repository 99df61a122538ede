// HIL parity of the network path: the Cortex-M4F build (target/firmware/bench_nn_main.cpp,
// nn_bench.elf, the reference model linked in as models/golden/imucal_reference_model_blob.c)
// under QEMU against the x86 build of the same code on the same blob
// (models/golden/reference_model.bin, byte-identical: tests/functional/nn_golden_cli_test.cpp) and
// the same stream (target/firmware/bench_stream.h): 1000 samples from reset, NaN/inf ones
// included. The firmware's Runtime::correct runs the fast activations (its default) and the
// inline-assembly panel kernels, and fuses every a*b+c (VFMA); the x86 side runs
// correct_sample<float, FastActivations> on the blob prepared as the x86 Runtime prepares it (what an x86
// build with IMUCAL_FAST_ACTIVATIONS=1 runs), with the C++ kernels, rounding twice without -mfma.
// So: flags equal, NaN meets NaN, and |fw - x86| within 4 ulp of the value or, for a value that
// is a small difference of large terms, of the channel's full scale (5 rad/s, 20 m/s^2), like
// firmware_parity (the LSTM state carries rounding from step to step; measured 0.25). Against the x86
// Runtime's default (libm activations on x86) the requirement is the parity one:
// |fw - x86| <= 1e-5 * max(|x86|, 1e-3) (tests/hil/nn_parity_test.cpp's measure).
// Needs the firmware sub-build (BUILD/firmware/nn_bench.elf, or $IMUCAL_NN_BENCH_ELF) and
// qemu-system-arm; cmake/ImucalFirmware.cmake registers it with the other firmware tests, so
// without the ARM tools it is not registered (and says so at configure), never a silent pass.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../../target/firmware/bench_stream.h"
#include "../unit/prepared_network.hpp"
#include "../unit/test_runtime.hpp"
#include "float_bits.hpp"
#include "imucal/correction.hpp"
#include "imucal/runtime.hpp"

using namespace imucal;

namespace {

struct FwSample {
  std::uint32_t bits[6];
  std::uint32_t flags;
};

using imucal::test::from_bits;

// The firmware sub-build (cmake/ImucalFirmware.cmake) lives in BUILD/firmware. The test is
// registered only when that sub-build is (ARM tools and QEMU found, IMUCAL_FIRMWARE=ON), so a
// missing nn_bench.elf or qemu-system-arm is a failure, never a silent pass.
const std::string kFirmwareDir = std::string(IMUCAL_BUILD_DIR) + "/firmware";

std::string find_elf() {
  if (const char* e = std::getenv("IMUCAL_NN_BENCH_ELF")) return e;
  return kFirmwareDir + "/nn_bench.elf";
}

}  // namespace

TEST_CASE("network path: Cortex-M4F firmware == x86 runtime to float rounding", "[hil][nn][firmware]") {
  const std::string elf = find_elf();
  REQUIRE(std::filesystem::exists(elf));
  REQUIRE(std::system("command -v qemu-system-arm > /dev/null 2>&1") == 0);
  const std::string cmd =
      "timeout 300 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none "
      "-chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0 "
      "-icount shift=10,align=off,sleep=off -kernel '" +
      elf + "' < /dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::vector<FwSample> fw;
  std::string status, runtime_line;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) {
    std::istringstream ls(buf);
    std::string key;
    ls >> key;
    if (key == "nn_sample") {
      std::uint32_t i = 0;
      FwSample s{};
      ls >> i >> std::hex;
      for (auto& b : s.bits) ls >> b;
      ls >> std::dec >> s.flags;
      REQUIRE(ls);
      REQUIRE(i == fw.size());
      fw.push_back(s);
    } else if (key == "status") {
      status = buf;
    } else if (key == "insns_per_sample" && runtime_line.empty()) {
      runtime_line = buf;
    }
  }
  const int rc = pclose(pipe);
  INFO("firmware status line: " << status);
  REQUIRE(rc == 0);
  REQUIRE(status.rfind("status 0", 0) == 0);
  REQUIRE(fw.size() == 1000);

  std::ifstream bf(std::string(IMUCAL_SOURCE_DIR) + "/models/golden/reference_model.bin", std::ios::binary);
  REQUIRE(bf.good());
  const std::vector<std::uint8_t> blob((std::istreambuf_iterator<char>(bf)),
                                       std::istreambuf_iterator<char>());
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  REQUIRE(rt->load(blob.data(), blob.size()) == IMUCAL_OK);
  imucal::testing::PreparedFloat fast(blob);  // the runtime's preparation, fixed-capacity forms
  REQUIRE(fast.status == IMUCAL_OK);
  imucal_bench_stream st;
  imucal_bench_stream_init(&st, IMUCAL_BENCH_STREAM_SEED);
  double worst = 0, worst_default = 0;
  std::size_t exact = 0, values = 0, flagged = 0;
  for (std::size_t n = 0; n < fw.size(); ++n) {
    ImuSample in;
    imucal_bench_stream_next(&st, in.gyro, in.accel, &in.temp);
    CorrectedSample out{}, def{};
    const std::uint32_t flags = fast.step<nn::FastActivations>(in, out);
    const std::uint32_t flags_default = rt->correct(in, def);
    INFO("sample " << n);
    REQUIRE(flags == fw[n].flags);
    REQUIRE(flags_default == fw[n].flags);
    if (flags != 0) ++flagged;
    for (int k = 0; k < 6; ++k) {
      const float x = k < 3 ? out.gyro[k] : out.accel[k - 3];
      const float d = k < 3 ? def.gyro[k] : def.accel[k - 3];
      const float f = from_bits(fw[n].bits[k]);
      REQUIRE(std::isnan(x) == std::isnan(f));
      REQUIRE(std::isnan(d) == std::isnan(f));
      if (std::isnan(x)) continue;
      ++values;
      if (std::memcmp(&x, &f, sizeof x) == 0) ++exact;
      // Same policy: in ulps of the value or, for a value that is a small difference of large
      // terms (w_hat - b_g, corrected + y), of the channel's full scale (as firmware_parity).
      const double scale_ulp = std::ldexp(1.0, (k < 3 ? 3 : 5) - 23);  // ulp of 5 rad/s, 20 m/s^2
      const double diff = std::abs(static_cast<double>(f) - static_cast<double>(x));
      const double ulps = diff / std::max(std::ldexp(std::abs(static_cast<double>(x)), -23), scale_ulp);
      worst = std::max(worst, ulps);
      // Against the x86 default: the parity measure of nn_parity_test (floor 1e-3 here).
      const double rel_default = std::abs(static_cast<double>(f) - static_cast<double>(d)) /
                                 std::max(std::abs(static_cast<double>(d)), 1e-3);
      worst_default = std::max(worst_default, rel_default);
      INFO("channel " << k << " firmware " << f << " x86 fast " << x << " x86 default " << d);
      REQUIRE(ulps <= 4.0);
      REQUIRE(rel_default <= 1e-5);
    }
  }
  WARN("nn_bench.elf vs x86, reference model, 1000 samples ("
       << flagged << " flagged): same policy " << exact << " of " << values << " values bit-exact, worst "
       << worst << " ulp (of the value or full scale)"
       << "; vs the x86 default (" << (nn::kFastActivations ? "fast" : "libm") << ") worst relative "
       << worst_default << "; firmware: " << runtime_line);
}
