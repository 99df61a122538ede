#include "io/readers/format_readers.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>

#include "io/errors.hpp"
#include "io/readers/text_lines.hpp"

namespace imucal::host::readers {
namespace {

std::string lower(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

// Header columns by (lower-case) name; the first field matching any alias, or -1.
struct Header {
  std::vector<std::string> names;  // as written
  int find(std::initializer_list<const char*> aliases) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string l = lower(names[i]);
      for (const char* a : aliases) {
        if (l == a || l.rfind(std::string(a) + " ", 0) == 0) return int(i);
      }
    }
    return -1;
  }
  int need(const LineSource& src, std::initializer_list<const char*> aliases,
           const std::string& format) const {
    const int i = find(aliases);
    if (i < 0) {
      throw InputError(src.here() + format + " header: no column '" + *aliases.begin() + "' (header has " +
                       std::to_string(names.size()) + " columns)");
    }
    return i;
  }
  // The gyro and accel columns PREFIX_G{x,y,z} / PREFIX_A{x,y,z}, e.g. ("gyr_", "acc_") or ("g", "a").
  void need_axes(const LineSource& src, const std::string& gyro_prefix, const std::string& accel_prefix,
                 const std::string& format, int ig[3], int ia[3]) const {
    static const char* const kAxes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const std::string g = gyro_prefix + kAxes[i], a = accel_prefix + kAxes[i];
      ig[i] = need(src, {g.c_str()}, format);
      ia[i] = need(src, {a.c_str()}, format);
    }
  }
};

Header make_header(const std::vector<std::string_view>& f) {
  Header h;
  for (auto v : f) h.names.emplace_back(v);
  return h;
}

void check_fields(const LineSource& src, const std::vector<std::string_view>& f, std::size_t want) {
  if (f.size() != want) {
    throw InputError(src.here() + "expected " + std::to_string(want) + " fields as in the header, got " +
                     std::to_string(f.size()));
  }
}

bool skip_line(std::string_view t) { return t.empty() || t[0] == '#' || t[0] == '%'; }

// An xsens counter field (SampleTimeFine, PacketCounter): an integer in 0 .. 2^32-1 (a larger or
// fractional value is no counter, and would not fit the tick arithmetic below).
std::int64_t counter_field(const LineSource& src, std::string_view field, const std::string& name,
                           int index) {
  const double v = parse_number(src, field, name, index);
  if (!(v >= 0.0) || v != std::floor(v) || v >= 4294967296.0) {
    throw InputError(src.here() + "column '" + name + "' (" + std::to_string(index + 1) +
                     "): expected an integer counter in 0 .. 2^32-1, got '" + std::string(field) + "'");
  }
  return static_cast<std::int64_t>(v);
}

double positive_rate(std::optional<double> r, const std::string& path, const std::string& what) {
  if (!r) throw InputError(path + ": " + what);
  if (!(*r > 0.0) || !std::isfinite(*r)) throw InputError(path + ": sample rate must be positive");
  return *r;
}

// Reads a `t x y z` line of an imutk file into v; false at the end of the file.
bool next_txyz(LineSource& src, std::string& line, std::vector<std::string_view>& f, double v[4]) {
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (skip_line(t)) continue;
    split_fields(t, Delimiter::kBlanks, f);
    if (f.size() != 4) {
      throw InputError(src.here() + "expected 4 numbers 't x y z', got " + std::to_string(f.size()) +
                       " fields");
    }
    static const char* names[] = {"t", "x", "y", "z"};
    for (int i = 0; i < 4; ++i) v[i] = parse_number(src, f[i], names[i], i);
    return true;
  }
  return false;
}

}  // namespace

