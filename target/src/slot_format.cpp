// Slot header encoding and checks, layout validation, chunked flash reads (slot_format.hpp).
#include "slot_format.hpp"

#include "imucal/byte_io.hpp"
#include "imucal/crc32.hpp"

namespace imucal {
namespace slot {

bool valid_layout(const imucal_slots_t& slots) noexcept {
  const imucal_flash_t* f = slots.flash;
  if (f == nullptr || f->read == nullptr || f->erase_page == nullptr || f->program == nullptr) {
    return false;
  }
  if (f->page_size == 0u || !valid_write_size(f->write_size) ||
      f->page_size % f->write_size != 0u) {
    return false;
  }
  const std::uint64_t size = slots.slot_size;
  if (size == 0u || size % f->page_size != 0u || size <= geometry(f->write_size).payload_offset) {
    return false;
  }
  const std::uint64_t a = slots.slot_offset[0];
  const std::uint64_t b = slots.slot_offset[1];
  if (a % f->page_size != 0u || b % f->page_size != 0u) return false;
  if (a + size > 0xFFFFFFFFull || b + size > 0xFFFFFFFFull) return false;
  return a + size <= b || b + size <= a;
}

void encode_header(const Header& h, std::uint8_t out[kHeaderBytes]) noexcept {
  for (std::size_t i = 0; i < 4; ++i) out[offset::kMagic + i] = kMagic[i];
  write_u16_le(out + offset::kVersion, kLayoutVersion);
  write_u16_le(out + offset::kHeaderSize, static_cast<std::uint16_t>(kHeaderBytes));
  write_u32_le(out + offset::kSequence, h.sequence);
  write_u32_le(out + offset::kPayloadSize, h.payload_size);
  write_u32_le(out + offset::kPayloadCrc, h.payload_crc32);
  write_u32_le(out + offset::kFlags, 0u);
  write_u32_le(out + offset::kReserved, 0u);
  write_u32_le(out + offset::kHeaderCrc, crc32(out, offset::kHeaderCrc));
}

bool decode_header(const std::uint8_t in[kHeaderBytes], Header& h) noexcept {
  for (std::size_t i = 0; i < 4; ++i) {
    if (in[offset::kMagic + i] != kMagic[i]) return false;
  }
  if (read_u16_le(in + offset::kVersion) != kLayoutVersion) return false;
  if (read_u16_le(in + offset::kHeaderSize) != kHeaderBytes) return false;
  if (read_u32_le(in + offset::kHeaderCrc) != crc32(in, offset::kHeaderCrc)) return false;
  if (read_u32_le(in + offset::kFlags) != 0u || read_u32_le(in + offset::kReserved) != 0u) {
    return false;
  }
  h.sequence = read_u32_le(in + offset::kSequence);
  h.payload_size = read_u32_le(in + offset::kPayloadSize);
  h.payload_crc32 = read_u32_le(in + offset::kPayloadCrc);
  return true;
}

bool read(const imucal_flash_t& flash, std::uint32_t offset, std::uint8_t* dst,
          std::uint32_t size) noexcept {
  if (flash.mapped != nullptr) {
    for (std::uint32_t i = 0; i < size; ++i) dst[i] = flash.mapped[offset + i];
    return true;
  }
  return flash.read(flash.ctx, offset, dst, size) == 0;
}

bool crc_of_range(const imucal_flash_t& flash, std::uint32_t offset, std::uint32_t size,
                  std::uint32_t& crc) noexcept {
  if (flash.mapped != nullptr) {
    crc = crc32(flash.mapped + offset, size);
    return true;
  }
  std::uint8_t chunk[64];
  std::uint32_t c = 0u;
  for (std::uint32_t done = 0; done < size;) {
    const std::uint32_t n = size - done < sizeof chunk ? size - done : sizeof chunk;
    if (flash.read(flash.ctx, offset + done, chunk, n) != 0) return false;
    c = crc32_update(c, chunk, n);
    done += n;
  }
  crc = c;
  return true;
}

}  // namespace slot
}  // namespace imucal
