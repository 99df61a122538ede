#include "sim/simulate_to_files.hpp"

#include <memory>

#include "io/atomic_file.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "sim/simulate.hpp"

namespace imucal::host::sim {

ImuSpec effective_imu_spec(const std::string& imu_path, const std::string& preset) {
  if (!imu_path.empty()) return load_imu_spec(imu_path, preset);
  return imu_preset(preset.empty() ? "xsens-mti-g-710" : preset);
}

void simulate_to_files(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                       const ScenarioOptions& opt, const std::string& csv_path,
                       const std::string& truth_path) {
  const Recording rec = simulate(spec, scenario, seed, opt);
  // Both outputs go to temporaries first and are renamed together: never one without the other.
  AtomicFile csv(csv_path);
  csv.write(to_csv(rec));
  std::unique_ptr<AtomicFile> truth;
  if (!truth_path.empty()) {
    truth = std::make_unique<AtomicFile>(truth_path);
    truth->write(calibration_to_json(spec.truth()).dump(2) + "\n");
  }
  csv.commit();
  if (truth) truth->commit();
}

}  // namespace imucal::host::sim
