// Is the input of `imucal allan` static? Allan analysis describes a sensor at rest; a recording
// with motion gives a curve dominated by the motion (white noise 0, a fit residual of 10^4 %).
// Checks, each on what the input has:
//   label     a `label` column with more than one distinct label, or a rotation label (rot_*)
//             (the simulator and the calibration commands label poses and rotations)
//   gyro      an axis gx gy gz whose 1 s window means (window = round(1 s / tau0) samples, at
//             least 4 windows) leave the record's median window mean by more than
//             kGyroMotionRadS = 2 deg/s (a rate table, a hand; MEMS bias drift at rest stays
//             well below)
//   accel     an axis ax ay az whose 1 s window means leave the median by more than
//             kAccelMotionMS2 = 0.3 m/s^2 (about 1.7 deg of tilt of a horizontal axis), or, with
//             all three axes, the magnitude of the mean vector does
// Other axes (a column file, a clock) are not checked. Values are SI, after the unit flags.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace imucal::host::noise {

constexpr double kGyroMotionRadS = 2.0 * 3.14159265358979323846 / 180.0;
constexpr double kAccelMotionMS2 = 0.3;

struct StaticCheck {
  bool moving = false;
  std::vector<std::string> findings;  // one line each, with the numbers and units
  std::vector<std::string> checked;   // which checks ran: "label", "gyro", "accel"
};

StaticCheck check_static(const std::vector<std::pair<std::string, std::vector<double>>>& axes, double tau0,
                         const std::map<std::string, std::size_t>& label_counts);

}  // namespace imucal::host::noise
