// The checks `imucal` makes on its command line before CLI11 parses it, so that a slip gets a
// hint instead of an unrelated message ("A subcommand is required", "--method is required"):
//   imucal help | imucal help CMD       the help text of imucal or of CMD, exit 0
//   imucal calibrat ...                 "unknown command 'calibrat' (did you mean 'calibrate'?)", exit 2
//   imucal calibrate --methd lsq ...    "unknown flag '--methd' (did you mean '--method'?)", exit 2
// The nearest name is io/nearest_name.hpp's. Values of flags are not checked here: a value that
// starts with '-' is taken for a flag only when a letter follows it ("-i", "--rate"), never for
// a number or a range ("-1:1:60"); everything after "--" is left alone.
#pragma once

namespace CLI {
class App;
}

namespace imucal::host {

// -1: go on and parse; otherwise the exit status to return (the message is printed).
int check_usage(CLI::App& app, int argc, char** argv);

}  // namespace imucal::host
