// Benchmark of the multi-position calibration (issue #14, third row): `multi_position_bench [DIR]
// [repeats]` reads imu_tk's Xsens MTi recording (DIR/xsens_acc.mat, DIR/xsens_gyro.mat, format
// imutk; DIR defaults to the project's ../shared/data/ext/imutk-xsens) once, then runs
// calib::calibrate_multi_position on it `repeats` times (default 5) with the options of the
// documented command (gravity 9.81744 m/s^2, 50 s initial static period) and prints, per fit, the
// best and median process CPU time and wall time in seconds, the time of the gyro start-value scan
// alone (gyro_scale_and_sign_start on the fit's motions, s) beside the full scan it replaced (every
// candidate's motion_cost, as before; it must pick the same start, else exit 1), the read time (s)
// and the residuals (accel rms m/s^2, gyro rms rad). Not a ctest test: timings depend on the machine; compare
// builds by running them alternately in the same session.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "calib/multi_position.hpp"
#include "calib/multi_position_gyro_start.hpp"
#include "calib/multi_position_motions.hpp"
#include "io/readers/read_recording.hpp"

using namespace imucal::host;

namespace {

double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 && argv[1][0] != 0
                              ? std::string(argv[1])
                              : std::string(IMUCAL_SOURCE_DIR) + "/../shared/data/ext/imutk-xsens";
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  readers::ReadOptions ro;
  ro.acc_path = dir + "/xsens_acc.mat";
  ro.gyro_path = dir + "/xsens_gyro.mat";
  const double r0 = cpu_s();
  Recording rec;
  try {
    rec = readers::read_recording("imutk", "", ro);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multi_position_bench: %s\n", e.what());
    return 1;
  }
  const double read_cpu = cpu_s() - r0;
  calib::MultiPositionOptions opt;
  opt.gravity = 9.81744;
  opt.detect.init_static_s = 50.0;
  std::vector<double> cpu, wall, scan, full_scan;
  calib::MultiPositionResult r;
  for (int k = 0; k < repeats; ++k) {
    const double c0 = cpu_s(), w0 = wall_s();
    r = calib::calibrate_multi_position(rec, opt);
    cpu.push_back(cpu_s() - c0);
    wall.push_back(wall_s() - w0);
    const std::vector<calib::Motion> motions = calib::motions_between_poses(rec, r.poses);
    const double s0 = cpu_s();
    const Eigen::Matrix3d c = calib::gyro_scale_and_sign_start(motions, r.poses.front().gyro_mean);
    scan.push_back(cpu_s() - s0);
    if (k == 0)
      std::printf("start C_g = %.6g diag(%g, %g, %g)\n", std::abs(c(0, 0)), c(0, 0), c(1, 1), c(2, 2));
    // The full scan as the fit did it before (d945f6a): every candidate's motion_cost, strict <.
    const double f0 = cpu_s();
    Eigen::Matrix3d full = Eigen::Matrix3d::Identity();
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Matrix3d& cand : calib::gyro_start_candidates()) {
      const double cost = calib::motion_cost(motions, cand, r.poses.front().gyro_mean);
      if (cost < best) {
        best = cost;
        full = cand;
      }
    }
    full_scan.push_back(cpu_s() - f0);
    if (full != c) {
      std::fprintf(stderr, "multi_position_bench: the scan's start differs from the full scan's\n");
      return 1;
    }
  }
  std::printf("multi_position_bench: %s, %zu rows, %zu poses, %zu motions; read %.3f s CPU\n", dir.c_str(),
              rec.rows(), r.poses.size(), r.poses.size() - 1, read_cpu);
  std::printf(
      "fit (calibrate_multi_position), %d runs: CPU best %.4f s median %.4f s; wall best %.4f s median "
      "%.4f s\n",
      repeats, *std::min_element(cpu.begin(), cpu.end()), median(cpu),
      *std::min_element(wall.begin(), wall.end()), median(wall));
  std::printf(
      "gyro start-value scan alone: CPU best %.4f s median %.4f s; the full scan (as before) best %.4f s "
      "median %.4f s, the same start: %.1fx\n",
      *std::min_element(scan.begin(), scan.end()), median(scan),
      *std::min_element(full_scan.begin(), full_scan.end()), median(full_scan),
      median(full_scan) / median(scan));
  std::printf("residuals: accel rms %.9g m/s2 over %zu poses, gyro rms %.9g rad over %zu motions\n",
              r.accel_residual_rms, r.poses.size(), r.gyro_residual_rms, r.poses.size() - 1);
  return 0;
}
