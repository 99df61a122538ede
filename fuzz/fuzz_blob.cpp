// libFuzzer target: the blob loader, common/'s blob_parse() and the target runtime's load() (C++
// and C API), then correct() on a few samples of every loaded model.
// Each input is tried twice: as given (the loader's checks in order: size, magic, version, header
// size, CRCs, ...), and sealed: magic, header size, payload size and both CRC-32s made right, so
// the fuzzer reaches the section decoding behind the CRCs.
// Invariants (abort = finding): blob_write() of an accepted model gives back the same bytes
// (blob_codec.hpp: the exact inverse), the runtime loads nothing blob_parse() refuses, and the C
// API gives the same status as the C++ API (on blobs blob_parse() accepts).
#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz_support.hpp"
#include "imucal/blob_codec.hpp"
#include "imucal/blob_layout.hpp"
#include "imucal/byte_io.hpp"
#include "imucal/capacity.hpp"
#include "imucal/crc32.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"

namespace {

imucal::Model g_model;
imucal::StaticRuntime<imucal::kMaxArenaBytes> g_runtime;  // any blob within the capacities
imucal_runtime_t g_c_runtime;
IMUCAL_ARENA(g_c_arena, imucal::kMaxArenaBytes);
std::uint8_t g_written[imucal::kMaxBlobBytes];

void run_samples(imucal::Runtime& rt) {
  const float nan = std::nanf("");
  const imucal::ImuSample samples[] = {
      {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 9.80665f}, 25.0f},
      {{0.01f, -0.02f, 0.03f}, {0.1f, -9.8f, 0.2f}, nan},
      {{nan, 0.0f, 0.0f}, {0.0f, 0.0f, 9.8f}, 20.0f},
      {{1e30f, -1e30f, 1e30f}, {1e30f, 1e30f, -1e30f}, 1e30f},
      {{0.5f, 0.5f, 0.5f}, {3.0f, 4.0f, 5.0f}, -40.0f},
  };
  imucal::CorrectedSample out;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& s : samples) rt.correct(s, out);
    rt.reset();
  }
}

void try_blob(const std::uint8_t* data, std::size_t size) {
  const imucal_status_t st = imucal::blob_parse(data, size, g_model);
  if (st == IMUCAL_OK) {
    std::size_t written = 0;
    const imucal_status_t wst = imucal::blob_write(g_model, g_written, sizeof g_written, &written);
    if (wst != IMUCAL_OK) fuzz::broken("blob_write refuses a model blob_parse accepted");
    if (written != size || std::memcmp(g_written, data, size) != 0)
      fuzz::broken("blob_write(blob_parse(b)) != b");
  }
  const imucal_status_t lst = g_runtime.load(data, size);
  if (lst == IMUCAL_OK && st != IMUCAL_OK) fuzz::broken("the runtime loads a blob blob_parse refuses");
  if (st != IMUCAL_OK) return;
  imucal_runtime_init_arena(&g_c_runtime, &g_c_arena, sizeof g_c_arena);
  if (imucal_load(&g_c_runtime, data, size) != lst) fuzz::broken("C and C++ load disagree");
  if (lst != IMUCAL_OK) return;
  run_samples(g_runtime);
  const float gi[3] = {0.1f, 0.2f, 0.3f}, ai[3] = {0.0f, 0.0f, 9.8f};
  float go[3], ao[3];
  imucal_correct(&g_c_runtime, gi, ai, 25.0f, go, ao);
  imucal_reset(&g_c_runtime);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try_blob(data, size);
  try_blob(nullptr, size);  // a null pointer is refused, never read
  if (size < imucal::kHeaderSize || size > imucal::kMaxBlobBytes) return 0;
  std::vector<std::uint8_t> b(data, data + size);
  using namespace imucal;
  std::memcpy(b.data() + header_offset::kMagic, kMagic, 4);
  write_u16_le(b.data() + header_offset::kHeaderSize, static_cast<std::uint16_t>(kHeaderSize));
  const auto payload = static_cast<std::uint32_t>(size - kHeaderSize);
  write_u32_le(b.data() + header_offset::kPayloadSize, payload);
  write_u32_le(b.data() + header_offset::kPayloadCrc, crc32(b.data() + kHeaderSize, payload));
  write_u32_le(b.data() + header_offset::kHeaderCrc, crc32(b.data(), header_offset::kHeaderCrc));
  try_blob(b.data(), b.size());
  return 0;
}
