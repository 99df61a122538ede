#include "calib/correlated_noise.hpp"

#include <algorithm>

#include "io/channels.hpp"

namespace imucal::host::calib {

CorrelatedNoise correlated_noise(const std::vector<Recording>& recs, const std::vector<Segment>& segs) {
  CorrelatedNoise c;
  Eigen::Vector3d gs = Eigen::Vector3d::Zero(), as = Eigen::Vector3d::Zero();
  Eigen::Vector3d gss = Eigen::Vector3d::Zero(), ass = Eigen::Vector3d::Zero();  // sums of squares
  double tau = 0.0;
  for (const auto& s : segs) {
    if (s.label.motion != Motion::kStatic || s.samples() < 40 || s.file >= recs.size()) continue;
    const Recording& r = recs[s.file];
    for (int i = 0; i < 3; ++i) {
      const double g = block_excess(r.col(kGyroColumns[std::size_t(i)]), s.begin, s.end);
      const double a = block_excess(r.col(kAccelColumns[std::size_t(i)]), s.begin, s.end);
      gs(i) += g;
      as(i) += a;
      gss(i) += g * g;
      ass(i) += a * a;
    }
    tau += (s.t_end - s.t_start) / 4.0;
    ++c.segments;
  }
  if (c.segments == 0) return c;
  const double k = double(c.segments);
  c.gyro = (gs / k).cwiseMax(0.0);
  c.accel = (as / k).cwiseMax(0.0);
  c.block_s = tau / k;
  if (c.segments >= 2) {
    const auto standard_error = [k](const Eigen::Vector3d& sum, const Eigen::Vector3d& sum2) {
      const Eigen::Vector3d mean = sum / k;
      return ((sum2 / k - mean.cwiseProduct(mean)).cwiseMax(0.0) / (k - 1.0)).cwiseSqrt().eval();
    };
    c.gyro_sigma = standard_error(gs, gss);
    c.accel_sigma = standard_error(as, ass);
    for (int i = 0; i < 3; ++i) {  // not resolved from 0: its 1-sigma bound (correlated_noise.hpp)
      if (!(c.gyro(i) > 0.0) && c.gyro_sigma(i) > 0.0) {
        c.gyro(i) = c.gyro_sigma(i);
        c.gyro_at_bound[std::size_t(i)] = true;
      }
      if (!(c.accel(i) > 0.0) && c.accel_sigma(i) > 0.0) {
        c.accel(i) = c.accel_sigma(i);
        c.accel_at_bound[std::size_t(i)] = true;
      }
    }
  }
  return c;
}

void add_correlated_noise(std::vector<Pose>& poses, const std::vector<Segment>& segs,
                          const CorrelatedNoise& c) {
  for (auto& p : poses) {
    double sum = 0.0, sum2 = 0.0;
    for (const auto& s : segs) {
      if (s.label != p.label) continue;
      const double n = double(s.samples());
      sum += n;
      sum2 += n * n;
    }
    const double f = sum > 0 ? sum2 / (sum * sum) : 0.0;
    p.file_share.clear();
    for (const auto& s : segs) {
      if (s.label != p.label || sum <= 0) continue;
      bool found = false;
      for (auto& fs : p.file_share) {
        if (fs.first == s.file) {
          fs.second += double(s.samples()) / sum;
          found = true;
        }
      }
      if (!found) p.file_share.emplace_back(s.file, double(s.samples()) / sum);
    }
    p.gyro_excess = f * c.gyro;
    p.accel_excess = f * c.accel;
    p.windows.clear();
    for (const auto& s : segs) {
      if (s.label == p.label) p.windows.push_back({s.file, s.t_start, s.t_end, double(s.samples())});
    }
    p.gyro_flicker_c = c.gyro;
    p.accel_flicker_c = c.accel;
    p.gyro_flicker_c_sigma = c.gyro_sigma;
    p.accel_flicker_c_sigma = c.accel_sigma;
  }
}

}  // namespace imucal::host::calib
