#include "eval/oracle.hpp"

#include <nlohmann/json.hpp>

#include "apply/provenance.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/classical_params.hpp"
#include "sim/deterministic_errors.hpp"
#include "sim/imu_spec.hpp"

namespace imucal::host::eval {

Recording oracle_correction(const Recording& in) {
  if (is_corrected(in)) {
    throw InputError(
        in.source + ": already corrected (metadata corrected=true, by " +
        in.metadata_or(kCorrectedByKey, "?") +
        "): the oracle removes the simulator's errors from raw samples; evaluate the raw recording");
  }
  const std::string spec_text = in.metadata_or("imu_spec", "");
  if (spec_text.empty()) {
    throw InputError(in.source + ": no imu_spec metadata: the oracle needs a recording from imucal simulate");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(spec_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(in.source + ": metadata imu_spec is not JSON: " + e.what());
  }
  const sim::ImuSpec spec = sim::imu_spec_from_json(j, in.source + " (imu_spec metadata)");
  std::vector<std::string> need = column_list(kSensorColumns);
  need.push_back(kTempColumn);
  for (const char* c : kTruthColumns) need.push_back(c);
  in.require(need);
  const sim::DeterministicErrors model(spec);
  // The residual y - D mapped back through M^-1 alone: step 1 of correction.hpp on the spec's linear
  // part with b = 0 and no G.
  Calibration linear = spec.truth();
  linear.gyro.bias.setZero();
  linear.accel.bias.setZero();
  linear.has_g_sensitivity = false;
  const CorrectionParams<double> m_inv = correction_params(linear);

  Recording out = in;
  std::vector<double>* y[6];
  const std::vector<double>* truth[6];
  for (int i = 0; i < 6; ++i) {
    y[i] = &out.col(kSensorColumns[i]);
    truth[i] = &in.col(kTruthColumns[i]);
  }
  const std::vector<double>& temp = in.col("temp");
  for (std::size_t k = 0; k < in.rows(); ++k) {
    const double w[3] = {(*truth[0])[k], (*truth[1])[k], (*truth[2])[k]};
    const double f[3] = {(*truth[3])[k], (*truth[4])[k], (*truth[5])[k]};
    double dg[3], da[3];
    model.output(w, f, temp[k], dg, da);
    const double ng[3] = {(*y[0])[k] - dg[0], (*y[1])[k] - dg[1], (*y[2])[k] - dg[2]};
    const double na[3] = {(*y[3])[k] - da[0], (*y[4])[k] - da[1], (*y[5])[k] - da[2]};
    double eg[3], ea[3];
    correct_classical(m_inv, ng, na, eg, ea);
    for (int i = 0; i < 3; ++i) {
      (*y[i])[k] = w[i] + eg[i];
      (*y[3 + i])[k] = f[i] + ea[i];
    }
  }
  out.source = in.source + " (oracle)";
  return out;
}

}  // namespace imucal::host::eval
