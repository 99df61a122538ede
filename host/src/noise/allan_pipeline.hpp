// `imucal allan` behind its flags: load the series (allan_input.hpp), turn each axis into phase
// (phase.hpp: rate y -> phase x_i+1 = x_i + y_i tau0, unless --data-type angle), run the requested
// deviations and the five-term fit on it (allan_analysis.hpp), render the result as JSON or CSV
// (allan_report.hpp), and write -o, the Kalibr imu.yaml and the plot (allan_plot.hpp): everything
// is rendered first and the files are moved into place last, so a failure leaves none behind.
#pragma once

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
  AllanInputOptions in;
  double rate = 0.0, tau0 = 0.0;  // Hz, s (0: not given)
};

// Returns the report to print on stdout: the rendered JSON/CSV when no -o is given, else "".
// Throws InputError naming the file (and axis) on any defect; no output file is left then.
std::string run_allan(const AllanPipelineOptions& opt);

}  // namespace imucal::host::noise
