// imucal_slot_write: the update sequence of imucal/slots.h into the slot not in use: erase the
// pages the image covers (header page first), program the payload page by page and check its CRC
// from flash, program the header and read it back, program the commit marker and read it back.
#include "imucal/crc32.hpp"
#include "imucal/slots.h"
#include "slot_format.hpp"

namespace imucal {
namespace slot {
namespace {

using Status = imucal_slot_write_status_t;

// Reads the slot's header: valid -> true with h filled. `ok` false on a read error.
bool header_of(const imucal_slots_t& slots, int index, Header& h, bool& ok) noexcept {
  std::uint8_t bytes[kHeaderBytes];
  ok = read(*slots.flash, slots.slot_offset[index], bytes, kHeaderBytes);
  return ok && decode_header(bytes, h);
}

Status erase_span(const imucal_flash_t& flash, std::uint32_t base, std::uint32_t span) noexcept {
  for (std::uint32_t at = 0; at < span; at += flash.page_size) {
    if (flash.erase_page(flash.ctx, base + at) != 0) return IMUCAL_SLOT_WRITE_ERR_FLASH;
  }
  std::uint8_t chunk[64];
  for (std::uint32_t at = 0; at < span; at += sizeof chunk) {
    const std::uint32_t n = span - at < sizeof chunk ? span - at : sizeof chunk;
    if (!read(flash, base + at, chunk, n)) return IMUCAL_SLOT_WRITE_ERR_FLASH;
    for (std::uint32_t i = 0; i < n; ++i) {
      if (chunk[i] != flash.erased_value) return IMUCAL_SLOT_WRITE_ERR_VERIFY;
    }
  }
  return IMUCAL_SLOT_WRITE_OK;
}

// Programs `size` bytes at device offset `at` (write_size-aligned), never across a page boundary;
// a last partial unit is padded with erased_value.
Status program_bytes(const imucal_flash_t& flash, std::uint32_t at, const std::uint8_t* src,
                     std::uint32_t size) noexcept {
  const std::uint32_t w = flash.write_size;
  while (size > 0u) {
    const std::uint32_t to_page_end = flash.page_size - at % flash.page_size;
    const std::uint32_t chunk = size < to_page_end ? size : to_page_end;
    const std::uint32_t whole = chunk / w * w;
    if (whole > 0u) {
      if (flash.program(flash.ctx, at, src, whole) != 0) return IMUCAL_SLOT_WRITE_ERR_FLASH;
    } else {  // tail shorter than one unit: only at the very end
      std::uint8_t unit[kMaxWriteSize];
      for (std::uint32_t i = 0; i < w; ++i) unit[i] = i < chunk ? src[i] : flash.erased_value;
      if (flash.program(flash.ctx, at, unit, w) != 0) return IMUCAL_SLOT_WRITE_ERR_FLASH;
    }
    const std::uint32_t done = whole > 0u ? whole : chunk;
    at += done;
    src += done;
    size -= done;
  }
  return IMUCAL_SLOT_WRITE_OK;
}

// Programs one padded unit holding `n` bytes and reads them back.
Status program_unit(const imucal_flash_t& flash, std::uint32_t at, const std::uint8_t* src,
                    std::uint32_t n, std::uint32_t unit_bytes) noexcept {
  std::uint8_t unit[kMaxWriteSize];
  for (std::uint32_t i = 0; i < unit_bytes; ++i) unit[i] = i < n ? src[i] : flash.erased_value;
  if (flash.program(flash.ctx, at, unit, unit_bytes) != 0) return IMUCAL_SLOT_WRITE_ERR_FLASH;
  std::uint8_t back[kMaxWriteSize];
  if (!read(flash, at, back, n)) return IMUCAL_SLOT_WRITE_ERR_FLASH;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (back[i] != src[i]) return IMUCAL_SLOT_WRITE_ERR_VERIFY;
  }
  return IMUCAL_SLOT_WRITE_OK;
}

}  // namespace
}  // namespace slot
}  // namespace imucal

