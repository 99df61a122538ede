// A host Calibration (model/calibration.hpp) in the form common/'s per-sample code takes
// (imucal/correction.hpp), so the host corrects and simulates with the very functions the target
// runs, in double. Nothing is computed here but the copy into 3x3 row-major arrays (and M^-1):
//   imucal::forward_classical  (Eq. 2.11/2.12)  f_hat = M_a f + b_a,        w_hat = M_g w + G f + b_g
//   imucal::correct_classical  (Eq. 2.13/2.14)  f = M_a^-1 (f_hat - b_a),   w = M_g^-1 (w_hat - b_g - G f)
// G only when has_g_sensitivity and not all zero. Units: the calibration's. correction_params()
// also carries the calibration's temperature terms (temperature.hpp), which the overload of
// correct_classical() that takes the sample's temp applies; classical_model() has none (the
// forward model at T_ref).
#pragma once

#include "imucal/correction.hpp"
#include "model/calibration.hpp"

namespace imucal::host {

ClassicalModel<double> classical_model(const Calibration& cal);

// M^-1 by common's mat3_inverse in double (the adjugate; what the target does at load, there
// rounded to float). Throws InputError "calibration: a matrix is singular" when one is.
CorrectionParams<double> correction_params(const Calibration& cal);

}  // namespace imucal::host
