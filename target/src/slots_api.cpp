// The public entry points of imucal/slots.h and slots.hpp: the boot rule (slot_boot.cpp) bound to
// the C runtime (imucal_load / imucal_load_identity) or to imucal::Runtime, and the names.
#include "imucal/slots.hpp"

#include "imucal/imucal_runtime.h"
#include "imucal/slots.h"
#include "slot_boot.hpp"
#include "slot_format.hpp"

namespace {

imucal_status_t c_load(void* ctx, const std::uint8_t* blob, std::size_t size) noexcept {
  return imucal_load(static_cast<imucal_runtime_t*>(ctx), blob, size);
}
void c_identity(void* ctx) noexcept {
  (void)imucal_load_identity(static_cast<imucal_runtime_t*>(ctx));
}
imucal_status_t cpp_load(void* ctx, const std::uint8_t* blob, std::size_t size) noexcept {
  return static_cast<imucal::Runtime*>(ctx)->load(blob, size);
}
void cpp_identity(void* ctx) noexcept { static_cast<imucal::Runtime*>(ctx)->load_identity(); }

void result_none(imucal_boot_result_t& result) noexcept {
  result.source = IMUCAL_BOOT_NONE;
  for (imucal_slot_info_t& s : result.slot) {
    s.state = IMUCAL_SLOT_EMPTY;
    s.blob_status = IMUCAL_OK;
    s.sequence = 0u;
    s.payload_size = 0u;
    s.payload_crc32 = 0u;
  }
}

}  // namespace

namespace imucal {

imucal_status_t boot_from_slots(const imucal_slots_t& slots, const char* expected_sensor_id,
                                Runtime& rt, std::uint8_t* scratch, std::size_t scratch_size,
                                imucal_boot_result_t& result) noexcept {
  if (expected_sensor_id == nullptr) {
    rt.load_identity();
    result_none(result);
    return IMUCAL_ERR_NULL;
  }
  const slot::Loader loader{&rt, cpp_load, cpp_identity};
  return slot::boot(&slots, expected_sensor_id, loader, scratch, scratch_size, result);
}

}  // namespace imucal

extern "C" {

imucal_status_t imucal_slots_boot(const imucal_slots_t* slots, const char* expected_sensor_id,
                                  imucal_runtime_t* rt, uint8_t* scratch, size_t scratch_size,
                                  imucal_boot_result_t* result) {
  if (rt == nullptr) return IMUCAL_ERR_NULL;
  if (expected_sensor_id == nullptr || result == nullptr) {
    (void)imucal_load_identity(rt);
    if (result != nullptr) result_none(*result);
    return IMUCAL_ERR_NULL;
  }
  const imucal::slot::Loader loader{rt, c_load, c_identity};
  return imucal::slot::boot(slots, expected_sensor_id, loader, scratch, scratch_size, *result);
}

uint32_t imucal_slot_payload_offset(uint32_t write_size) {
  return imucal::slot::valid_write_size(write_size)
             ? imucal::slot::geometry(write_size).payload_offset
             : 0u;
}

// The names switch on the argument's integer (slot_format.hpp enum_value): a C caller may pass any
// int.
const char* imucal_boot_source_name(imucal_boot_source_t source) {
  switch (imucal::slot::enum_value(source)) {
    case IMUCAL_BOOT_NONE: return "none (identity, uncalibrated)";
    case IMUCAL_BOOT_SLOT_A: return "slot A";
    case IMUCAL_BOOT_SLOT_B: return "slot B";
  }
  return "unknown boot source";
}

const char* imucal_slot_state_name(imucal_slot_state_t state) {
  switch (imucal::slot::enum_value(state)) {
    case IMUCAL_SLOT_EMPTY: return "empty (erased)";
    case IMUCAL_SLOT_BAD_HEADER: return "bad header (torn or foreign)";
    case IMUCAL_SLOT_BAD_SIZE: return "payload size beyond the slot";
    case IMUCAL_SLOT_UNCOMMITTED: return "uncommitted (update interrupted)";
    case IMUCAL_SLOT_BAD_PAYLOAD: return "payload CRC mismatch";
    case IMUCAL_SLOT_READ_ERROR: return "flash read error";
    case IMUCAL_SLOT_SCRATCH_SMALL: return "blob larger than the scratch buffer";
    case IMUCAL_SLOT_BLOB_REFUSED: return "blob refused by the loader";
    case IMUCAL_SLOT_SENSOR_MISMATCH: return "blob for another sensor";
    case IMUCAL_SLOT_OLDER: return "valid, older (not loaded)";
    case IMUCAL_SLOT_IN_USE: return "in use";
  }
  return "unknown slot state";
}

const char* imucal_slot_write_status_name(imucal_slot_write_status_t status) {
  switch (imucal::slot::enum_value(status)) {
    case IMUCAL_SLOT_WRITE_OK: return "ok";
    case IMUCAL_SLOT_WRITE_ERR_NULL: return "null argument";
    case IMUCAL_SLOT_WRITE_ERR_LAYOUT: return "invalid slot or flash geometry";
    case IMUCAL_SLOT_WRITE_ERR_SIZE: return "blob empty or larger than a slot";
    case IMUCAL_SLOT_WRITE_ERR_FLASH: return "flash driver error";
    case IMUCAL_SLOT_WRITE_ERR_VERIFY: return "flash read-back differs";
    case IMUCAL_SLOT_WRITE_ERR_SEQUENCE: return "sequence numbers exhausted";
    case IMUCAL_SLOT_WRITE_ERR_IN_USE: return "in_use is not a boot source";
  }
  return "unknown slot write status";
}

}  // extern "C"
