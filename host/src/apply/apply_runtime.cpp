#include "apply/apply_runtime.hpp"

#include <cmath>
#include <limits>

#include "imucal/status.h"
#include "io/channels.hpp"

namespace imucal::host {
namespace {

// A device delivers float32: finite values beyond its range clamp to +-FLT_MAX (and are then
// flagged saturated by the blob's range) instead of turning into an infinity.
float to_device_float(double v) {
  constexpr double kMax = static_cast<double>(std::numeric_limits<float>::max());
  if (v > kMax) return std::numeric_limits<float>::max();
  if (v < -kMax) return -std::numeric_limits<float>::max();
  return static_cast<float>(v);
}

}  // namespace

Recording apply_runtime(Runtime& rt, const Recording& in, ApplyStats* stats) {
  in.require(time_and_sensor_columns());
  const auto& names = kSensorColumns;
  const std::vector<double>* src[6];
  for (int k = 0; k < 6; ++k) src[k] = &in.col(names[k]);
  const std::vector<double>* temp = in.has(kTempColumn) ? &in.col(kTempColumn) : nullptr;
  const std::size_t n = in.rows();
  Recording out = in;
  std::vector<double>* dst[6];
  for (int k = 0; k < 6; ++k) dst[k] = &out.col(names[k]);
  std::vector<double> status(n);
  ApplyStats st;
  rt.reset();
  for (std::size_t r = 0; r < n; ++r) {
    ImuSample s{};
    for (int k = 0; k < 3; ++k) {
      s.gyro[k] = to_device_float((*src[k])[r]);
      s.accel[k] = to_device_float((*src[k + 3])[r]);
    }
    s.temp = temp ? static_cast<float>((*temp)[r]) : std::nanf("");
    CorrectedSample c{};
    const std::uint32_t flags = rt.correct(s, c);
    for (int k = 0; k < 3; ++k) {
      (*dst[k])[r] = static_cast<double>(c.gyro[k]);
      (*dst[k + 3])[r] = static_cast<double>(c.accel[k]);
    }
    status[r] = static_cast<double>(flags);
    ++st.samples;
    if (flags != 0) ++st.flagged;
    if ((flags & (IMUCAL_SAMPLE_GYRO_NON_FINITE | IMUCAL_SAMPLE_ACCEL_NON_FINITE |
                  IMUCAL_SAMPLE_GYRO_SATURATED | IMUCAL_SAMPLE_ACCEL_SATURATED)) != 0)
      ++st.out_of_range;
    if ((flags & IMUCAL_SAMPLE_TEMP_CLIPPED) != 0) ++st.temp_clipped;
  }
  for (int k = 0; k < 6; ++k) out.float32_columns.insert(names[k]);
  out.set_numeric("status", std::move(status));
  if (stats) *stats = st;
  return out;
}

}  // namespace imucal::host
