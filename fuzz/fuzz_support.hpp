// Shared by the libFuzzer targets of fuzz/: the input written to a private file for the readers
// that take a path, and the rule every target enforces: a parser may refuse its input only with
// imucal::host::InputError; any other exception, a crash, a leak or UB is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fuzz {

// A folder of this process's own under $TMPDIR (else /dev/shm, else /tmp), removed at exit.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* env = std::getenv("TMPDIR");
    std::string base = env && *env ? env : std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    std::string d = base + "/imucal-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    static struct Remover {
      std::string path;
      ~Remover() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
      }
    } remover{d};
    return d;
  }();
  return dir;
}

// Writes n bytes to scratch_dir()/name (truncating) and returns the path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t n) {
  const std::string path = scratch_dir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (n > 0 && std::fwrite(data, 1, n, f) != n) std::abort();
  std::fclose(f);
  return path;
}

// An invariant of the code under test that does not hold: print it and abort (a finding).
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

}  // namespace fuzz
