// `imucal allan` on a real 10 MHz OCXO record (../shared/data/ext/allan-ocxo: 19,982 one-second
// frequency readings; y = (f - 1e7) / 1e7 by --offset 1e7 --scale 1e-7, rate data). Checks the
// term counts and OADEV against a direct evaluation from the frequency averages (the textbook
// form, O(M m) per tau, no phase and no running sums), and that ADEV/MDEV/HDEV/TOTDEV run.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::vector<long double> read_fractional_frequency() {
  std::ifstream in(std::string(IMUCAL_EXT_DATA) + "/allan-ocxo/ocxo_frequency.txt");
  REQUIRE(in.good());
  std::vector<long double> y;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    y.push_back((std::stold(line) - 1e7L) / 1e7L);
  }
  return y;
}

// sigma^2 = sum_j (ybar_{j+m} - ybar_j)^2 / (2 (M - 2m + 1)), ybar_j the mean of y[j..j+m-1].
double oadev_direct(const std::vector<long double>& y, std::size_t m) {
  const std::size_t M = y.size();
  std::vector<long double> avg(M - m + 1);
  for (std::size_t j = 0; j + m <= M; ++j) {
    long double s = 0;
    for (std::size_t i = 0; i < m; ++i) s += y[j + i];
    avg[j] = s / m;
  }
  long double acc = 0;
  const std::size_t terms = M - 2 * m + 1;
  for (std::size_t j = 0; j < terms; ++j) acc += (avg[j + m] - avg[j]) * (avg[j + m] - avg[j]);
  return static_cast<double>(std::sqrt(acc / (2.0L * terms)));
}

}  // namespace

TEST_CASE("allan runs the OCXO frequency record and agrees with the direct OADEV", "[allan][ext]") {
  const std::string out = "allan_ocxo.json";
  const std::string cmd = std::string(IMUCAL_BINARY) + " allan --format column -i '" + IMUCAL_EXT_DATA +
                          "/allan-ocxo/ocxo_frequency.txt' --tau0 1" +
                          " --offset 1e7 --scale 1e-7 --taus octave --deviation oadev --deviation adev" +
                          " --deviation mdev --deviation hdev --deviation totdev -o " + out;
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::remove(out.c_str());
  const std::vector<long double> y = read_fractional_frequency();
  REQUIRE(y.size() == 19982);
  const auto& ax = j.at("axes").at("value");
  const auto& tau = ax.at("tau");
  REQUIRE(tau.size() == 14);  // m = 1 .. 8192 < 19982/2 (totdev); oadev stops below 19982/4
  double max_rel = 0.0;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const auto m = static_cast<std::size_t>(tau[i].get<double>());
    INFO("m = " << m);
    if (ax.at("oadev")[i].is_null()) {
      CHECK(m >= 19982 / 4);
      continue;
    }
    CHECK(ax.at("n")[i].get<std::size_t>() == 19983 - 2 * m);
    CHECK(ax.at("n_totdev")[i].get<std::size_t>() == 19981);
    const double direct = oadev_direct(y, m);
    const double rel = std::abs(ax.at("oadev")[i].get<double>() / direct - 1.0);
    max_rel = std::max(max_rel, rel);
    CHECK(rel < 1e-9);
    for (const char* d : {"adev", "mdev", "hdev", "totdev"}) {
      if (!ax.at(d)[i].is_null()) CHECK(ax.at(d)[i].get<double>() > 0.0);
    }
  }
  // A 10 MHz OCXO: short-term fractional stability of order 1e-11 .. 1e-12 at 1 s.
  CHECK(ax.at("oadev")[0].get<double>() > 1e-13);
  CHECK(ax.at("oadev")[0].get<double>() < 1e-9);
  std::printf("ocxo: oadev(1 s) = %.4e, max relative difference to the direct form %.2e\n",
              ax.at("oadev")[0].get<double>(), max_rel);
}
