// The target runtime with an arena large enough for every blob the tests load (the fixtures, the
// golden reference model, the parity models): 64 KiB inside the object, so a test makes it with
// make_unique or as a static, never on the stack.
#pragma once

#include "imucal/runtime.hpp"

namespace imucal::testing {
inline constexpr std::size_t kTestArenaBytes = 64u * 1024u;
using TestRuntime = StaticRuntime<kTestArenaBytes>;
}  // namespace imucal::testing
