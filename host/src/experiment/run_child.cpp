// fork + execv of /proc/self/exe for one experiment step (run_child.hpp).
#include "experiment/run_child.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "io/errors.hpp"

namespace imucal::host::experiment {

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0)
    throw InputError(std::string("/proc/self/exe: cannot read the executable's path: ") +
                     std::strerror(errno));
  return std::string(buf, std::size_t(n));
}

std::vector<std::string> split_args(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

int run_child(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd,
              const std::string& log, int nice_increment) {
  std::vector<std::string> argv_s;
  argv_s.push_back("imucal");
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError(std::string("cannot start a step (fork): ") + std::strerror(errno));
  if (pid == 0) {
    // The child: only async-signal-safe calls until execv.
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) {
      ::dup2(devnull, 0);
      ::close(devnull);
    }
    if (nice_increment > 0) (void)!::nice(nice_increment);
    // /proc/self/exe, not its path: the same executable even when the file was replaced meanwhile
    (void)exe;
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(std::string("waiting for a step failed: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace imucal::host::experiment
