// See worker_threads.hpp.
#include "io/worker_threads.hpp"

#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "io/errors.hpp"

namespace imucal::host {

std::size_t worker_threads() {
  if (const char* e = std::getenv("IMUCAL_THREADS"); e != nullptr && *e != '\0') {
    char* end = nullptr;
    const long v = std::strtol(e, &end, 10);
    if (*end != '\0' || v < 1 || v > 64)
      throw InputError(std::string("IMUCAL_THREADS: expected a whole number of threads from 1 to 64, got '") +
                       e + "'");
    return static_cast<std::size_t>(v);
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? cores : 1;
}

void run_on_workers(std::size_t tasks, const std::function<void(std::size_t)>& task) {
  const std::size_t threads = std::min(tasks, worker_threads());
  if (threads <= 1) {
    for (std::size_t t = 0; t < tasks; ++t) task(t);
    return;
  }
  std::vector<std::exception_ptr> errors(threads);
  auto worker = [&](std::size_t w) {
    try {
      for (std::size_t t = w; t < tasks; t += threads) task(t);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (std::size_t w = 1; w < threads; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace imucal::host
