// The one gnuplot driver (Debian package gnuplot-nox): `imucal allan --plot` and `imucal report`
// draw through it. A job owns a fresh temporary directory (removed on every path out); the caller
// writes its data files there (path()), then run() executes the script with gnuplot, which must
// write the PNG `output` inside the directory, and returns its bytes. Text given to a script goes
// through quoted() (a single-quoted gnuplot string: no escapes are interpreted in it).
#pragma once

#include <filesystem>
#include <string>

namespace imucal::host {

bool gnuplot_available();

class GnuplotJob {
 public:
  // `what` prefixes every error ("--plot", "report"). Throws InputError when gnuplot is not on
  // PATH (naming the Debian package) or no temporary directory can be made.
  explicit GnuplotJob(std::string what);
  ~GnuplotJob();
  GnuplotJob(const GnuplotJob&) = delete;
  GnuplotJob& operator=(const GnuplotJob&) = delete;

  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  // Writes `text` to path(name); returns that path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;
  // Runs gnuplot on `script`; returns the bytes of path(output). Throws InputError
  // "<target>: gnuplot failed: <its first error line>" when it fails or writes no output.
  std::string run(const std::string& script, const std::string& output, const std::string& target) const;

 private:
  std::string what_;
  std::filesystem::path dir_;
};

// 'text' with every ' doubled (gnuplot's single-quoted string).
std::string gnuplot_quoted(const std::string& text);

}  // namespace imucal::host
