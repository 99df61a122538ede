// The detection threshold of the multi-position calibration (multi_position.hpp): the static
// detector's multiplier k (threshold k s0, static_detector.hpp) is searched over
// MultiPositionOptions::multipliers. For each k: detect the poses, fit the accel
// (multi_position_accel.hpp), and score it by the dof-corrected residual sqrt(SSR / (P - 9)) in m/s^2.
//   usable      poses >= min_poses and pose-geometry condition < condition_limit
//   chosen      the usable k with the smallest score (the first one on a tie)
//   fallback    none usable: the best-conditioned k with poses >= min_poses and condition <
//               condition_refuse, with a warning naming the orientations to add
//   refused     none at all: InputError naming the file and the orientations to add (from the
//               k that found the most poses)
#pragma once

#include <string>
#include <vector>

#include "calib/multi_position.hpp"
#include "calib/multi_position_accel.hpp"
#include "calib/static_detector.hpp"
#include "io/recording.hpp"

namespace imucal::host::calib {

struct ThresholdChoice {
  std::vector<ThresholdTrial> search;  // every multiplier tried, in order
  std::vector<StaticPose> poses;       // detected at the chosen multiplier (never empty)
  double multiplier = 0.0, threshold = 0.0;
  AccelFit fit{};       // the accel fit at the chosen multiplier: the final fit's start
  std::string warning;  // fallback only: ill-conditioned geometry, the orientations to add
};

// Throws InputError when no multiplier gives enough well-placed poses.
ThresholdChoice choose_threshold(const Recording& rec, const StaticNoise& noise,
                                 const MultiPositionOptions& opt);

}  // namespace imucal::host::calib
