// `imucal apply` behind its flags: a blob file into the runtime (apply/load_runtime.hpp), a
// recording of any format read by the one reader (io/readers/read_recording.hpp; NaN/inf samples
// are read as they are, the runtime flags them; t from the file, else counter / rate, else
// row / rate) and checked to be the blob's pairing (sensor id, units, rate, temp column, not already
// corrected: apply/blob_pairing.hpp), run through it sample by sample (apply/apply_runtime.hpp) and
// the corrected csv written atomically, with t and the provenance keys (apply/provenance.hpp).
#pragma once

#include <string>
#include <vector>

#include "apply/apply_runtime.hpp"
#include "io/readers/read_recording.hpp"

namespace imucal::host {

struct ApplyFileResult {
  ApplyStats stats;
  std::string input_summary;        // readers::describe_recording of the input
  std::vector<std::string> forced;  // pairing faults let through by `force` (to print as such)
  std::vector<std::string> notes;   // pairing checks that could not be made (blob_pairing.hpp)
  // After the run: warnings that the input is likely in other units than the blob's (more than half
  // the samples flagged; the corrected accel's median |a| outside 0.5 .. 2 g).
  std::vector<std::string> notes_after;
};

// Throws InputError naming the file on a refused blob, an unreadable recording or a pairing fault
// (unless `force` and the fault is forceable).
ApplyFileResult apply_blob_to_file(const std::string& blob_path, const std::string& format,
                                   const std::string& input, const readers::ReadOptions& opt,
                                   const std::string& output_csv, bool force);
// The csv format in SI (or its metadata's units), as before the formats.
ApplyStats apply_blob_to_csv(const std::string& blob_path, const std::string& input_csv,
                             const std::string& output_csv);

}  // namespace imucal::host
