#include "apply/apply_file.hpp"

#include "apply/load_runtime.hpp"
#include "io/recording.hpp"
#include "model/blob_file.hpp"

namespace imucal::host {

ApplyStats apply_blob_to_csv(const std::string& blob_path, const std::string& input_csv,
                             const std::string& output_csv) {
  const std::unique_ptr<Runtime> rt = load_runtime(read_blob_file(blob_path), blob_path);
  CsvReadOptions opt;
  opt.allow_non_finite = true;  // the runtime flags NaN/inf samples itself
  const Recording in = read_csv(input_csv, opt);
  ApplyStats stats;
  const Recording out = apply_runtime(*rt, in, &stats);
  write_csv(output_csv, out);
  return stats;
}

}  // namespace imucal::host
