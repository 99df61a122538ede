// Running the built `imucal` command from a test: exit status, stdout and stderr, in a fresh
// temporary folder per test.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli {

struct Result {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "imucal-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Runs `imucal ARGS` (ARGS already shell-quoted by the caller) and captures its output; `env`
// (e.g. "GNUPLOT=/nonexistent") is prefixed to the command. The output is kept in `dir`.
inline Result run(const std::string& args, const TempDir& dir, const std::string& env = "") {
  const std::string out = dir / ".stdout", err = dir / ".stderr";
  const std::string cmd = env + " '" + IMUCAL_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  Result r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline bool exists(const std::string& path) { return std::filesystem::exists(path); }

// Number of lines in a message (an error must be exactly one).
inline int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace cli
