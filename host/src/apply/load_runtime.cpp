#include "apply/load_runtime.hpp"

#include "io/errors.hpp"

namespace imucal::host {

std::unique_ptr<HostRuntime> load_runtime(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  auto rt = std::make_unique<HostRuntime>();
  const imucal_status_t st = rt->load(bytes.data(), bytes.size());
  if (st != IMUCAL_OK) {
    throw InputError(source + ": refused by the runtime's loader: " + imucal_status_name(st));
  }
  return rt;
}

}  // namespace imucal::host
