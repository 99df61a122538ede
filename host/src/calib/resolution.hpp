// The resolution of recorded data: the quantisation step q of a channel, estimated as the smallest
// gap between two distinct values (gaps below 1e-9 max|x| are ties from decimal rounding, not
// steps). A quantised channel (ADC counts, or a fixed number of decimals) gives its LSB; data
// written at full double precision give a gap far below its noise, i.e. no floor in practice.
// Used as the floor of robust and window noise scales: a channel that sits on two or three values
// for a whole hold has a MAD of 0 and window standard deviations of 0, but its noise is not 0,
// it is hidden below q (a uniform rounding error alone has std q / sqrt(12)).
// Units: those of the data.
#pragma once

#include <cstddef>
#include <vector>

namespace imucal::host::calib {

// q of x[begin, end); 0 when fewer than two distinct values.
double data_resolution(const std::vector<double>& x, std::size_t begin, std::size_t end);
inline double data_resolution(const std::vector<double>& x) { return data_resolution(x, 0, x.size()); }

}  // namespace imucal::host::calib
