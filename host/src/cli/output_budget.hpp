// Will a command's output fit on its disk? `imucal simulate` streams its recording to disk as it
// is made (sim/simulate_stream.hpp: the memory it holds does not grow with the duration), so what
// limits a long run is the file: its size, rows x bytes per row (measured on the first rows), is
// checked against the free space of the output's file system (statvfs f_bavail x f_frsize, for
// an unprivileged writer) and RLIMIT_FSIZE before the simulation starts, instead of failing with
// "No space left on device" hours later (which still leaves no partial file: io/atomic_file.hpp).
#pragma once

#include <string>

namespace imucal::host {

// Bytes a file at `path` may still take: the free space of its directory's file system, capped by
// RLIMIT_FSIZE; 0 when unknown or not a regular file's place ("-", a device, a FIFO): nothing refused.
double free_output_bytes(const std::string& path);
// "1.2 GB" style text (%g, 3 significant digits).
std::string bytes_text(double bytes);
// Throws InputError "simulate: N rows (WHAT) make about X of csv (B bytes a row), more than the Y
// free for PATH: ..." when rows x bytes_per_row exceeds free_output_bytes(path).
void require_output_fits(double rows, double bytes_per_row, const std::string& what, const std::string& path);

}  // namespace imucal::host
