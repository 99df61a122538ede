// Boot from two slots (slot_boot.hpp): per slot, header -> size -> commit marker -> payload CRC;
// then the candidates newest first: scratch copy (unless mapped) with its CRC re-checked, load,
// sensor id; the first that passes is used, else identity.
#include "slot_boot.hpp"

#include "imucal/blob_layout.hpp"
#include "imucal/capacity.hpp"
#include "imucal/crc32.hpp"
#include "slot_format.hpp"

namespace imucal {
namespace slot {
namespace {

void clear_info(imucal_slot_info_t& info) noexcept {
  info.state = IMUCAL_SLOT_EMPTY;
  info.blob_status = IMUCAL_OK;
  info.sequence = 0u;
  info.payload_size = 0u;
  info.payload_crc32 = 0u;
}

// Fills info; true when the slot is a candidate (complete, both CRCs valid).
bool scan(const imucal_slots_t& slots, int index, imucal_slot_info_t& info) noexcept {
  const imucal_flash_t& flash = *slots.flash;
  const std::uint32_t base = slots.slot_offset[index];
  const Geometry g = geometry(flash.write_size);
  std::uint8_t bytes[kHeaderBytes];
  if (!read(flash, base, bytes, kHeaderBytes)) {
    info.state = IMUCAL_SLOT_READ_ERROR;
    return false;
  }
  bool erased = true;
  for (std::uint8_t b : bytes) erased = erased && b == flash.erased_value;
  if (erased) {
    info.state = IMUCAL_SLOT_EMPTY;
    return false;
  }
  Header h;
  if (!decode_header(bytes, h)) {
    info.state = IMUCAL_SLOT_BAD_HEADER;
    return false;
  }
  info.sequence = h.sequence;
  info.payload_size = h.payload_size;
  info.payload_crc32 = h.payload_crc32;
  if (h.payload_size == 0u || h.payload_size > slots.slot_size - g.payload_offset) {
    info.state = IMUCAL_SLOT_BAD_SIZE;
    return false;
  }
  std::uint8_t marker[kCommitBytes];
  if (!read(flash, base + g.marker_offset, marker, kCommitBytes)) {
    info.state = IMUCAL_SLOT_READ_ERROR;
    return false;
  }
  for (std::uint32_t i = 0; i < kCommitBytes; ++i) {
    if (marker[i] != kCommit[i]) {
      info.state = IMUCAL_SLOT_UNCOMMITTED;
      return false;
    }
  }
  std::uint32_t crc = 0u;
  if (!crc_of_range(flash, base + g.payload_offset, h.payload_size, crc)) {
    info.state = IMUCAL_SLOT_READ_ERROR;
    return false;
  }
  if (crc != h.payload_crc32) {
    info.state = IMUCAL_SLOT_BAD_PAYLOAD;
    return false;
  }
  info.state = IMUCAL_SLOT_OLDER;  // until tried
  return true;
}

// The blob's sensor id field (bytes 8..39, NUL-padded) equals `id` exactly.
bool sensor_id_matches(const std::uint8_t* blob, const char* id) noexcept {
  const std::uint8_t* field = blob + header_offset::kSensorId;
  for (std::size_t i = 0; i < kSensorIdBytes; ++i) {
    const std::uint8_t want = static_cast<std::uint8_t>(id[i]);
    if (field[i] != want) return false;
    if (want == 0u) return true;
  }
  return false;  // id of 32 characters or more: never a valid blob id
}

// Tries one candidate: blob bytes, CRC again, load, sensor id. True when loaded and bound.
bool try_slot(const imucal_slots_t& slots, int index, const char* id, const Loader& loader,
              std::uint8_t* scratch, std::size_t scratch_size, imucal_slot_info_t& info) noexcept {
  const imucal_flash_t& flash = *slots.flash;
  const std::uint32_t at = slots.slot_offset[index] + geometry(flash.write_size).payload_offset;
  const std::uint32_t n = info.payload_size;
  const std::uint8_t* blob = nullptr;
  if (flash.mapped != nullptr) {
    blob = flash.mapped + at;
  } else {
    if (scratch == nullptr || scratch_size < n) {
      info.state = IMUCAL_SLOT_SCRATCH_SMALL;
      return false;
    }
    if (flash.read(flash.ctx, at, scratch, n) != 0) {
      info.state = IMUCAL_SLOT_READ_ERROR;
      return false;
    }
    blob = scratch;
  }
  if (crc32(blob, n) != info.payload_crc32) {  // the bytes that load sees, not just the scan's
    info.state = IMUCAL_SLOT_BAD_PAYLOAD;
    return false;
  }
  const imucal_status_t st = loader.load(loader.ctx, blob, n);
  if (st != IMUCAL_OK) {
    info.state = IMUCAL_SLOT_BLOB_REFUSED;
    info.blob_status = st;
    return false;
  }
  if (!sensor_id_matches(blob, id)) {  // the blob loaded, so its id field is well formed
    info.state = IMUCAL_SLOT_SENSOR_MISMATCH;
    return false;
  }
  info.state = IMUCAL_SLOT_IN_USE;
  return true;
}

}  // namespace

imucal_status_t boot(const imucal_slots_t* slots, const char* expected_sensor_id,
                     const Loader& loader, std::uint8_t* scratch, std::size_t scratch_size,
                     imucal_boot_result_t& result) noexcept {
  result.source = IMUCAL_BOOT_NONE;
  clear_info(result.slot[0]);
  clear_info(result.slot[1]);
  if (slots == nullptr || !valid_layout(*slots)) {
    loader.load_identity(loader.ctx);
    return IMUCAL_ERR_BAD_VALUE;
  }
  const bool candidate[2] = {scan(*slots, 0, result.slot[0]), scan(*slots, 1, result.slot[1])};
  // Newest first; on a tie (which the writer never produces) A first.
  const int first =
      candidate[1] && (!candidate[0] || result.slot[1].sequence > result.slot[0].sequence) ? 1 : 0;
  const int order[2] = {first, 1 - first};
  for (int index : order) {
    if (!candidate[index]) continue;
    if (try_slot(*slots, index, expected_sensor_id, loader, scratch, scratch_size,
                 result.slot[index])) {
      result.source = index == 0 ? IMUCAL_BOOT_SLOT_A : IMUCAL_BOOT_SLOT_B;
      return IMUCAL_OK;
    }
  }
  loader.load_identity(loader.ctx);
  return IMUCAL_OK;
}

}  // namespace slot
}  // namespace imucal
