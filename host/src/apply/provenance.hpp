// What `imucal apply` writes into its output's metadata so that a corrected file is never taken
// for raw: corrected=true, corrected_by (the blob file), blob_payload_crc32 (0x..., the blob
// header's payload CRC-32), blob_sensor_id, blob_format_version; and the simulator's keys that
// describe the raw samples' errors are dropped (imu_spec, truth_calibration: an oracle built from
// them on corrected samples would remove the errors a second time). The recording's own
// sensor_id and the truth columns stay. apply/blob_pairing.hpp refuses a corrected input;
// calibrate and train refuse it too (io/corrected_mark.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "imucal/model.hpp"
#include "io/corrected_mark.hpp"  // the keys, is_corrected()
#include "io/recording.hpp"

namespace imucal::host {

// "0x" and 8 hex digits of the payload CRC-32 of a blob's bytes (they passed the loader).
std::string blob_payload_crc_text(const std::vector<std::uint8_t>& blob);
void mark_corrected(Recording& out, const std::vector<std::uint8_t>& blob, const Model& model,
                    const std::string& blob_source);

}  // namespace imucal::host
