// `imucal allan` behind its flags: load the series (allan_input.hpp), turn each axis into phase
// (phase.hpp: rate y -> phase x_i+1 = x_i + y_i tau0, unless --data-type angle), run the requested
// deviations and the five-term fit on it (allan_analysis.hpp), render the result as JSON or CSV
// (allan_report.hpp), and write -o, the Kalibr imu.yaml and the plot (allan_plot.hpp): everything
// is rendered first and the files are moved into place last, so a failure leaves none behind.
// Before any analysis the input must pass the static check (static_check.hpp): a moving record is
// refused (InputError naming what moved) unless `allow_motion`, then each finding is a warning.
// A fit that fails on one axis (a constant channel) is a warning and the other axes go on; when
// no axis can be fitted the first axis' error is thrown. Fit warnings (fit_checks.hpp) go to
// `warn` as "<axis>: ...", only after every output is written (a failing run prints one line).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "noise/allan_input.hpp"

namespace imucal::host::noise {

struct AllanPipelineOptions {
  std::string input;                    // -i
  std::string output;                   // -o ("": the report goes to stdout)
  std::string output_format;            // json | csv ("": from -o's extension, else json)
  std::string kalibr, plot;             // optional output paths ("": none)
  std::string data_type = "rate";       // rate | angle
  std::string taus = "octave";          // octave | decade | all | a comma list of taus in s
  std::vector<std::string> deviations;  // oadev adev mdev hdev ohdev tdev totdev (empty: oadev)
  bool no_fit = false;
  bool no_band_end = false;                      // --no-band-end: the plain five-term fit
  bool allow_motion = false;                     // --allow-motion
  double filter_hz = 0.0;                        // --filter-hz, Hz (0: not given)
  double fit_tau_min = -1.0;                     // --fit-tau-min, s (< 0: not given)
  std::function<void(const std::string&)> warn;  // warnings (none: dropped)
  AllanInputOptions in;
  double rate = 0.0, tau0 = 0.0;  // Hz, s (0: not given)
};

struct AllanOutput {
  std::string report;   // the rendered JSON/CSV when no -o is given (for stdout), else ""
  std::string summary;  // the console summary (allan_summary.hpp)
};

// Throws InputError naming the file (and axis) on any defect; no output file is left then.
AllanOutput run_allan(const AllanPipelineOptions& opt);

}  // namespace imucal::host::noise
