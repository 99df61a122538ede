// Little-endian field-by-field reading and writing of blob bytes (DESIGN note 8: never cast a
// packed struct). Works the same on big- and little-endian hosts. Floats are IEEE-754 binary32.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace imucal {

inline std::uint16_t read_u16_le(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t read_u32_le(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline float read_f32_le(const std::uint8_t* p) noexcept {
  const std::uint32_t bits = read_u32_le(p);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
inline void write_u16_le(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void write_u32_le(std::uint8_t* p, std::uint32_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  p[2] = static_cast<std::uint8_t>(v >> 16);
  p[3] = static_cast<std::uint8_t>(v >> 24);
}
inline void write_f32_le(std::uint8_t* p, float v) noexcept {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  write_u32_le(p, bits);
}

// Sequential little-endian reader over a bounded buffer. Once a read would run past the end it
// stops reading, returns zeros and remembers the overrun, so a parser checks ok() once at the end.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}
  std::uint32_t u32() noexcept {
    if (!take(4)) return 0;
    return read_u32_le(data_ + pos_ - 4);
  }
  float f32() noexcept {
    if (!take(4)) return 0.0f;
    return read_f32_le(data_ + pos_ - 4);
  }
  bool ok() const noexcept { return !overrun_; }
  std::size_t remaining() const noexcept { return overrun_ ? 0 : size_ - pos_; }

 private:
  bool take(std::size_t n) noexcept {
    if (overrun_ || size_ - pos_ < n) {
      overrun_ = true;
      return false;
    }
    pos_ += n;
    return true;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool overrun_ = false;
};

}  // namespace imucal
