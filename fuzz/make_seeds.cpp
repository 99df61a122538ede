// fuzz_seeds SOURCE_DIR OUT_DIR: the seed corpora of the fuzz targets, written at build time into
// OUT_DIR/<target>/ from the source tree (never from ../shared/data/ext):
//   blob             models/**/*.bin, and the test fixtures' blobs (tests/unit/blob_fixtures.hpp:
//                    calibration only, LSTM + dense network, + degree-2 temperature terms)
//   recording        the reader fixture in every format (tests/unit/readers_fixtures.hpp), each
//                    under a few option bytes, and models/golden/reference_input.csv
//   calibration_json models/*.cal.json (as is, and compact without 'quality'), and the fixtures'
//                    models as calibration JSON
//   model_json       models/golden/reference_model.json, models/*.cal.json (both forms), the fixtures
//                    as models
//   train_config     the example of docs/training.md and variants (imutk, angle target, lm)
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../tests/unit/blob_fixtures.hpp"
#include "../tests/unit/readers_fixtures.hpp"
#include "model/blob_file.hpp"
#include "model/calibration.hpp"
#include "model/model_json.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

std::string as_string(const std::vector<std::uint8_t>& b) { return std::string(b.begin(), b.end()); }

// The first n lines of a text: short seeds keep the fuzzer fast (every line of a file goes the
// same way through a reader).
std::string head(const std::string& text, int n) {
  std::size_t p = 0;
  for (int i = 0; i < n; ++i) {
    p = text.find('\n', p);
    if (p == std::string::npos) return text;
    ++p;
  }
  return text.substr(0, p);
}

imucal::Model with_temperature(imucal::Model m) {
  imucal::TemperatureTerms<float>& t = m.temperature;
  t.degree = 2;
  t.t_ref = 25.0f;
  t.t_min = 5.0f;
  t.t_max = 45.0f;
  for (int i = 0; i < 3; ++i) {
    t.gyro_bias[i][0] = 7e-5f;
    t.gyro_scale[i][1] = 1e-6f;
    t.accel_bias[i][0] = -2e-3f;
    t.accel_scale[i][0] = 8e-5f;
  }
  return m;
}

