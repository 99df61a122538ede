// Transparent huge pages for a large column a reader is about to fill (Linux madvise mode): one
// page fault per 2 MiB instead of per 4 KiB. Advice only; a no-op where unsupported.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace imucal::host {

inline void huge_pages(void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace imucal::host
