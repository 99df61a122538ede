// Is this blob made for this recording? Checked by `imucal apply` and `imucal evaluate` before any
// sample is corrected, because a wrong pairing gives plausible wrong numbers with exit 0:
//   sensor id    metadata sensor_id against the blob's (skipped when either is absent/"unknown")
//   units        the units the recording is held in against the blob's (apply/recording_units.hpp)
//   sample rate  metadata rate_hz, else 1 / median(dt) of t, against the blob's rate_hz (Hz);
//                refused beyond kRateTolerance (skipped when either is unknown)
//   temperature  a network reading `temp`, or temperature terms, need a temp column
//   processed    a recording whose metadata says corrected=true (written by `imucal apply`)
// Each fault names both values and what to change. `--force` overrides every fault but one: a
// network that reads temp on a recording without it (every output would be NaN).
#pragma once

#include <string>
#include <vector>

#include "imucal/model.hpp"
#include "io/recording.hpp"

namespace imucal::host {

inline constexpr double kRateTolerance = 0.05;  // |rate_rec / rate_blob - 1| above this: refused

struct PairingFault {
  std::string message;    // one line: "REC: ... but BLOB ...: what to do"
  bool forceable = true;  // --force applies anyway
};

std::vector<PairingFault> pairing_faults(const Recording& rec, const Model& blob,
                                         const std::string& blob_source);

// The recording's sample rate, Hz: metadata rate_hz, else 1 / median(dt) of t; 0 when unknown.
double recording_rate_hz(const Recording& rec);

// The checks that could not be made, one line each ("note: REC states no sensor_id (metadata):
// not checked against BLOB's sensor 'ID'; ..."), for apply/evaluate to print on stderr: a pairing
// that was not checked is said, not passed over in silence. Sensor id (either side absent or
// "unknown") and sample rate (either side unknown).
std::vector<std::string> pairing_notes(const Recording& rec, const Model& blob,
                                       const std::string& blob_source);

// Throws InputError on the first fault ("...; --force to apply anyway" when forceable) unless
// `force`; with `force`, returns the forceable faults it let through (the caller prints them) and
// still throws on one that is not forceable.
std::vector<std::string> enforce_pairing(const Recording& rec, const Model& blob,
                                         const std::string& blob_source, bool force);

}  // namespace imucal::host
