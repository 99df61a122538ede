#include "sim/simulate_to_files.hpp"

#include <memory>

#include "io/atomic_file.hpp"
#include "model/calibration.hpp"
#include "sim/simulate_stream.hpp"

namespace imucal::host::sim {

ImuSpec effective_imu_spec(const std::string& imu_path, const std::string& preset) {
  if (!imu_path.empty()) return load_imu_spec(imu_path, preset);
  return imu_preset(preset.empty() ? "xsens-mti-g-710" : preset);
}

void simulate_to_files(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                       const ScenarioOptions& opt, const std::string& csv_path, const std::string& truth_path,
                       const ExtraOutputs& extra) {
  // Every output goes to a temporary first and they are renamed together: never one without the others.
  AtomicFile csv(csv_path);
  simulate_csv_stream(spec, scenario, seed, opt, !extra.no_truth, kStreamChunkRows,
                      [&csv](std::string_view text) { csv.write(text); });
  std::unique_ptr<AtomicFile> truth, protocol;
  if (!truth_path.empty()) {
    truth = std::make_unique<AtomicFile>(truth_path);
    truth->write(calibration_to_json(spec.truth()).dump(2) + "\n");
  }
  if (!extra.protocol_path.empty()) {
    protocol = std::make_unique<AtomicFile>(extra.protocol_path);
    protocol->write(extra.protocol.dump(2) + "\n");
  }
  csv.commit();
  if (truth) truth->commit();
  if (protocol) protocol->commit();
}

}  // namespace imucal::host::sim
