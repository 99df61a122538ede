#include "cli/memory_budget.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "io/errors.hpp"

namespace imucal::host {

double available_memory_bytes() {
  double avail = 0.0;
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") {
      avail = kb * 1024.0;
      break;
    }
  }
  for (int res : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit rl;
    if (::getrlimit(res, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
      const double lim = static_cast<double>(rl.rlim_cur);
      avail = avail > 0 ? std::min(avail, lim) : lim;
    }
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

void require_simulation_fits(double samples, const std::string& what) {
  const double need = samples * kSimBytesPerSample;
  const double avail = available_memory_bytes();
  if (avail <= 0 || need <= avail) return;
  char n[32];
  std::snprintf(n, sizeof n, "%.4g", samples);
  throw InputError("simulate: " + std::string(n) + " samples (" + what + ") need about " + bytes_text(need) +
                   " in memory, more than the " + bytes_text(avail) +
                   " available: shorten --duration or --duration-scale, or simulate in several runs "
                   "(simulate holds the whole recording in memory; it does not stream to disk)");
}

}  // namespace imucal::host
