// The hand-written reference model (models/golden/reference_model.json: PyTorch layout, Eq. 2.14
// + LSTM 6->16 + dense 16->3, residual; scripts/make_golden_nn.py) through `imucal export` and
// `imucal apply`, against (a) a long-double reference written here straight from the PyTorch
// equations, and (b) the checked-in golden vector models/golden/reference_output.csv (float64,
// pure Python). Every one of the 2000 steps, every channel, 1e-5 relative to the size of the
// output's summands (|corrected| + |network residual|: an output that is a difference of nearly
// equal terms is held to the terms' rounding, not to its own tiny magnitude).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

using nlohmann::json;
using LD = long double;

namespace {

const std::string kGolden = std::string(IMUCAL_SOURCE_DIR) + "/models/golden/";

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int col(const std::string& n) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return static_cast<int>(i);
    }
    FAIL("no column " << n);
    return -1;
  }
};

Table read_table(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  Table t;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (t.names.empty()) {
      t.names = cells;
      continue;
    }
    std::vector<double> v;
    for (const auto& c : cells) v.push_back(c.empty() ? NAN : std::strtod(c.c_str(), nullptr));
    t.rows.push_back(v);
  }
  return t;
}

std::vector<LD> vec(const json& j) {
  std::vector<LD> v;
  for (const auto& x : j) v.push_back(x.get<double>());
  return v;
}
std::vector<std::vector<LD>> mat(const json& j) {
  std::vector<std::vector<LD>> m;
  for (const auto& r : j) m.push_back(vec(r));
  return m;
}

// measured = M true + b  =>  true = M^-1 (measured - b), solved by Cramer's rule in long double.
std::vector<LD> solve3(const std::vector<std::vector<LD>>& m, const std::vector<LD>& b, const LD meas[3]) {
  const LD d[3] = {meas[0] - b[0], meas[1] - b[1], meas[2] - b[2]};
  auto det = [](LD a, LD b_, LD c, LD d_, LD e, LD f, LD g, LD h, LD i) {
    return a * (e * i - f * h) - b_ * (d_ * i - f * g) + c * (d_ * h - e * g);
  };
  const LD D = det(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
  std::vector<LD> x(3);
  x[0] = det(d[0], m[0][1], m[0][2], d[1], m[1][1], m[1][2], d[2], m[2][1], m[2][2]) / D;
  x[1] = det(m[0][0], d[0], m[0][2], m[1][0], d[1], m[1][2], m[2][0], d[2], m[2][2]) / D;
  x[2] = det(m[0][0], m[0][1], d[0], m[1][0], m[1][1], d[1], m[2][0], m[2][1], d[2]) / D;
  return x;
}

// The independent reference: the model JSON read here, the PyTorch equations written out. scale:
// per step and channel, |corrected| + |residual| (an output channel in residual mode), else |value|.
std::vector<std::vector<LD>> reference(const json& model, const Table& in,
                                       std::vector<std::vector<LD>>& scale) {
  const json& nn = model["nn"];
  const auto gm = mat(model["gyro"]["matrix"]), am = mat(model["accel"]["matrix"]);
  const auto gb = vec(model["gyro"]["bias"]), ab = vec(model["accel"]["bias"]);
  const auto imean = vec(nn["input_mean"]), istd = vec(nn["input_std"]);
  const auto omean = vec(nn["output_mean"]), ostd = vec(nn["output_std"]);
  const json& L0 = nn["layers"][0];
  const json& L1 = nn["layers"][1];
  REQUIRE(L0["type"] == "lstm");
  REQUIRE(L1["type"] == "dense");
  REQUIRE(L1["activation"] == "none");
  const auto wih = mat(L0["weight_ih"]), whh = mat(L0["weight_hh"]);
  const auto bih = vec(L0["bias_ih"]), bhh = vec(L0["bias_hh"]);
  const auto dw = mat(L1["weight"]);
  const auto db = vec(L1["bias"]);
  const std::size_t H = L0["hidden_size"].get<std::size_t>(), I = L0["input_size"].get<std::size_t>();
  const char* names[7] = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};
  std::vector<int> inputs;
  for (const auto& n : nn["inputs"]) {
    for (int c = 0; c < 7; ++c) {
      if (n == names[c]) inputs.push_back(c);
    }
  }
  std::vector<int> outputs;
  for (const auto& n : nn["outputs"]) {
    for (int c = 0; c < 6; ++c) {
      if (n == names[c]) outputs.push_back(c);
    }
  }
  REQUIRE(inputs.size() == I);
  auto sig = [](LD v) { return 1.0L / (1.0L + std::exp(-v)); };
  std::vector<LD> h(H, 0), c(H, 0);
  std::vector<std::vector<LD>> out;
  const int cg = in.col("gx"), ca = in.col("ax"), ct = in.col("temp");
  for (const auto& row : in.rows) {
    const LD g[3] = {row[cg], row[cg + 1], row[cg + 2]}, a[3] = {row[ca], row[ca + 1], row[ca + 2]};
    const auto acc = solve3(am, ab, a);
    const auto gyr = solve3(gm, gb, g);
    std::vector<LD> s = {gyr[0], gyr[1], gyr[2], acc[0], acc[1], acc[2], static_cast<LD>(row[ct])};
    std::vector<LD> u(I);
    for (std::size_t k = 0; k < I; ++k) u[k] = (s[inputs[k]] - imean[k]) / istd[k];
    std::vector<LD> z(4 * H);
    for (std::size_t r = 0; r < 4 * H; ++r) {
      z[r] = bih[r] + bhh[r];
      for (std::size_t k = 0; k < I; ++k) z[r] += wih[r][k] * u[k];
      for (std::size_t k = 0; k < H; ++k) z[r] += whh[r][k] * h[k];
    }
    for (std::size_t j = 0; j < H; ++j) {
      const LD ig = sig(z[j]), fg = sig(z[H + j]), gg = std::tanh(z[2 * H + j]), og = sig(z[3 * H + j]);
      c[j] = fg * c[j] + ig * gg;
      h[j] = og * std::tanh(c[j]);
    }
    std::vector<LD> sc(6);
    for (int k = 0; k < 6; ++k) sc[k] = std::fabs(s[k]);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
      LD y = db[o];
      for (std::size_t k = 0; k < H; ++k) y += dw[o][k] * h[k];
      y = y * ostd[o] + omean[o];
      const bool residual = nn["mode"] == "residual";
      sc[outputs[o]] = residual ? std::fabs(s[outputs[o]]) + std::fabs(y) : std::fabs(y);
      s[outputs[o]] = residual ? s[outputs[o]] + y : y;
    }
    scale.push_back(sc);
    s.pop_back();
    out.push_back(s);
  }
  return out;
}

