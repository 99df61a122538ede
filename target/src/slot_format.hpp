// The slot layout of imucal/slots.h in code: geometry (header unit, marker, payload offset for a
// program unit W), the 32-byte slot header's encoding and checks, and chunked flash reads with the
// CRC-32 of a flash range. Private to target/src (slot_boot.cpp, slot_write.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "imucal/slots.h"

namespace imucal {
namespace slot {

// The integer a C caller passed as an enum argument. C lets any int through an enum parameter; in
// C++ reading a value beyond the enumerators' bit range as the enum type is undefined (UBSan: "load
// of value 7, which is not a valid value for type 'imucal_boot_source_t'"), so read its bytes.
template <typename E>
inline std::underlying_type_t<E> enum_value(const E& e) noexcept {
  std::underlying_type_t<E> v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

inline constexpr std::uint8_t kMagic[4] = {'I', 'M', 'S', 'L'};
inline constexpr std::uint16_t kLayoutVersion = 1;
inline constexpr std::uint32_t kHeaderBytes = 32;
inline constexpr std::uint8_t kCommit[8] = {'I', 'M', 'C', 'O', 'M', 'M', 'I', 'T'};
inline constexpr std::uint32_t kCommitBytes = 8;
inline constexpr std::uint32_t kMaxWriteSize = 64;
inline constexpr std::uint32_t kMaxSequence = 0xFFFFFFFEu;  // 0xFFFFFFFF reads as erased NOR

namespace offset {
inline constexpr std::size_t kMagic = 0;
inline constexpr std::size_t kVersion = 4;
inline constexpr std::size_t kHeaderSize = 6;
inline constexpr std::size_t kSequence = 8;
inline constexpr std::size_t kPayloadSize = 12;
inline constexpr std::size_t kPayloadCrc = 16;
inline constexpr std::size_t kFlags = 20;
inline constexpr std::size_t kReserved = 24;
inline constexpr std::size_t kHeaderCrc = 28;
}  // namespace offset

constexpr std::uint32_t round_up(std::uint32_t n, std::uint32_t unit) noexcept {
  return (n + unit - 1u) / unit * unit;
}

// Byte offsets inside a slot for program unit w (valid w only).
struct Geometry {
  std::uint32_t header_unit;     // bytes programmed for the header: round_up(32, w)
  std::uint32_t marker_offset;   // = header_unit
  std::uint32_t marker_unit;     // round_up(8, w)
  std::uint32_t payload_offset;  // marker_offset + marker_unit
};

constexpr bool valid_write_size(std::uint32_t w) noexcept {
  return w >= 1u && w <= kMaxWriteSize && (w & (w - 1u)) == 0u;
}

constexpr Geometry geometry(std::uint32_t w) noexcept {
  const std::uint32_t h = round_up(kHeaderBytes, w);
  const std::uint32_t m = round_up(kCommitBytes, w);
  return Geometry{h, h, m, h + m};
}

// Every rule of imucal_slots_t / imucal_flash_t; false for a null flash or callback.
bool valid_layout(const imucal_slots_t& slots) noexcept;

struct Header {
  std::uint32_t sequence = 0;
  std::uint32_t payload_size = 0;
  std::uint32_t payload_crc32 = 0;
};

// The 32 header bytes of h.
void encode_header(const Header& h, std::uint8_t out[kHeaderBytes]) noexcept;
// True when magic, version, header size, zero flags/reserved and header CRC all hold.
bool decode_header(const std::uint8_t in[kHeaderBytes], Header& h) noexcept;

// read() in one call; false on a driver error.
bool read(const imucal_flash_t& flash, std::uint32_t offset, std::uint8_t* dst,
          std::uint32_t size) noexcept;
// CRC-32 of flash bytes [offset, offset + size), through `mapped` or 64-byte reads.
bool crc_of_range(const imucal_flash_t& flash, std::uint32_t offset, std::uint32_t size,
                  std::uint32_t& crc) noexcept;

}  // namespace slot
}  // namespace imucal
