// Runs the target runtime (its x86 build: the same source as the firmware) over a recording,
// sample by sample: the path behind `imucal apply`, `imucal evaluate` and `imucal demo`.
// Input gx..az are rounded to float32 as a device would deliver them; outputs are the runtime's
// float32 results. Every other column passes through unchanged; a `status` column carries the
// IMUCAL_SAMPLE_* flags of each sample (0 = normal).
#pragma once

#include "imucal/runtime.hpp"
#include "io/recording.hpp"

namespace imucal::host {

struct ApplyStats {
  std::size_t samples = 0;
  std::size_t flagged = 0;       // samples with any flag set
  std::size_t out_of_range = 0;  // of those: an input non-finite or at the blob's range (flags 0x0f)
  std::size_t temp_clipped = 0;  // of those: the temperature outside the calibration's range (0x20)
};

Recording apply_runtime(Runtime& rt, const Recording& in, ApplyStats* stats = nullptr);

}  // namespace imucal::host
