// The console summary of `imucal allan`: per axis the fitted terms in customary units (deg/sqrt(h),
// deg/h, deg/h/sqrt(h); ug/sqrt(Hz), ug, ug/sqrt(s); the data's unit u otherwise) beside the
// IEEE 952 slope readings with their 68.3 % intervals and the tau each was read at, the fit's tau
// range, cut and residual, and the static check. Warnings are not part of it (they go to stderr
// as "imucal allan: warning: ..."; allan_pipeline.hpp).
#pragma once

#include <string>

#include "noise/allan_report.hpp"

namespace imucal::host::noise {

std::string allan_summary(const AllanRun& run);

}  // namespace imucal::host::noise
