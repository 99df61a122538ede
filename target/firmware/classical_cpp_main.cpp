// The smallest C++ firmware around a classical-only runtime (IMUCAL_RUNTIME_NN=0): it loads the
// blob linked in as a C array into a StaticRuntime, binds it to the blob's own sensor id, reads
// the getters a boot check uses and corrects one sample. Its link map (classical_cpp.map) gives
// budgets.txt's classical_text: the runtime code such a firmware carries (Runtime::load, bind,
// correct and the getters; no C API, no status texts). Under QEMU it prints "status 0" and exits 0
// when all of it worked (firmware_budgets runs it).
#include <cstdint>

#include "fw_support.h"
#include "imucal/runtime.hpp"

extern "C" const unsigned char IMUCAL_FIRMWARE_BLOB_SYMBOL[];
#define IMUCAL_CAT_(a, b) a##b
#define IMUCAL_CAT(a, b) IMUCAL_CAT_(a, b)
extern "C" const unsigned int IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);

namespace {
imucal::StaticRuntime<256> g_runtime;  // >= required_bytes of a classical blob with temperature
volatile float g_sink;
}  // namespace

int main() {
  imucal::Runtime& rt = g_runtime;
  if (rt.load(IMUCAL_FIRMWARE_BLOB_SYMBOL, IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size)) !=
      IMUCAL_OK) {
    fw_exit(1);
  }
  if (rt.bind(rt.sensor_id()) != IMUCAL_OK || rt.has_network() || rt.blob_crc() == 0 ||
      !(rt.sample_rate_hz() > 0.0f)) {
    fw_exit(2);
  }
  const imucal::ImuSample in{{0.01f, -0.02f, 0.03f}, {0.1f, -0.2f, 9.81f}, 25.0f};
  imucal::CorrectedSample out{};
  const std::uint32_t flags = rt.correct(in, out);
  g_sink = out.gyro[0] + out.accel[2] + static_cast<float>(rt.arena_used_bytes());
  if (flags != IMUCAL_SAMPLE_OK) fw_exit(3);
  fw_write0("classical_cpp\nstatus 0\n");  // what tests/hil/check_budgets.cmake's run() expects
  fw_exit(0);
}
