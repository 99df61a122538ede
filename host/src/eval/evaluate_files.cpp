#include "eval/evaluate_files.hpp"

#include <filesystem>
#include <memory>

#include "apply/blob_pairing.hpp"
#include "apply/load_runtime.hpp"
#include "eval/truthless_checks.hpp"
#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "protocol/protocol.hpp"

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

Recording read_evaluation_recording(const std::string& format, const std::string& path,
                                    const readers::ReadOptions& opt_in) {
  readers::ReadOptions opt = opt_in;
  opt.allow_non_finite = true;
  return readers::read_recording(format, path, opt);
}

void evaluate_files(const EvaluateFilesOptions& opt, const std::function<void(const std::string&)>& print) {
  const std::vector<NamedBlob> blobs = read_named_blobs(opt.models, opt.names);
  std::vector<std::unique_ptr<Model>> models;
  for (const NamedBlob& b : blobs) {
    load_runtime(b.bytes, b.source);  // the runtime's loader judges first (its message)
    models.push_back(decode_blob(b.bytes, b.source));
  }
  const std::vector<std::string> inputs = opt.format == "imutk" ? std::vector<std::string>{""} : opt.inputs;
  std::vector<TestEvaluation> evs;
  const std::unique_ptr<protocol::Protocol> proto =
      opt.protocol.empty() ? nullptr
                           : std::make_unique<protocol::Protocol>(protocol::read_protocol(opt.protocol));
  for (const std::string& in : inputs) {
    const Recording rec = read_evaluation_recording(opt.format, in, opt.read);
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      for (const std::string& m : enforce_pairing(rec, *models[i], blobs[i].source, opt.force))
        if (opt.warn) opt.warn("--force: evaluated despite: " + m);
      for (const std::string& m : pairing_notes(rec, *models[i], blobs[i].source))
        if (opt.warn) opt.warn(m);
    }
    const bool truth = rec.has(kTruthColumns[0]);
    if (!truth && !opt.json.empty())
      throw InputError(in +
                       ": no truth columns (true_gx..true_az): --json covers recordings with truth; drop "
                       "--json for it or add the columns (imucal truth)");
    if (!truth && !opt.series.empty())
      throw InputError(
          in +
          ": no truth columns (true_gx..true_az): --series plots corrected against true samples; "
          "drop --series for it or add the columns (imucal truth)");
    if (!truth || proto) {
      const TruthlessReport checks = truthless_checks(rec, blobs, proto.get(), opt.match);
      if (!truth && checks.possible.empty()) {
        std::string why;
        for (const std::string& s : checks.not_possible) why += (why.empty() ? "" : "; ") + s;
        throw InputError(in +
                         ": no truth columns (true_gx..true_az) and no check that needs none was possible (" +
                         why + "): add truth with imucal truth --protocol P.json, or record static segments");
      }
      print(truthless_table(checks));
    }
    if (!truth) continue;
    EvaluateOptions eo = opt.eval;
    eo.series = !opt.series.empty();
    evs.push_back(evaluate_recording(rec, blobs, eo));
    print(evaluation_table(evs.back()));
    if (&in != &inputs.back()) print("\n");
  }
  // Both outputs complete before either is renamed into place.
  std::unique_ptr<AtomicFile> json_file, series_file;
  if (!opt.json.empty()) {
    json_file = std::make_unique<AtomicFile>(opt.json);
    json_file->write(evaluation_to_json(evs, opt.eval).dump(2) + "\n");
  }
  if (!opt.series.empty()) {
    std::vector<NamedSeries> all;
    for (const TestEvaluation& ev : evs)
      for (const EvaluationRow& r : ev.rows) all.push_back({ev.source, r.name, r.series});
    series_file = std::make_unique<AtomicFile>(opt.series);
    series_file->write(window_series_csv(all, opt.eval.window_s));
  }
  if (json_file) json_file->commit();
  if (series_file) series_file->commit();
}

}  // namespace imucal::host::eval
