// Validators for the numeric flags of every subcommand, checked by CLI11 before any data is read;
// a refusal is a usage error (exit 2) naming the flag: "--rate: must be a finite number > 0, got
// 'nan'". CLI::PositiveNumber and CLI::Range let NaN through (every comparison with NaN is
// false) and accept "inf"; these do not.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace imucal::host::checks {

CLI::Validator finite();                        // any finite number
CLI::Validator positive();                      // finite, > 0
CLI::Validator non_negative();                  // finite, >= 0
CLI::Validator in_range(double lo, double hi);  // finite, in [lo, hi]
CLI::Validator non_zero();                      // finite, != 0

}  // namespace imucal::host::checks
