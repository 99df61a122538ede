// One step of an experiment as a child process of this same executable (/proc/self/exe): its
// working directory the run folder, stdout and stderr both into LOG, at niceness +NICE, so a
// crash or exit() in a step cannot take the experiment's bookkeeping with it.
#pragma once

#include <string>
#include <vector>

namespace imucal::host::experiment {

// The path of the running executable (readlink /proc/self/exe).
std::string self_executable();

// Splits an argument string at blanks (no quoting: experiment configs use no blanks in values).
std::vector<std::string> split_args(const std::string& line);

// Runs EXE ARGS... in CWD with output to LOG (truncated); returns the exit status, or 128 + the
// signal number when the child was killed. Throws InputError when it cannot start.
int run_child(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd,
              const std::string& log, int nice_increment);

}  // namespace imucal::host::experiment
