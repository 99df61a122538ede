// Warnings on one axis' noise fit, so that a fit that does not describe the curve is never
// reported as if it did:
//   residual  rms relative residual (noise_fit.hpp) above kLargeResidual = 0.25 (25 % in the Allan
//             variance; a good static record fits within a few %)
//   misfit    the residuals' chi2 against their covariance under the fitted model (term_sigma.hpp,
//             the points' correlation included) has p < kMisfitP: the curve departs from the model
//             by more than its noise, so the terms' sigmas understate the error
//   pinned    white N or bias instability B exactly 0 (NNLS at its bound): the data show no such
//             region, the IEEE 952 reading (slope_readings.hpp) is then the bound to use
//   readings  the fit's N or B lies above the slope reading's 68.3 % interval by more than its
//             width: each reading bounds its term from above, so the model contradicts the curve
// Q, K and R at 0 are normal (absent terms) and listed by pinned_terms() without a warning.
#pragma once

#include <string>
#include <vector>

#include "noise/allan_analysis.hpp"

namespace imucal::host::noise {

constexpr double kLargeResidual = 0.25;
constexpr double kMisfitP = 1e-3;

std::vector<std::string> fit_warnings(const AxisResult& axis);
std::vector<std::string> pinned_terms(const NoiseTerms& t);  // names of the terms exactly 0

}  // namespace imucal::host::noise
