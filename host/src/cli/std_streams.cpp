#include "cli/std_streams.hpp"

namespace imucal::host {

std::string stdin_path(const std::string& input) { return input == "-" ? "/dev/stdin" : input; }

CLI::Validator existing_path_or_stdin() {
  return CLI::Validator(
      [](std::string& in) -> std::string { return in == "-" ? std::string() : CLI::ExistingPath(in); },
      "PATH|-");
}

CLI::Validator existing_file_or_stdin() {
  return CLI::Validator(
      [](std::string& in) -> std::string { return in == "-" ? std::string() : CLI::ExistingFile(in); },
      "FILE|-");
}

}  // namespace imucal::host
