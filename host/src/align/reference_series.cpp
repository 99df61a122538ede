#include "align/reference_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "io/errors.hpp"
#include "io/readers/format_readers.hpp"
#include "io/recording.hpp"

namespace imucal::host::align {
namespace {

// A column as numbers: numeric if the reader recognised it, else parsed from its text.
std::vector<double> numbers(const Recording& rec, const std::string& name) {
  if (rec.has(name)) return rec.col(name);
  auto it = rec.text.find(name);
  if (it == rec.text.end()) throw InputError(rec.source + ": no column '" + name + "'");
  std::vector<double> v;
  v.reserve(it->second.size());
  for (std::size_t i = 0; i < it->second.size(); ++i) {
    const std::string& s = it->second[i];
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) {
      throw InputError(where(rec.source, rec.line_of(i)) + "column '" + name +
                       "': expected a finite number, got '" + s + "'");
    }
    v.push_back(x);
  }
  return v;
}

bool has_column(const Recording& rec, const std::string& name) {
  return rec.has(name) || rec.text.count(name) != 0;
}

}  // namespace

const char* reference_kind_name(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::kRate: return "rate";
    case ReferenceKind::kAngle: return "angle";
    case ReferenceKind::kQuaternion: return "quaternion";
  }
  return "?";
}

Eigen::Vector3d parse_axis(const std::string& text) {
  std::string s = text;
  double sign = 1.0;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    sign = s[0] == '-' ? -1.0 : 1.0;
    s = s.substr(1);
  }
  if (s == "x") return sign * Eigen::Vector3d::UnitX();
  if (s == "y") return sign * Eigen::Vector3d::UnitY();
  if (s == "z") return sign * Eigen::Vector3d::UnitZ();
  throw InputError("--axis '" + text +
                   "': expected x, y, z, -x, -y or -z (the IMU body axis the table turns about)");
}

double ReferenceSeries::median_step() const {
  std::vector<double> d;
  d.reserve(t_rel.size());
  for (std::size_t k = 1; k < t_rel.size(); ++k) d.push_back(t_rel[k] - t_rel[k - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

ReferenceSeries read_reference(const std::string& path, const ReferenceOptions& opt) {
  Recording rec;
  if (opt.format == "csv") {
    CsvReadOptions c;
    c.require_increasing_time = false;  // checked below with the reference's own message
    rec = read_csv(path, c);
  } else if (opt.format == "column") {
    rec = readers::read_column_table(path, opt.column_names, 0.0L, 1.0L);
  } else {
    throw InputError("--reference-format '" + opt.format + "': expected csv or column");
  }
  ReferenceSeries r;
  r.source = path;
  if (!has_column(rec, "t")) {
    throw InputError(path + ": the reference needs its own time column 't' (s, or --reference-time-unit)");
  }
  const std::vector<double> t = numbers(rec, "t");
  if (t.size() < 10)
    throw InputError(path + ": " + std::to_string(t.size()) + " samples; a reference needs at least 10");
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) {
      throw InputError(where(path, rec.line_of(k)) + "column 't': expected time to increase, got " +
                       format_number(t[k]) + " after " + format_number(t[k - 1]));
    }
  }
  r.t0 = static_cast<long double>(t.front()) * static_cast<long double>(opt.time_scale);
  r.t_rel.resize(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) r.t_rel[k] = (t[k] - t.front()) * opt.time_scale;

  const bool rate = has_column(rec, "gx") || has_column(rec, "gy") || has_column(rec, "gz");
  const bool angle = has_column(rec, "angle");
  const bool quat =
      has_column(rec, "qw") || has_column(rec, "qx") || has_column(rec, "qy") || has_column(rec, "qz");
  if (int(rate) + int(angle) + int(quat) != 1) {
    throw InputError(path +
                     ": a reference has exactly one of gx,gy,gz (rad/s), angle (rad) or qw,qx,qy,qz; found " +
                     std::to_string(int(rate) + int(angle) + int(quat)) + " of them");
  }
  if (rate) {
    r.kind = ReferenceKind::kRate;
    for (const char* c : {"gx", "gy", "gz"}) r.sig.push_back(numbers(rec, c));
    if (has_column(rec, "ax") || has_column(rec, "ay") || has_column(rec, "az")) {
      for (const char* c : {"ax", "ay", "az"}) r.accel.push_back(numbers(rec, c));
    }
  } else if (angle) {
    r.kind = ReferenceKind::kAngle;
    if (opt.axis.empty())
      throw InputError(path + ": an angle reference needs --axis (the IMU body axis of the table, e.g. z)");
    r.axis = parse_axis(opt.axis);
    r.sig.push_back(numbers(rec, "angle"));
  } else {
    r.kind = ReferenceKind::kQuaternion;
    const std::vector<double> qw = numbers(rec, "qw"), qx = numbers(rec, "qx"), qy = numbers(rec, "qy"),
                              qz = numbers(rec, "qz");
    r.q_nb.resize(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      Eigen::Quaterniond q(qw[k], qx[k], qy[k], qz[k]);
      const double n = q.norm();
      if (!(n > 0.9 && n < 1.1)) {
        throw InputError(where(path, rec.line_of(k)) + "quaternion norm " + format_number(n) +
                         ": expected a unit quaternion qw,qx,qy,qz (scalar first)");
      }
      q.normalize();
      if (k > 0 && q.coeffs().dot(r.q_nb[k - 1].coeffs()) < 0.0) q.coeffs() = -q.coeffs();
      r.q_nb[k] = q;
    }
    r.sig.assign(4, std::vector<double>(t.size()));
    for (std::size_t k = 0; k < t.size(); ++k) {
      r.sig[0][k] = r.q_nb[k].w();
      r.sig[1][k] = r.q_nb[k].x();
      r.sig[2][k] = r.q_nb[k].y();
      r.sig[3][k] = r.q_nb[k].z();
    }
  }
  return r;
}

}  // namespace imucal::host::align
