#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/temp_cleanup.hpp"

namespace imucal::host {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path_ == "-") {  // stdout
    direct_ = true;
    const int fd = ::dup(STDOUT_FILENO);
    f_ = fd >= 0 ? ::fdopen(fd, "wb") : nullptr;
    if (f_ == nullptr) throw InputError("-: cannot write to stdout: " + std::string(std::strerror(errno)));
    return;
  }
  // A device or FIFO reached through links (/dev/stdout -> /proc/self/fd/1 -> pipe:[N]): direct.
  const fs::file_status final_st = fs::status(path_, ec);
  if (fs::exists(final_st) && !fs::is_regular_file(final_st) && !fs::is_directory(final_st)) {
    direct_ = true;
    f_ = std::fopen(path_.c_str(), "wb");
    if (f_ == nullptr) throw InputError(path_ + ": cannot open for writing: " + std::strerror(errno));
    return;
  }
  std::string target = path_;
  // Write through a symlink (even a dangling one) to its target, keeping the link.
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    const fs::path link(target), to = fs::read_symlink(link, ec);
    if (ec) break;
    target = (to.is_absolute() ? to : link.parent_path() / to).string();
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device or FIFO (e.g. /dev/stdout) cannot be replaced by a rename: write to it directly.
    direct_ = true;
    f_ = std::fopen(target.c_str(), "wb");
    if (f_ == nullptr) throw InputError(path_ + ": cannot open for writing: " + std::strerror(errno));
    return;
  }
  target_ = target;
  tmp_ = target + ".tmp." + std::to_string(::getpid());
  cleanup_slot_ = register_temp_file(tmp_);  // unlinked if SIGINT/SIGTERM arrives before commit
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (f_ == nullptr) {
    unregister_temp_file(cleanup_slot_);
    throw InputError(path_ + ": cannot open for writing: " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (f_ != nullptr) std::fclose(f_);
  if (!committed_ && !direct_) std::remove(tmp_.c_str());
  unregister_temp_file(cleanup_slot_);
}

void AtomicFile::write(std::string_view bytes) { write(bytes.data(), bytes.size()); }

void AtomicFile::write(const void* data, std::size_t size) {
  if (size != 0 && std::fwrite(data, 1, size, f_) != size) {
    throw InputError(path_ + ": write failed: " + std::strerror(errno));
  }
}

void AtomicFile::commit() {
  const bool flushed = std::fflush(f_) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed)
    throw InputError(path_ + ": write failed: " + std::strerror(flushed ? errno : flush_errno));
  if (direct_) {
    committed_ = true;
    return;
  }
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    throw InputError(path_ + ": cannot rename into place: " + std::strerror(errno));
  }
  committed_ = true;
  unregister_temp_file(cleanup_slot_);
  cleanup_slot_ = -1;
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace imucal::host
