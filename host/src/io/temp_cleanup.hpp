// Temporary files that must not outlive an interrupted command: AtomicFile registers its *.tmp.*
// file here while it is open, and SIGINT / SIGTERM / SIGHUP unlink every registered path before
// the process dies with that signal (the handler only calls unlink, signal and raise, which are
// async-signal-safe; the paths live in a fixed static table, no allocation in the handler).
// The handlers are installed on the first registration.
#pragma once

#include <string>

namespace imucal::host {

// Returns a slot id (>= 0), or -1 when the table is full or the path too long (then the file is
// only removed by the normal path: destructor / commit).
int register_temp_file(const std::string& path);
void unregister_temp_file(int slot);

}  // namespace imucal::host
