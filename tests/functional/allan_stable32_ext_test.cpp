// `imucal allan` against Stable32 1.60 on its sample file PHASE.DAT (../shared/data/ext/
// allan-phasedat): every deviation, on the all-tau and the octave grid, must give the same
// averaging factors, the same number of terms and the same deviation to 1e-4 relative
// (Stable32 prints 5 significant digits).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct RefRow {
  long af;
  double tau;
  long n;
  double sigma;
};

std::vector<RefRow> read_reference(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<RefRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    RefRow r{};
    double alpha, lo, hi;
    ss >> r.af >> r.tau >> r.n >> alpha >> lo >> r.sigma >> hi;
    REQUIRE(!ss.fail());
    rows.push_back(r);
  }
  return rows;
}

nlohmann::json run_allan(const std::string& dev, const std::string& grid) {
  const std::string out = "allan_stable32_" + dev + "_" + grid + ".json";
  const std::string cmd = std::string(IMUCAL_BINARY) + " allan --format column -i '" + IMUCAL_EXT_DATA +
                          "/allan-phasedat/PHASE.DAT' --data-type angle --tau0 1" + " --taus " + grid +
                          " --deviation " + dev + " -o " + out;
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  nlohmann::json j = nlohmann::json::parse(in);
  std::remove(out.c_str());
  return j;
}

}  // namespace

TEST_CASE("allan reproduces Stable32 on PHASE.DAT for every deviation and grid", "[allan][ext]") {
  const char* devs[] = {"adev", "oadev", "mdev", "hdev", "ohdev", "tdev", "totdev"};
  for (const char* dev : devs) {
    for (const std::string grid : {"all", "octave"}) {
      const std::string ref_path = std::string(IMUCAL_EXT_DATA) + "/allan-phasedat/phase_dat_" + dev +
                                   (grid == "octave" ? "_octave" : "") + ".txt";
      const std::vector<RefRow> ref = read_reference(ref_path);
      const nlohmann::json j = run_allan(dev, grid);
      const nlohmann::json& ax = j.at("axes").at("value");
      const auto& tau = ax.at("tau");
      const auto& val = ax.at(dev);
      const auto& n = ax.at("n");
      INFO(dev << " " << grid);
      REQUIRE(tau.size() == ref.size());
      double max_rel = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        INFO("AF " << ref[i].af);
        CHECK(tau[i].get<double>() == Approx(ref[i].tau));
        CHECK(n[i].get<long>() == ref[i].n);
        const double rel = std::abs(val[i].get<double>() / ref[i].sigma - 1.0);
        max_rel = std::max(max_rel, rel);
        CHECK(rel < 1e-4);
      }
      std::printf("stable32 %-7s %-6s %3zu taus  max relative error %.2e\n", dev, grid.c_str(), ref.size(),
                  max_rel);
    }
  }
}
