// Format freeze: the version-1 encoding of two fixed models is byte-compared with the blobs
// committed in models/golden/. Any change to the byte layout fails here and must come with a
// format version bump. To regenerate after a deliberate bump: IMUCAL_UPDATE_GOLDEN=1 <this test>.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "blob_fixtures.hpp"

namespace {

std::string golden_path(const std::string& name) {
  return std::string(IMUCAL_SOURCE_DIR) + "/models/golden/" + name;
}

void check_frozen(const imucal::Model& m, const std::string& name) {
  const auto bytes = fixtures::encode(m);
  REQUIRE_FALSE(bytes.empty());
  const std::string path = golden_path(name);
  if (std::getenv("IMUCAL_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  const std::vector<std::uint8_t> frozen((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  INFO(name << ": the blob encoding changed; that needs a format version bump");
  REQUIRE(bytes == frozen);
}

}  // namespace

TEST_CASE("the version-1 byte layout is frozen", "[blob][freeze]") {
  check_frozen(fixtures::calibration_model(), "format_v1_calibration.bin");
  check_frozen(fixtures::network_model(), "format_v1_network.bin");
}
