// The `--json ALIGN.json` of `imucal align` (docs/interfaces.md 6.7): format "imucal.align"
// version 1, the clock estimate in the convention t_ref = (1 + skew) * t_imu + offset with 1-sigma,
// the residual (rad/s), the masked stretches (s on the IMU clock), the frame and the coarse peak.
#pragma once

#include <string>

#include "align/align_recording.hpp"

namespace imucal::host::align {

// The JSON text (pretty, 2 blanks, one trailing newline).
std::string align_json(const AlignResult& r, const std::string& imu_path, const std::string& reference_path,
                       const std::string& reference_kind, const std::string& frame);
// The human summary `imucal align` prints.
std::string align_summary(const AlignResult& r, const std::string& frame);

}  // namespace imucal::host::align