Recording read_imutk(const std::string& acc_path, const std::string& gyro_path, const Units& units) {
  if (acc_path.empty() || gyro_path.empty())
    throw InputError("--format imutk needs --acc FILE and --gyro FILE");
  LineSource acc(acc_path), gyr(gyro_path);
  RecordingBuilder b(acc_path + " + " + gyro_path, false, false);
  std::string la, lg;
  std::vector<std::string_view> fa, fg;
  double va[4], vg[4];
  for (;;) {
    const bool ha = next_txyz(acc, la, fa, va);
    const bool hg = next_txyz(gyr, lg, fg, vg);
    if (!ha && !hg) break;
    if (ha != hg) {
      const LineSource& longer = ha ? acc : gyr;
      throw InputError(longer.here() + "has more samples than " + (ha ? gyro_path : acc_path) +
                       " (imutk files must share their timestamps row by row)");
    }
    if (std::abs(va[0] - vg[0]) > 1e-6 * std::max(1.0, std::abs(va[0]))) {
      throw InputError(gyr.here() + "column 't' (1): expected the accelerometer's timestamp " +
                       format_number(va[0]) + " (" + acc.here() + "), got " + format_number(vg[0]));
    }
    // "FILE:LINE: " built only when add() refuses the row (for every row it was ~5 % of the command).
    try {
      b.add(va[0], vg + 1, va + 1, acc.line_number(), std::string());
    } catch (const InputError& e) {
      throw InputError(acc.here() + e.what());
    }
  }
  Recording r = b.finish(units.gyro.value_or(GyroUnit::kCounts), units.accel.value_or(AccelUnit::kCounts));
  r.metadata["format"] = "imutk";
  return r;
}

Recording read_imucal(const std::string& path, std::optional<double> rate_hz, const Units& units) {
  const double rate = positive_rate(rate_hz, path, "--format imucal has no time column: pass --rate HZ");
  LineSource src(path);
  std::string line;
  std::vector<std::string_view> f;
  Header h;
  Delimiter d = Delimiter::kComma;
  int ig[3], ia[3], ipart = -1, isamp = -1;
  std::unique_ptr<RecordingBuilder> b;
  std::size_t row = 0;
  double ticks = 0.0, last_count = 0.0;  // t = ticks / rate
  std::string last_part;
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (skip_line(t)) continue;
    if (!b) {
      d = guess_delimiter(t);
      split_fields(t, d, f);
      h = make_header(f);
      h.need_axes(src, "gyr_", "acc_", "imucal", ig, ia);
      ipart = h.find({"part", "label"});
      isamp = h.find({"samples", "n_samples", "sample"});
      b = std::make_unique<RecordingBuilder>(path, false, ipart >= 0);
      continue;
    }
    split_fields(t, d, f);
    check_fields(src, f, h.names.size());
    double g[3], a[3];
    for (int i = 0; i < 3; ++i) {
      g[i] = parse_number(src, f[ig[i]], h.names[ig[i]], ig[i]);
      a[i] = parse_number(src, f[ia[i]], h.names[ia[i]], ia[i]);
    }
    // t: +1 / rate a row, or + (counter step) / rate where the counter steps forward within one
    // section (rows dropped there); a new section, or a counter going back, starts 1 / rate on.
    const std::string_view part = ipart >= 0 ? f[ipart] : std::string_view{};
    double step = 1.0;
    if (isamp >= 0) {
      const double c = parse_number(src, f[isamp], h.names[isamp], isamp);
      if (row > 0 && part == last_part && c - last_count >= 1.0) step = c - last_count;
      last_count = c;
    }
    if (row > 0) ticks += step;
    last_part.assign(part);
    b->add(ticks / rate, g, a, src.line_number(), src.here(), 0.0, part);
    ++row;
  }
  if (!b) throw InputError(path + ": no header row (empty file?)");
  Recording r = b->finish(units.gyro.value_or(GyroUnit::kCounts), units.accel.value_or(AccelUnit::kCounts));
  r.metadata["format"] = "imucal";
  r.metadata["rate_hz"] = format_number(rate);
  return r;
}

