// The metadata mark `imucal apply` leaves on its output (corrected=true, corrected_by = the blob
// file; apply/provenance.hpp writes it), and the one refusal every command that fits a correction
// (calibrate, train) applies to a recording carrying it: fitted on corrected samples, a
// calibration or a network describes the residual of the first correction, and a blob made from
// it would be applied to raw samples as if it were the whole correction (a plausible wrong answer).
#pragma once

#include <string>

#include "io/recording.hpp"

namespace imucal::host {

inline constexpr const char* kCorrectedKey = "corrected";
inline constexpr const char* kCorrectedByKey = "corrected_by";
inline constexpr const char* kBlobCrcKey = "blob_payload_crc32";

// Whether the recording was written by `imucal apply` (metadata corrected=true).
bool is_corrected(const Recording& rec);

// Throws InputError when `rec` is corrected: "<file>: corrected already (metadata corrected=true,
// by <blob>): <command> fits the raw samples' errors; give it the raw recording (the one `imucal
// apply` read)".
void refuse_corrected_input(const Recording& rec, const std::string& command);

}  // namespace imucal::host