extern "C" imucal_slot_write_status_t imucal_slot_write(const imucal_slots_t* slots,
                                                        imucal_boot_source_t in_use,
                                                        const std::uint8_t* blob, size_t size,
                                                        imucal_boot_source_t* written_slot) {
  using namespace imucal::slot;
  if (slots == nullptr || slots->flash == nullptr || blob == nullptr) {
    return IMUCAL_SLOT_WRITE_ERR_NULL;
  }
  const imucal_flash_t& flash = *slots->flash;
  if (flash.read == nullptr || flash.erase_page == nullptr || flash.program == nullptr) {
    return IMUCAL_SLOT_WRITE_ERR_NULL;
  }
  if (!valid_layout(*slots)) return IMUCAL_SLOT_WRITE_ERR_LAYOUT;
  const auto in_use_value = enum_value(in_use);  // only a valid value is read as the enum below
  if (in_use_value != IMUCAL_BOOT_NONE && in_use_value != IMUCAL_BOOT_SLOT_A &&
      in_use_value != IMUCAL_BOOT_SLOT_B) {
    return IMUCAL_SLOT_WRITE_ERR_IN_USE;
  }
  const Geometry g = geometry(flash.write_size);
  if (size == 0u || size > slots->slot_size - g.payload_offset) return IMUCAL_SLOT_WRITE_ERR_SIZE;
  const std::uint32_t n = static_cast<std::uint32_t>(size);

  Header h[2];
  bool ok[2];
  const bool valid[2] = {header_of(*slots, 0, h[0], ok[0]), header_of(*slots, 1, h[1], ok[1])};
  if (!ok[0] || !ok[1]) return IMUCAL_SLOT_WRITE_ERR_FLASH;
  int target = 0;
  if (in_use == IMUCAL_BOOT_SLOT_A) {
    target = 1;
  } else if (in_use == IMUCAL_BOOT_SLOT_B) {
    target = 0;
  } else if (!valid[0]) {
    target = 0;
  } else if (!valid[1]) {
    target = 1;
  } else {
    target = h[1].sequence < h[0].sequence ? 1 : 0;
  }
  std::uint32_t newest = 0u;
  for (int i = 0; i < 2; ++i) {
    if (valid[i] && h[i].sequence > newest) newest = h[i].sequence;
  }
  if (newest >= kMaxSequence) return IMUCAL_SLOT_WRITE_ERR_SEQUENCE;

  const std::uint32_t base = slots->slot_offset[target];
  // 1. erase what the image covers, the header's page first
  Status st = erase_span(flash, base, round_up(g.payload_offset + n, flash.page_size));
  if (st != IMUCAL_SLOT_WRITE_OK) return st;
  // 2. the payload, then its CRC from flash
  st = program_bytes(flash, base + g.payload_offset, blob, n);
  if (st != IMUCAL_SLOT_WRITE_OK) return st;
  const std::uint32_t crc = imucal::crc32(blob, n);
  std::uint32_t crc_back = 0u;
  if (!crc_of_range(flash, base + g.payload_offset, n, crc_back))
    return IMUCAL_SLOT_WRITE_ERR_FLASH;
  if (crc_back != crc) return IMUCAL_SLOT_WRITE_ERR_VERIFY;
  // 3. the header
  Header header;
  header.sequence = newest + 1u;
  header.payload_size = n;
  header.payload_crc32 = crc;
  std::uint8_t bytes[kHeaderBytes];
  encode_header(header, bytes);
  st = program_unit(flash, base, bytes, kHeaderBytes, g.header_unit);
  if (st != IMUCAL_SLOT_WRITE_OK) return st;
  // 4. the commit marker
  st = program_unit(flash, base + g.marker_offset, kCommit, kCommitBytes, g.marker_unit);
  if (st != IMUCAL_SLOT_WRITE_OK) return st;
  if (written_slot != nullptr)
    *written_slot = target == 0 ? IMUCAL_BOOT_SLOT_A : IMUCAL_BOOT_SLOT_B;
  return IMUCAL_SLOT_WRITE_OK;
}
