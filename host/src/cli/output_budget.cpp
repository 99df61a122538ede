#include "cli/output_budget.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "io/errors.hpp"

namespace imucal::host {

double free_output_bytes(const std::string& path) {
  if (path.empty() || path == "-") return 0.0;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return 0.0;  // /dev/stdout, a FIFO
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  double avail = 0.0;
  struct statvfs vfs;
  if (::statvfs(dir.c_str(), &vfs) == 0) {
    // The temporary is written beside an existing file, whose blocks come back only after the rename.
    avail = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
  }
  struct rlimit rl;
  if (::getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    const double lim = static_cast<double>(rl.rlim_cur);
    avail = avail > 0 ? std::min(avail, lim) : lim;
  }
  return avail;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

void require_output_fits(double rows, double bytes_per_row, const std::string& what,
                         const std::string& path) {
  const double need = rows * bytes_per_row;
  const double avail = free_output_bytes(path);
  if (avail <= 0 || need <= avail) return;
  char n[80];
  std::snprintf(n, sizeof n, "%.4g rows (", rows);
  char b[48];
  std::snprintf(b, sizeof b, " of csv (%.0f bytes a row)", bytes_per_row);
  throw InputError("simulate: " + std::string(n) + what + ") make about " + bytes_text(need) + b +
                   ", more than the " + bytes_text(avail) + " free for " + path +
                   ": shorten --duration or --duration-scale, or write to a larger disk "
                   "(simulate streams to disk; its memory does not grow with the duration)");
}

}  // namespace imucal::host
