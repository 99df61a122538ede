#include "model/host_runtime.hpp"

namespace imucal::host {

imucal_status_t HostRuntime::load(const std::uint8_t* data, std::size_t size) {
  std::size_t bytes = 0;
  const imucal_status_t st = Runtime::required_bytes(data, size, &bytes);
  if (st != IMUCAL_OK) return st;
  const std::size_t n = (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
  if (arena_.size() < n) arena_.assign(n, std::max_align_t{});
  set_arena(arena_.data(), arena_.size() * sizeof(std::max_align_t));
  return Runtime::load(data, size);
}

}  // namespace imucal::host
