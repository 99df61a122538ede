// `imucal apply` behind its flags: a blob file into the runtime (apply/load_runtime.hpp), a csv
// recording through it sample by sample (apply/apply_runtime.hpp; NaN/inf samples are read as they
// are, the runtime flags them) and the corrected csv written atomically.
#pragma once

#include <string>

#include "apply/apply_runtime.hpp"

namespace imucal::host {

// Throws InputError naming the file on a refused blob or an unreadable recording.
ApplyStats apply_blob_to_csv(const std::string& blob_path, const std::string& input_csv,
                             const std::string& output_csv);

}  // namespace imucal::host