Recording read_cuyo(const std::string& path, std::optional<double> rate_hz, const Units& units) {
  LineSource src(path);
  std::string line;
  std::vector<std::string_view> f;
  std::map<std::string, std::string> meta;
  std::optional<double> fs;
  Header h;
  int ig[3], ia[3];
  std::unique_ptr<RecordingBuilder> b;
  std::size_t row = 0;
  double rate = 0.0;
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (skip_line(t)) continue;
    split_fields(t, Delimiter::kComma, f);
    if (!b) {
      if (lower(f[0]) == "ax" || lower(f[0]) == "gx") {
        h = make_header(f);
        h.need_axes(src, "g", "a", "cuyo", ig, ia);
        if (rate_hz) fs = rate_hz;
        rate = positive_rate(fs, path, "cuyo file has no 'Fs,HZ' row: pass --rate HZ");
        b = std::make_unique<RecordingBuilder>(path, false, false);
        continue;
      }
      if (f.size() != 2) {
        throw InputError(src.here() +
                         "expected a 'key,value' metadata row or the header ax,ay,az,gx,gy,gz, got " +
                         std::to_string(f.size()) + " fields");
      }
      const std::string key = lower(f[0]);
      const double v = parse_number(src, f[1], std::string(f[0]), 1);
      if (key == "fs")
        fs = v;
      else if (key == "initialization time")
        meta["init_static_s"] = format_number(v);
      else if (key == "waiting time")
        meta["pose_wait_s"] = format_number(v);
      else if (key == "logging type")
        meta["logging_type"] = format_number(v);
      else
        meta[std::string(f[0])] = format_number(v);
      continue;
    }
    check_fields(src, f, h.names.size());
    double g[3], a[3];
    for (int i = 0; i < 3; ++i) {
      g[i] = parse_number(src, f[ig[i]], h.names[ig[i]], ig[i]);
      a[i] = parse_number(src, f[ia[i]], h.names[ia[i]], ia[i]);
    }
    b->add(double(row) / rate, g, a, src.line_number(), src.here());
    ++row;
  }
  if (!b) throw InputError(path + ": no header row ax,ay,az,gx,gy,gz");
  Recording r = b->finish(units.gyro.value_or(GyroUnit::kCounts), units.accel.value_or(AccelUnit::kCounts));
  for (const auto& [k, v] : meta) r.metadata[k] = v;
  r.metadata["format"] = "cuyo";
  r.metadata["rate_hz"] = format_number(rate);
  return r;
}

Recording read_xsens(const std::string& path, std::optional<double> rate_hz, const Units& units) {
  LineSource src(path);
  std::string line;
  std::vector<std::string_view> f;
  Header h;
  Delimiter d = Delimiter::kTab;
  int ig[3], ia[3], itemp = -1, ifine = -1, ipc = -1;
  std::unique_ptr<RecordingBuilder> b;
  std::optional<double> file_rate;
  std::size_t row = 0;
  double rate = 0.0;
  std::int64_t last_fine = 0, fine_offset = 0, first_fine = 0, last_pc = 0, pc_offset = 0, first_pc = 0;
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (t.empty()) continue;
    if (t.rfind("//", 0) == 0) {
      const std::string l = lower(t);
      const std::size_t p = l.find("update rate:");
      if (p != std::string::npos) {
        double v = 0.0;
        std::string_view num = trim_view(std::string_view(t).substr(p + 12));
        std::size_t e = 0;
        while (e < num.size() && (std::isdigit(static_cast<unsigned char>(num[e])) || num[e] == '.')) ++e;
        if (try_parse_number(num.substr(0, e), v) && v > 0) file_rate = v;
      }
      continue;
    }
    if (!b) {
      d = guess_delimiter(t);
      split_fields(t, d, f);
      h = make_header(f);
      h.need_axes(src, "gyr_", "acc_", "xsens", ig, ia);
      itemp = h.find({"temperature", "temp"});
      ifine = h.find({"sampletimefine"});
      ipc = h.find({"packetcounter"});
      if (ifine < 0 && ipc < 0) {
        throw InputError(src.here() + "xsens header: needs SampleTimeFine or PacketCounter for the time");
      }
      if (ifine < 0) {
        if (rate_hz) file_rate = rate_hz;
        rate =
            positive_rate(file_rate, path,
                          "xsens file without SampleTimeFine and without '// Update Rate': pass --rate HZ");
      }
      b = std::make_unique<RecordingBuilder>(path, itemp >= 0, false);
      if (ipc >= 0) b->keep_counter();  // PacketCounter: dropped packets (time_base.hpp)
      continue;
    }
    split_fields(t, d, f);
    check_fields(src, f, h.names.size());
    double g[3], a[3], temp = 0.0;
    for (int i = 0; i < 3; ++i) {
      g[i] = parse_number(src, f[ig[i]], h.names[ig[i]], ig[i]);
      a[i] = parse_number(src, f[ia[i]], h.names[ia[i]], ia[i]);
    }
    if (itemp >= 0) temp = parse_number(src, f[itemp], h.names[itemp], itemp);
    double time;
    if (ifine >= 0) {
      const std::int64_t v = counter_field(src, f[ifine], h.names[ifine], ifine);
      if (row == 0)
        first_fine = v;
      else if (v < last_fine)
        fine_offset += std::int64_t(1) << 32;  // 32-bit tick counter wrapped
      last_fine = v;
      time = double(v + fine_offset - first_fine) * 1e-4;
    } else {
      const std::int64_t v = counter_field(src, f[ipc], h.names[ipc], ipc);
      if (row == 0)
        first_pc = v;
      else if (v < last_pc)
        pc_offset += 65536;  // 16-bit packet counter wrapped
      last_pc = v;
      time = double(v + pc_offset - first_pc) / rate;
    }
    b->add(time, g, a, src.line_number(), src.here(), temp);
    if (ipc >= 0) b->counter(double(counter_field(src, f[ipc], h.names[ipc], ipc)));
    ++row;
  }
  if (!b) throw InputError(path + ": no header row naming Acc_X..Gyr_Z");
  Recording r = b->finish(units.gyro.value_or(GyroUnit::kRadPerS), units.accel.value_or(AccelUnit::kMPerS2));
  r.metadata["format"] = "xsens";
  if (file_rate) r.metadata["rate_hz"] = format_number(*file_rate);
  return r;
}

