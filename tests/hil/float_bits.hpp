// IEEE-754 binary32 bit patterns for the firmware parity tests, which read the firmware's outputs
// as raw bits (exact, NaN payloads included) and compare them with the x86 runtime's floats.
#pragma once

#include <cstdint>
#include <cstring>

namespace imucal::test {

inline float from_bits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

inline std::uint32_t to_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// Distance in representable floats (monotone integer mapping of the IEEE order).
inline std::int64_t ulp_distance(float a, float b) {
  auto key = [](float f) {
    const std::int64_t u = to_bits(f);
    return (u & 0x80000000) ? -(u & 0x7FFFFFFF) : u;
  };
  const std::int64_t d = key(a) - key(b);
  return d < 0 ? -d : d;
}

}  // namespace imucal::test