// The docs' example config (docs/training.md, its first ```json block).
std::string training_example(const fs::path& src) {
  const std::string md = read_bytes(src / "docs/training.md");
  const std::size_t b = md.find("```json\n");
  if (b == std::string::npos) return {};
  const std::size_t e = md.find("```", b + 8);
  return md.substr(b + 8, e - b - 8);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_seeds SOURCE_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path src = argv[1], out = argv[2];
  using namespace imucal::host;
  try {
    // Blobs.
    const imucal::Model fixtures_models[] = {fixtures::calibration_model(), fixtures::network_model(),
                                             with_temperature(fixtures::network_model()),
                                             with_temperature(fixtures::calibration_model())};
    int k = 0;
    for (const auto& m : fixtures_models)
      put(out / "blob", "fixture" + std::to_string(k++) + ".bin", as_string(encode_blob(m)));
    for (const auto& e : fs::recursive_directory_iterator(src / "models")) {
      if (e.path().extension() == ".bin")
        put(out / "blob", e.path().filename().string(), read_bytes(e.path()));
    }
    // Recordings: FORMAT byte, options byte, the file.
    for (std::size_t f = 0; f < std::size(fixtures::kFormats); ++f) {
      cli::TempDir d;
      const std::string path = fixtures::write_format(d, fixtures::kFormats[f]);
      const std::string body = path.empty() ? head(read_bytes(d / "acc.txt"), 6) + std::string(1, '\0') +
                                                  head(read_bytes(d / "gyr.txt"), 6)
                                            : head(read_bytes(path), 8);
      for (unsigned opt : {0u, 1u, 0x21u, 0x45u}) {
        std::string s(1, static_cast<char>(f));
        s += static_cast<char>(opt);
        put(out / "recording", std::string(fixtures::kFormats[f]) + "-" + std::to_string(opt), s + body);
      }
    }
    put(out / "recording", "reference_input",
        std::string("\0\0", 2) + head(read_bytes(src / "models/golden/reference_input.csv"), 8));
    // Calibration and model JSON.
    for (const auto& e : fs::directory_iterator(src / "models")) {
      const std::string n = e.path().filename().string();
      if (n.size() > 9 && n.substr(n.size() - 9) == ".cal.json") {
        put(out / "calibration_json", n, read_bytes(e.path()));
        put(out / "model_json", n, read_bytes(e.path()));
        // The same without the free-form 'quality' report (8 of its 13 kB, kept as opaque JSON), in
        // one line: it fits under scripts/fuzz.sh's -max_len, which truncates the file above.
        nlohmann::json c = nlohmann::json::parse(read_bytes(e.path()));
        c["quality"] = {{"method", c["quality"].value("method", "")}};
        const std::string stem = n.substr(0, n.size() - 9);
        put(out / "calibration_json", stem + ".compact.cal.json", c.dump());
        put(out / "model_json", stem + ".compact.cal.json", c.dump());
      }
    }
    put(out / "model_json", "reference_model.json", read_bytes(src / "models/golden/reference_model.json"));
    k = 0;
    for (const auto& m : fixtures_models) {
      put(out / "model_json", "fixture" + std::to_string(k) + ".json", model_to_json(m).dump());
      Calibration c = model_to_calibration(m);
      c.has_g_sensitivity = true;
      c.g_sensitivity(0, 1) = 1e-4;
      put(out / "calibration_json", "fixture" + std::to_string(k++) + ".json", calibration_to_json(c).dump());
    }
    // Training configs.
    const std::string ex = training_example(src);
    if (ex.empty()) throw std::runtime_error("docs/training.md has no ```json block");
    put(out / "train_config", "docs_example.json", ex);
    nlohmann::json j = nlohmann::json::parse(ex);
    j["data"] = {{"format", "imutk"},
                 {"train", {{{"acc", "a.txt"}, {"gyro", "g.txt"}}}},
                 {"gyro_units", "counts"},
                 {"accel_counts_per_g", 16384},
                 {"rate_hz", 100}};
    put(out / "train_config", "imutk.json", j.dump());
    j = nlohmann::json::parse(ex);
    j["target"] = {{"kind", "angle"}, {"column", "true_heading"}, {"axis", "gz"},
                   {"mask", "still"}, {"still_threshold", 1e-3},  {"mask_margin", 3}};
    j["model"]["outputs"] = {"gz"};
    j["model"]["layers"] = {{{"type", "dense"}, {"out", 8}, {"activation", "tanh"}, {"dropout", 0.1}},
                            {{"type", "dense"}, {"out", 1}}};
    j["training"] = {{"optimizer", "lm"},     {"mu", 1e-3},       {"mu_dec", 0.1},
                     {"mu_inc", 10},          {"mu_max", 1e10},   {"split", {0.6, 0.2, 0.2}},
                     {"split_blocks", 4},     {"shuffle", false}, {"warmup", 5},
                     {"init_from", "m.json"}, {"log", "x.csv"},   {"rate_hz", 200}};
    put(out / "train_config", "angle_lm.json", j.dump());
    j = nlohmann::json::parse(ex);
    j["data"]["format"] = "column";
    j["data"]["column_names"] = {"t", "gx", "gy", "gz", "ax", "ay", "az", "-"};
    j["training"]["stateful"] = true;
    j["training"]["seed"] = 18446744073709551615ull;
    j["training"]["gradient_threshold"] = 1.0;
    j["training"]["l2_regularization"] = 1e-4;
    j["training"]["validation_patience"] = 0;
    put(out / "train_config", "column_stateful.json", j.dump());
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
