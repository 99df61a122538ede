// The boot rule of imucal/slots.h, independent of how the runtime is held: the C API binds it to
// imucal_load / imucal_load_identity, the C++ API to Runtime::load / load_identity (slots_api.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/slots.h"

namespace imucal {
namespace slot {

struct Loader {
  void* ctx;
  imucal_status_t (*load)(void* ctx, const std::uint8_t* blob, std::size_t size) noexcept;
  void (*load_identity)(void* ctx) noexcept;
};

// Scans both slots, tries the candidates newest first, loads the first usable one through `loader`
// (else identity) and fills `result`. slots, id, result: non-null (checked by the callers).
imucal_status_t boot(const imucal_slots_t* slots, const char* expected_sensor_id,
                     const Loader& loader, std::uint8_t* scratch, std::size_t scratch_size,
                     imucal_boot_result_t& result) noexcept;

}  // namespace slot
}  // namespace imucal
