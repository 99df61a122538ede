// `imucal inspect`: blob -> JSON (imucal.model), validated by the runtime's own loader.
// The work is model/blob_inspect.hpp; this file declares the flags and prints (or writes) the JSON.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "model/blob_inspect.hpp"

namespace imucal::host {
namespace {

struct InspectArgs {
  std::string input, output;
};

void run_inspect(const InspectArgs& a) {
  const nlohmann::json j = inspect_blob_file(a.input);
  // A blob without a saturation range flags no saturated sample: say so (the JSON omits the key).
  std::string none;
  for (const char* s : {"gyro", "accel"})
    if (!j[s].contains("range")) none += (none.empty() ? "" : " and ") + std::string(s);
  if (!none.empty())
    std::fprintf(stderr,
                 "imucal inspect: note: %s has no %s range: saturated samples are not flagged (set them with "
                 "imucal calibrate or export --gyro-range/--accel-range)\n",
                 a.input.c_str(), none.c_str());
  const std::string text = j.dump(2) + "\n";
  if (a.output.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    write_file_atomic(a.output, text);
  }
}

}  // namespace

void register_inspect(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Validate a blob with the runtime's loader and print it as imucal.model JSON (plus a \"blob\"\n"
      "object: format version, sizes in bytes, CRC-32s). Exit 1 naming the reason if it is refused.\n"
      "A blob without a gyro or accel saturation range is noted on stderr.");
  cmd->add_option("blob", args->input, "blob file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "write the JSON here instead of stdout (- : stdout)");
  cmd->callback([args] { run_inspect(*args); });
}

}  // namespace imucal::host
