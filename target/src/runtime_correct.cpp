// imucal::Runtime, the per-sample side: correct() (correction.hpp's correct_sample on the loaded
// parameters and arena network) and reset(). noexcept, bounded, no allocation.
#include <cmath>
#include <limits>

#include "imucal/runtime.hpp"
#include "runtime_arena.hpp"

#ifndef IMUCAL_RUNTIME_NN
#define IMUCAL_RUNTIME_NN 1
#endif

namespace imucal {
namespace {

void fill_nan3(float v[3]) noexcept {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  v[0] = nan;
  v[1] = nan;
  v[2] = nan;
}

}  // namespace

void Runtime::reset() noexcept {
#if IMUCAL_RUNTIME_NN
  if (net_ != nullptr) net_->reset();
#endif
}

std::uint32_t Runtime::correct(const ImuSample& in, CorrectedSample& out) noexcept {
  if (!loaded_ && identity_) {  // load_identity(): outputs = inputs, flagged uncalibrated
    std::uint32_t flags = IMUCAL_SAMPLE_UNCALIBRATED;
    for (int i = 0; i < 3; ++i) {
      out.gyro[i] = in.gyro[i];
      out.accel[i] = in.accel[i];
      if (!std::isfinite(in.gyro[i])) flags |= IMUCAL_SAMPLE_GYRO_NON_FINITE;
      if (!std::isfinite(in.accel[i])) flags |= IMUCAL_SAMPLE_ACCEL_NON_FINITE;
    }
    return flags;
  }
  if (!loaded_) {
    fill_nan3(out.gyro);
    fill_nan3(out.accel);
    return IMUCAL_SAMPLE_NOT_LOADED;
  }
#if IMUCAL_RUNTIME_NN
  if (net_ != nullptr) {
    return correct_sample<float, nn::TargetActivations>(cal_, temp_, limits_, *net_, net_->weights,
                                                        *net_, in.gyro, in.accel, in.temp, out.gyro,
                                                        out.accel);
  }
#endif
  return correct_sample_classical(cal_, temp_, limits_, in.gyro, in.accel, in.temp, out.gyro,
                                  out.accel);
}

}  // namespace imucal
