// How many threads a long host job may use (the OADEV sweep, the csv reader's second half), and a
// helper that runs tasks 0..n-1 on them. The count is IMUCAL_THREADS when set (1 = everything on
// the calling thread, as before), else the machine's cores (std::thread::hardware_concurrency).
// Work is split so that the results do not depend on the count: every task writes only its own
// outputs, and each is computed with the same operations in the same order as on one thread.
#pragma once

#include <cstddef>
#include <functional>

namespace imucal::host {

// IMUCAL_THREADS if it is a positive integer (at most 64), else the cores; at least 1. An unusable
// value (0, "abc", a negative) is refused by name (InputError).
std::size_t worker_threads();

// Runs task(t) for t in [0, tasks) on min(tasks, worker_threads()) threads, task t on thread
// t % threads, and returns when all are done. The first exception a task throws is rethrown here,
// after every thread has joined.
void run_on_workers(std::size_t tasks, const std::function<void(std::size_t)>& task);

}  // namespace imucal::host
