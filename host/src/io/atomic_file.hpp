// Output files that never exist half-written: bytes go to a temporary file beside the target
// and are renamed over it only by commit(). Destroying an uncommitted AtomicFile removes the
// temporary, so a failing command leaves no partial output. A symlink is written through (the
// link stays); a device or FIFO such as /dev/stdout is written directly (no rename possible), and
// so is "-" (stdout). While open, the temporary is registered with io/temp_cleanup.hpp: SIGINT,
// SIGTERM or SIGHUP unlink it, so an interrupted command leaves no *.tmp.* file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace imucal::host {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  void write(const void* data, std::size_t size);
  void commit();  // flush, close, rename over the target; throws InputError on failure
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string target_;  // path_ with a symlink resolved
  std::string tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
  bool direct_ = false;
  int cleanup_slot_ = -1;  // io/temp_cleanup.hpp: the temporary is unlinked on SIGINT/SIGTERM
};

// Writes a whole file atomically.
void write_file_atomic(const std::string& path, std::string_view bytes);
std::string read_file(const std::string& path);

}  // namespace imucal::host
