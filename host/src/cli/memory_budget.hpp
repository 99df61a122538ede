// Will a command's in-memory work fit? `imucal simulate` holds the whole recording in memory
// (the truth track, the recording's columns and the csv text: about kSimBytesPerSample bytes a
// sample; measured peak RSS / samples: 635 for static 3600 s and step-rates, 700 for the short
// dynamic run whose fixed costs dominate), so a duration that cannot fit is refused before
// the simulation starts instead of being killed by the OOM killer hours later. Available memory:
// /proc/meminfo MemAvailable, capped by RLIMIT_AS / RLIMIT_DATA when they are set.
#pragma once

#include <cstdint>
#include <string>

namespace imucal::host {

inline constexpr double kSimBytesPerSample = 650.0;

// Bytes the process may still allocate; 0 when unknown (then nothing is refused).
double available_memory_bytes();
// "1.2 GB" style text (%g, 3 significant digits).
std::string bytes_text(double bytes);
// Throws InputError "simulate: N samples (WHAT) need about X in memory, more than the Y available: ..."
void require_simulation_fits(double samples, const std::string& what);

}  // namespace imucal::host
