// C++ entry to the A/B calibration slots (imucal/slots.h states the layout, the boot rule and the
// update sequence): boot straight into an imucal::Runtime. Writing uses imucal_slot_write.
//
//   static imucal::Runtime rt;  static std::uint8_t scratch[8192];
//   imucal_boot_result_t boot;
//   imucal::boot_from_slots(slots, "my-imu-0042", rt, scratch, sizeof scratch, boot);
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/runtime.hpp"
#include "imucal/slots.h"

namespace imucal {

// imucal_slots_boot for a C++ Runtime: loads the newest usable slot's blob for the sensor into rt,
// else rt.load_identity(). Returns IMUCAL_OK, IMUCAL_ERR_NULL (id NULL) or IMUCAL_ERR_BAD_VALUE
// (invalid geometry; rt is then identity).
imucal_status_t boot_from_slots(const imucal_slots_t& slots, const char* expected_sensor_id,
                                Runtime& rt, std::uint8_t* scratch, std::size_t scratch_size,
                                imucal_boot_result_t& result) noexcept;

}  // namespace imucal
