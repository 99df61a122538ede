// The target runtime (its x86 build) with an arena of its own on the heap, sized by each blob it
// loads (imucal::Runtime::required_bytes): what the host's commands load a blob into, so that
// every blob the runtime accepts loads, whatever its network.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "imucal/runtime.hpp"

namespace imucal::host {

class HostRuntime : public Runtime {
 public:
  // Sizes the arena for the blob, then Runtime::load(); the status of the first that fails.
  imucal_status_t load(const std::uint8_t* data, std::size_t size);

 private:
  std::vector<std::max_align_t> arena_;
};

}  // namespace imucal::host
