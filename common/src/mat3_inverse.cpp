// mat3_inverse<double> (error_model.hpp: the adjugate over the determinant), out of line so the
// blob parser's singularity check and the runtime's M^-1 at load share one copy of the code.
#include "imucal/error_model.hpp"

namespace imucal {

bool mat3_inverse_f64(const double m[9], double inv[9], double tiny) noexcept {
  return mat3_inverse(m, inv, tiny);
}

}  // namespace imucal
