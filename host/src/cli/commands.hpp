// Each `imucal` subcommand lives in its own cmd_<name>.cpp and registers itself on the app.
// A command's callback throws imucal::host::InputError (or any std::exception) on failure;
// main() turns that into one line on stderr and exit status 1. Usage errors exit with 2.
#pragma once

namespace CLI {
class App;
}

namespace imucal::host {

void register_simulate(CLI::App& app);
void register_calibrate(CLI::App& app);
void register_export(CLI::App& app);
void register_inspect(CLI::App& app);
void register_apply(CLI::App& app);
void register_demo(CLI::App& app);
void register_allan(CLI::App& app);
void register_train(CLI::App& app);
void register_evaluate(CLI::App& app);
void register_convert(CLI::App& app);
void register_truth(CLI::App& app);
void register_align(CLI::App& app);
void register_experiment(CLI::App& app);
void register_report(CLI::App& app);

}  // namespace imucal::host
