// `-` for -i / -o: stdin or stdout. An output "-" goes through AtomicFile, which writes it to
// stdout directly (io/atomic_file.hpp); an input "-" is read from /dev/stdin by the readers
// (single pass: not for --format column or imutk, which read their files twice or in pairs).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace imucal::host {

// "-" -> "/dev/stdin", anything else unchanged.
std::string stdin_path(const std::string& input);
// CLI::ExistingPath that also accepts "-".
CLI::Validator existing_path_or_stdin();
CLI::Validator existing_file_or_stdin();

}  // namespace imucal::host
