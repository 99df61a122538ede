// libFuzzer target: the training config (`imucal train CFG`, train/config.hpp) through
// read_train_config() (the input written to a file: read_file, json::parse, parse_train_config()),
// then resolve_path() of every file it names. Refusals must be InputError only (abort = finding).
#include "fuzz_support.hpp"
#include "io/errors.hpp"
#include "train/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace imucal::host;
  try {
    const train::TrainConfig c = train::read_train_config(fuzz::write_input("cfg.json", data, size));
    for (const auto& f : c.train_files) (void)train::resolve_path(c, f);
    for (const auto& [a, g] : c.imutk_files) (void)(train::resolve_path(c, a) + train::resolve_path(c, g));
    if (c.layers.empty() || c.inputs.empty() || c.outputs.empty()) fuzz::broken("a config without a network");
  } catch (const InputError&) {
  }
  return 0;
}
