#include "eval/evaluate_files.hpp"

#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"

namespace imucal::host::eval {
namespace {

std::vector<NamedBlob> read_named_blobs(const std::vector<std::string>& models,
                                        const std::vector<std::string>& names) {
  if (!names.empty() && names.size() != models.size()) {
    throw InputError("--name given " + std::to_string(names.size()) + " times for " +
                     std::to_string(models.size()) + " --model files: give one name per model or none");
  }
  std::vector<NamedBlob> blobs;
  for (std::size_t i = 0; i < models.size(); ++i) {
    blobs.push_back({names.empty() ? std::filesystem::path(models[i]).stem().string() : names[i],
                     read_blob_file(models[i]), models[i]});
  }
  return blobs;
}

}  // namespace

void evaluate_files(const EvaluateFilesOptions& opt, const std::function<void(const std::string&)>& print) {
  const std::vector<NamedBlob> blobs = read_named_blobs(opt.models, opt.names);
  CsvReadOptions csv;
  csv.allow_non_finite = true;
  std::vector<TestEvaluation> evs;
  for (const std::string& in : opt.inputs) {
    evs.push_back(evaluate_recording(read_csv(in, csv), blobs, opt.eval));
    print(evaluation_table(evs.back()));
    if (&in != &opt.inputs.back()) print("\n");
  }
  if (!opt.json.empty()) {
    AtomicFile f(opt.json);
    f.write(evaluation_to_json(evs, opt.eval).dump(2) + "\n");
    f.commit();
  }
}

}  // namespace imucal::host::eval
