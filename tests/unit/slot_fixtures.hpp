// Blobs and checks shared by the slot tests: the project's real blobs (models/), a blob re-bound to
// another sensor id, a blob with a payload byte flipped, and a runtime's "fingerprint" (its
// outputs and flags over a fixed input sequence) that tells which calibration is loaded.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "blob_fixtures.hpp"
#include "imucal/blob_codec.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"

namespace slotfix {

inline constexpr const char* kSensor = "xsens-mti-g-710";

// A runtime that loads every blob these tests use (networks included). The runtime whose memory
// is sized by the blob (imucal_runtime.h then defines IMUCAL_RUNTIME_INLINE_ARENA_BYTES) gets an
// arena for any blob within the capacities; the fixed-storage runtime needs none.
struct TestRuntime {
#ifdef IMUCAL_RUNTIME_INLINE_ARENA_BYTES
  alignas(imucal::kArenaAlign) unsigned char arena[imucal::kMaxArenaBytes];
  imucal::Runtime rt{arena, sizeof arena};
#else
  imucal::Runtime rt;
#endif
};
inline std::unique_ptr<TestRuntime> make_runtime() { return std::make_unique<TestRuntime>(); }

// The same for the C API: imucal_runtime_init, with an arena when the runtime takes one.
inline void init_c_runtime(imucal_runtime_t* rt) {
#ifdef IMUCAL_RUNTIME_INLINE_ARENA_BYTES
  static IMUCAL_ARENA(arena, imucal::kMaxArenaBytes);
  imucal_runtime_init_arena(rt, &arena, sizeof arena);
#else
  imucal_runtime_init(rt);
#endif
}

inline std::vector<std::uint8_t> read_model(const std::string& rel) {
  const std::string path = std::string(IMUCAL_SOURCE_DIR) + "/" + rel;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The same model with another sensor id, re-encoded.
inline std::vector<std::uint8_t> with_sensor_id(const std::vector<std::uint8_t>& blob, const char* id) {
  auto m = std::make_unique<imucal::Model>();
  if (imucal::blob_parse(blob.data(), blob.size(), *m) != IMUCAL_OK) {
    throw std::runtime_error("with_sensor_id: blob does not parse");
  }
  std::memset(m->sensor_id, 0, sizeof m->sensor_id);
  std::strncpy(m->sensor_id, id, sizeof m->sensor_id - 1);
  return fixtures::encode(*m);
}

// One payload byte flipped: the blob's own payload CRC no longer matches (transport corruption
// before the slot CRC was computed).
inline std::vector<std::uint8_t> corrupted(std::vector<std::uint8_t> blob) {
  blob[imucal::kHeaderSize + 20] ^= 0x10u;
  return blob;
}

// A classical calibration that differs from models/xsens-mti-g-710-default.bin.
inline std::vector<std::uint8_t> other_calibration() {
  return fixtures::encode(fixtures::calibration_model());
}

struct Fingerprint {
  std::vector<std::uint32_t> bits;  // float bits of every output, then every flag word
  bool operator==(const Fingerprint& o) const { return bits == o.bits; }
};

inline imucal::ImuSample probe_sample(int i) {
  const float t = static_cast<float>(i);
  return imucal::ImuSample{{0.01f * t - 0.05f, 0.2f * std::sin(t), -0.03f * t},
                           {0.3f * std::cos(t), -0.1f + 0.02f * t, 9.81f - 0.01f * t},
                           25.0f + 0.1f * t};
}

// Outputs (bit patterns) and flags of 12 samples after reset(): two calibrations that agree on all
// 72 outputs are taken as the same.
inline Fingerprint fingerprint(imucal::Runtime& rt) {
  Fingerprint f;
  rt.reset();
  for (int i = 0; i < 12; ++i) {
    imucal::CorrectedSample out{};
    const std::uint32_t flags = rt.correct(probe_sample(i), out);
    for (float v : out.gyro) {
      std::uint32_t b;
      std::memcpy(&b, &v, 4);
      f.bits.push_back(b);
    }
    for (float v : out.accel) {
      std::uint32_t b;
      std::memcpy(&b, &v, 4);
      f.bits.push_back(b);
    }
    f.bits.push_back(flags);
  }
  return f;
}

// Fingerprint of a runtime loaded straight from `blob` (or identity when blob is empty).
inline Fingerprint fingerprint_of(const std::vector<std::uint8_t>& blob) {
  auto holder = make_runtime();
  imucal::Runtime& rt = holder->rt;
  if (blob.empty()) {
    rt.load_identity();
  } else if (rt.load(blob.data(), blob.size()) != IMUCAL_OK) {
    throw std::runtime_error("fingerprint_of: blob does not load");
  }
  return fingerprint(rt);
}

}  // namespace slotfix
