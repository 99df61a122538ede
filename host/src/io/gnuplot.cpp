// The gnuplot driver: see gnuplot.hpp.
#include "io/gnuplot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace imucal::host {
namespace {

namespace fs = std::filesystem;

// A shell word: '...' with ' written as '\''.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() {
  const int rc = std::system("command -v gnuplot >/dev/null 2>&1");
  return rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0;
}

std::string gnuplot_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

GnuplotJob::GnuplotJob(std::string what) : what_(std::move(what)) {
  if (!gnuplot_available())
    throw InputError(what_ + ": gnuplot not found on PATH (install the Debian package gnuplot-nox)");
  std::string tmpl = (fs::temp_directory_path() / "imucal-plot-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw InputError(what_ + ": cannot create a temporary directory");
  dir_ = tmpl;
}

GnuplotJob::~GnuplotJob() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

fs::path GnuplotJob::write(const std::string& name, const std::string& text) const {
  const fs::path p = path(name);
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw InputError(what_ + ": cannot write " + p.string());
  return p;
}

std::string GnuplotJob::run(const std::string& script, const std::string& output,
                            const std::string& target) const {
  const fs::path gp = write(output + ".gp", script);
  const fs::path err = path(output + ".err");
  const fs::path out = path(output);
  std::error_code ec;
  fs::remove(out, ec);
  const std::string cmd = "gnuplot " + shell_quoted(gp.string()) + " 2>" + shell_quoted(err.string());
  const int rc = std::system(cmd.c_str());
  if (rc == -1 || !WIFEXITED(rc) || WEXITSTATUS(rc) != 0 || !fs::exists(out)) {
    std::ifstream e(err);
    std::string line, first;
    while (std::getline(e, line)) {  // gnuplot echoes the script line first; keep the message
      if (line.find_first_not_of(" ^") == std::string::npos) continue;
      first = line;
      if (line.find("line ") != std::string::npos) break;
    }
    throw InputError(target + ": gnuplot failed" + (first.empty() ? std::string() : ": " + first));
  }
  return read_file(out.string());
}

}  // namespace imucal::host
