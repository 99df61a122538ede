// A blob into the target runtime (its x86 build) with the runtime's own loader as the judge:
// a refused blob is InputError "SOURCE: refused by the runtime's loader: <status name>".
// Used by `imucal apply` (apply/apply_file.hpp) and `imucal evaluate` (eval/evaluation.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/host_runtime.hpp"

namespace imucal::host {

std::unique_ptr<HostRuntime> load_runtime(const std::vector<std::uint8_t>& bytes, const std::string& source);

}  // namespace imucal::host
