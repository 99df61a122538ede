// The units a recording is held in (metadata gyro_units / accel_units, set by the readers of
// io/readers/; absent: rad/s, m/s2) against the units a blob's calibration expects (its units
// codes: the runtime corrects whatever M is in, so a mismatch gives wrong values, not an error).
// Used by `imucal apply` and `imucal evaluate`.
#pragma once

#include <optional>
#include <string>

#include "imucal/model.hpp"
#include "io/recording.hpp"

namespace imucal::host {

// The mismatch's one-line message, or nothing when the units agree.
std::optional<std::string> blob_units_mismatch(const Recording& rec, const Model& blob,
                                               const std::string& blob_source);
// Throws InputError "REC: gyro held in X, but BLOB expects Y: ..." saying which flag fixes it.
void require_blob_units(const Recording& rec, const Model& blob, const std::string& blob_source);

}  // namespace imucal::host