// |a - ref| relative to the summands' size (>= |ref|).
double rel(LD a, LD ref, LD scale) {
  return static_cast<double>(std::fabs(a - ref) / std::max(std::fabs(ref), scale));
}

}  // namespace

TEST_CASE("reference model: export + apply match an independent reference and the golden vector",
          "[cli][nn][golden]") {
  cli::TempDir d;
  const std::string model_path = kGolden + "reference_model.json";
  const std::string input_path = kGolden + "reference_input.csv";
  auto r = cli::run(
      "export -i '" + model_path + "' -o '" + d / "ref.bin" + "' --c-array imucal_reference_model_blob", d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  // The checked-in blob and C array (linked by the firmware) are what export writes today.
  REQUIRE(cli::slurp(d / "ref.bin") == cli::slurp(kGolden + "reference_model.bin"));
  REQUIRE(cli::slurp(d / "imucal_reference_model_blob.c") ==
          cli::slurp(kGolden + "imucal_reference_model_blob.c"));
  REQUIRE(cli::slurp(d / "imucal_reference_model_blob.h") ==
          cli::slurp(kGolden + "imucal_reference_model_blob.h"));
  r = cli::run("apply --model '" + d / "ref.bin" + "' -i '" + input_path + "' -o '" + d / "out.csv" + "'", d);
  INFO(r.err);
  REQUIRE(r.status == 0);

  std::ifstream mf(model_path);
  const json model = json::parse(mf);
  const Table in = read_table(input_path);
  const Table out = read_table(d / "out.csv");
  const Table golden = read_table(kGolden + "reference_output.csv");
  REQUIRE(in.rows.size() >= 1000);
  REQUIRE(out.rows.size() == in.rows.size());
  REQUIRE(golden.rows.size() == in.rows.size());
  std::vector<std::vector<LD>> scale;
  const auto ref = reference(model, in, scale);

  const char* names[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
  double worst_apply = 0, worst_golden = 0, worst_apply_golden = 0;
  const int status = out.col("status");
  for (std::size_t n = 0; n < in.rows.size(); ++n) {
    REQUIRE(out.rows[n][status] == 0);
    for (int k = 0; k < 6; ++k) {
      const LD a = out.rows[n][out.col(names[k])];
      const LD g = golden.rows[n][golden.col(names[k])];
      worst_apply = std::max(worst_apply, rel(a, ref[n][k], scale[n][k]));
      worst_golden = std::max(worst_golden, rel(g, ref[n][k], 0.0L));  // plain relative
      worst_apply_golden = std::max(worst_apply_golden, rel(a, g, scale[n][k]));
    }
  }
  WARN("reference model, 2000 steps: apply (float32) vs long double "
       << worst_apply << ", golden (float64) vs long double " << worst_golden << ", apply vs golden "
       << worst_apply_golden);
  CHECK(worst_apply <= 1e-5);
  CHECK(worst_apply_golden <= 1e-5);
  CHECK(worst_golden <= 1e-12);  // two double-or-better implementations of the same equations
}
