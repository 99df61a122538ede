#include "io/corrected_mark.hpp"

#include "io/errors.hpp"

namespace imucal::host {

bool is_corrected(const Recording& rec) { return rec.metadata_or(kCorrectedKey, "") == "true"; }

void refuse_corrected_input(const Recording& rec, const std::string& command) {
  if (!is_corrected(rec)) return;
  throw InputError(
      rec.source + ": corrected already (metadata corrected=true, by " +
      rec.metadata_or(kCorrectedByKey, "?") + ", blob CRC " + rec.metadata_or(kBlobCrcKey, "?") +
      "): " + command +
      " fits the raw samples' errors, and a correction fitted on corrected samples would be applied to "
      "raw ones: give it the raw recording (the one `imucal apply` read)");
}

}  // namespace imucal::host