Recording read_euroc(const std::string& path_in, const Units& units) {
  namespace fs = std::filesystem;
  std::string path = path_in;
  if (fs::is_directory(path)) {
    for (const char* sub : {"data.csv", "imu0/data.csv", "mav0/imu0/data.csv"}) {
      if (fs::exists(fs::path(path) / sub)) {
        path = (fs::path(path) / sub).string();
        break;
      }
    }
    if (fs::is_directory(path)) throw InputError(path_in + ": no imu0/data.csv in this folder");
  }
  LineSource src(path);
  std::string line;
  std::vector<std::string_view> f;
  RecordingBuilder b(path, false, false);
  bool header = false;
  std::int64_t t0 = 0;
  while (src.next(line)) {
    const std::string_view t = trim_view(line);
    if (t.empty()) continue;
    if (t[0] == '#' || !header) {
      if (!header) {
        split_fields(t, Delimiter::kComma, f);
        if (f.size() < 7) {
          throw InputError(
              src.here() +
              "euroc header: expected 7 columns '#timestamp [ns],w_RS_S_x..z,a_RS_S_x..z', got " +
              std::to_string(f.size()));
        }
        header = true;
        if (t[0] == '#') continue;
      } else {
        continue;
      }
    }
    split_fields(t, Delimiter::kComma, f);
    if (f.size() < 7) {
      throw InputError(src.here() + "expected 7 fields (timestamp, 3 gyro, 3 accel), got " +
                       std::to_string(f.size()));
    }
    std::int64_t ns = 0;
    auto [p, ec] = std::from_chars(f[0].data(), f[0].data() + f[0].size(), ns);
    if (ec != std::errc() || p != f[0].data() + f[0].size()) {
      throw InputError(src.here() + "column 'timestamp' (1): expected an integer of nanoseconds, got '" +
                       std::string(f[0]) + "'");
    }
    if (b.rows() == 0) t0 = ns;
    double g[3], a[3];
    static const char* names[] = {"w_RS_S_x", "w_RS_S_y", "w_RS_S_z", "a_RS_S_x", "a_RS_S_y", "a_RS_S_z"};
    for (int i = 0; i < 3; ++i) {
      g[i] = parse_number(src, f[1 + i], names[i], 1 + i);
      a[i] = parse_number(src, f[4 + i], names[3 + i], 4 + i);
    }
    std::int64_t since_t0 = 0;
    if (__builtin_sub_overflow(ns, t0, &since_t0)) {
      throw InputError(src.here() + "column 'timestamp' (1): " + std::string(f[0]) +
                       " ns is out of range from the first timestamp " + std::to_string(t0) + " ns");
    }
    b.add(double(since_t0) * 1e-9, g, a, src.line_number(), src.here());
  }
  Recording r = b.finish(units.gyro.value_or(GyroUnit::kRadPerS), units.accel.value_or(AccelUnit::kMPerS2));
  r.metadata["format"] = "euroc";
  return r;
}

}  // namespace imucal::host::readers
