#include "apply/blob_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "apply/provenance.hpp"
#include "apply/recording_units.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host {
namespace {

std::string blob_sensor_id(const Model& m) {
  return std::string(m.sensor_id, strnlen(m.sensor_id, kSensorIdBytes));
}

bool known_id(const std::string& id) { return !id.empty() && id != "unknown"; }

bool network_reads_temp(const Model& m) {
  if (m.nn.mode == NnMode::kNone) return false;
  for (std::uint32_t i = 0; i < m.nn.n_inputs; ++i)
    if (m.nn.input_channel[i] == Channel::kTemp) return true;
  return false;
}

std::optional<double> metadata_rate(const Recording& rec) {
  const std::string v = rec.metadata_or("rate_hz", "");
  if (v.empty()) return std::nullopt;
  char* end = nullptr;
  const double r = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || !std::isfinite(r) || r <= 0) return std::nullopt;
  return r;
}

}  // namespace

double recording_rate_hz(const Recording& rec) {
  if (const auto r = metadata_rate(rec)) return *r;
  if (!rec.has("t")) return 0.0;
  const std::vector<double>& t = rec.col("t");
  if (t.size() < 2) return 0.0;
  std::vector<double> dt;
  dt.reserve(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::isfinite(t[i] - t[i - 1])) dt.push_back(t[i] - t[i - 1]);
  if (dt.empty()) return 0.0;
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  const double median = dt[dt.size() / 2];
  return median > 0 ? 1.0 / median : 0.0;
}

std::vector<PairingFault> pairing_faults(const Recording& rec, const Model& blob,
                                         const std::string& blob_src) {
  std::vector<PairingFault> f;
  const std::string& src = rec.source;
  if (rec.metadata_or(kCorrectedKey, "") == "true") {
    f.push_back({src + ": already corrected (metadata corrected=true, by " +
                     rec.metadata_or(kCorrectedByKey, "?") + ", blob CRC " +
                     rec.metadata_or(kBlobCrcKey, "?") + "): apply " + blob_src +
                     " to the raw recording, or --force to correct it twice",
                 true});
  }
  const std::string rec_id = rec.metadata_or("sensor_id", ""), blob_id = blob_sensor_id(blob);
  if (known_id(rec_id) && known_id(blob_id) && rec_id != blob_id) {
    f.push_back({src + ": recorded by sensor '" + rec_id + "' (metadata sensor_id), but " + blob_src +
                     " calibrates sensor '" + blob_id + "': use the blob made for '" + rec_id +
                     "', or --force to apply it anyway",
                 true});
  }
  if (const auto units = blob_units_mismatch(rec, blob, blob_src))
    f.push_back({*units + "; or --force to apply anyway", true});
  const double rec_rate = recording_rate_hz(rec), blob_rate = static_cast<double>(blob.sample_rate_hz);
  if (rec_rate > 0 && blob_rate > 0 && std::abs(rec_rate / blob_rate - 1.0) > kRateTolerance) {
    const bool from_meta = metadata_rate(rec).has_value();
    f.push_back({src + ": sampled at " + format_number(rec_rate) + " Hz (" +
                     (from_meta ? "metadata rate_hz" : "from t") + "), but " + blob_src + " was made at " +
                     format_number(blob_rate) + " Hz: use a blob made at " + format_number(rec_rate) +
                     " Hz (imucal export --rate sets it for a calibration), give the true --rate, or --force",
                 true});
  }
  if (!rec.has(kTempColumn)) {
    if (network_reads_temp(blob)) {
      f.push_back({src + ": no temp column, but the network of " + blob_src +
                       " reads temp (nn.inputs): every corrected sample would be NaN; record the temperature "
                       "(a temp column, deg C) or use a blob whose network does not read it",
                   false});
    } else if (blob.temperature.degree > 0) {
      f.push_back({src + ": no temp column, but " + blob_src + " has temperature terms (degree " +
                       std::to_string(blob.temperature.degree) + ", reference " +
                       format_number(static_cast<double>(blob.temperature.t_ref)) +
                       " deg C): they would be held at the reference and every sample flagged; add the temp "
                       "column (deg C), or --force",
                   true});
    }
  }
  return f;
}

std::vector<std::string> pairing_notes(const Recording& rec, const Model& blob, const std::string& blob_src) {
  std::vector<std::string> notes;
  const std::string rec_id = rec.metadata_or("sensor_id", ""), blob_id = blob_sensor_id(blob);
  if (!known_id(rec_id) || !known_id(blob_id)) {
    notes.push_back("note: " + rec.source +
                    (known_id(rec_id) ? " (sensor '" + rec_id + "')" : " states no sensor_id (metadata)") +
                    " and " + blob_src +
                    (known_id(blob_id) ? " calibrates sensor '" + blob_id + "'" : " states no sensor id") +
                    ": the pairing by sensor was not checked (set sensor_id in the recording's metadata, or "
                    "--sensor-id at export)");
  }
  const bool rec_rate_known = recording_rate_hz(rec) > 0;  // a median over every step of t: once
  if (!rec_rate_known || !(blob.sample_rate_hz > 0)) {
    notes.push_back("note: " +
                    std::string(!rec_rate_known ? rec.source + " has no rate_hz and no t"
                                                : blob_src + " states no sample rate") +
                    ": the pairing by sample rate was not checked");
  }
  return notes;
}

std::vector<std::string> enforce_pairing(const Recording& rec, const Model& blob, const std::string& blob_src,
                                         bool force) {
  std::vector<std::string> forced;
  for (const PairingFault& p : pairing_faults(rec, blob, blob_src)) {
    if (!p.forceable) throw InputError(p.message);
    if (!force) throw InputError(p.message);
    forced.push_back(p.message);
  }
  return forced;
}

}  // namespace imucal::host
