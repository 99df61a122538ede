// The A/B slots (imucal/slots.h) on the simulated flash of sim_flash.hpp: the slot layout byte by
// byte (an outside contract), each per-slot state the boot reports and the fallback it takes, the
// identity runtime (outputs = inputs, IMUCAL_SAMPLE_UNCALIBRATED), the writer's choice of slot
// and its refusals, the C and C++ entry points agreeing, and the simulator's own NOR rules.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "imucal/byte_io.hpp"
#include "imucal/crc32.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/slots.hpp"
#include "sim_flash.hpp"
#include "slot_fixtures.hpp"

namespace {

using slotfix::Fingerprint;

struct Bench {
  simflash::SimFlash flash;
  imucal_flash_t dev{};
  imucal_slots_t slots{};
  std::unique_ptr<slotfix::TestRuntime> holder = slotfix::make_runtime();
  imucal::Runtime* rt = &holder->rt;
  std::vector<std::uint8_t> scratch = std::vector<std::uint8_t>(16384);

  Bench(std::uint32_t page = 256, std::uint32_t write = 1, std::uint8_t erased = 0xFF,
        std::uint32_t slot = 8192, bool mapped = false)
      : flash(2 * slot, page, write, erased) {
    dev = flash.device(mapped);
    slots.flash = &dev;
    slots.slot_offset[0] = 0;
    slots.slot_offset[1] = slot;
    slots.slot_size = slot;
  }
  imucal_boot_result_t boot(const char* id = slotfix::kSensor) {
    imucal_boot_result_t r{};
    REQUIRE(imucal::boot_from_slots(slots, id, *rt, scratch.data(), scratch.size(), r) == IMUCAL_OK);
    return r;
  }
  imucal_boot_source_t write(imucal_boot_source_t in_use, const std::vector<std::uint8_t>& blob) {
    imucal_boot_source_t written = IMUCAL_BOOT_NONE;
    REQUIRE(imucal_slot_write(&slots, in_use, blob.data(), blob.size(), &written) == IMUCAL_SLOT_WRITE_OK);
    REQUIRE(flash.violations.empty());
    return written;
  }
  std::uint8_t* slot_bytes(int index) { return flash.mem.data() + slots.slot_offset[index]; }
};

const std::vector<std::uint8_t>& cal() {
  static const auto b = slotfix::read_model("models/xsens-mti-g-710-default.bin");
  return b;
}
const std::vector<std::uint8_t>& ref() {
  static const auto b =
      slotfix::with_sensor_id(slotfix::read_model("models/golden/reference_model.bin"), slotfix::kSensor);
  return b;
}

}  // namespace

TEST_CASE("slot layout: header, commit marker and payload at the documented offsets", "[slots]") {
  for (std::uint32_t w : {1u, 8u, 16u, 64u}) {
    Bench b(256, w);
    REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
    const std::uint8_t* s = b.slot_bytes(0);
    const std::uint32_t marker = w <= 32 ? 32 : 64, payload = imucal_slot_payload_offset(w);
    CHECK(payload == (w <= 8 ? 40u : w == 16 ? 48u : 128u));
    CHECK(std::memcmp(s, "IMSL", 4) == 0);
    CHECK(imucal::read_u16_le(s + 4) == 1);
    CHECK(imucal::read_u16_le(s + 6) == 32);
    CHECK(imucal::read_u32_le(s + 8) == 1);  // first sequence number
    CHECK(imucal::read_u32_le(s + 12) == cal().size());
    CHECK(imucal::read_u32_le(s + 16) == imucal::crc32(cal().data(), cal().size()));
    CHECK(imucal::read_u32_le(s + 20) == 0);
    CHECK(imucal::read_u32_le(s + 24) == 0);
    CHECK(imucal::read_u32_le(s + 28) == imucal::crc32(s, 28));
    CHECK(std::memcmp(s + marker, "IMCOMMIT", 8) == 0);
    CHECK(std::memcmp(s + payload, cal().data(), cal().size()) == 0);
    for (std::uint32_t i = 32; i < marker; ++i) CHECK(s[i] == 0xFF);  // header unit's padding
    CHECK(s[payload + cal().size()] == 0xFF);
  }
  CHECK(imucal_slot_payload_offset(3) == 0);
  CHECK(imucal_slot_payload_offset(128) == 0);
}

TEST_CASE("empty flash boots identity: outputs = inputs, every sample flagged uncalibrated", "[slots]") {
  Bench b;
  const imucal_boot_result_t r = b.boot();
  CHECK(r.source == IMUCAL_BOOT_NONE);
  CHECK(r.slot[0].state == IMUCAL_SLOT_EMPTY);
  CHECK(r.slot[1].state == IMUCAL_SLOT_EMPTY);
  CHECK_FALSE(b.rt->loaded());
  CHECK(b.rt->identity());
  for (int i = 0; i < 5; ++i) {
    const imucal::ImuSample in = slotfix::probe_sample(i);
    imucal::CorrectedSample out{};
    CHECK(b.rt->correct(in, out) == IMUCAL_SAMPLE_UNCALIBRATED);
    for (int a = 0; a < 3; ++a) {
      CHECK(out.gyro[a] == in.gyro[a]);
      CHECK(out.accel[a] == in.accel[a]);
    }
  }
  imucal::ImuSample bad = slotfix::probe_sample(1);
  bad.gyro[2] = std::numeric_limits<float>::quiet_NaN();
  imucal::CorrectedSample out{};
  CHECK(b.rt->correct(bad, out) == (IMUCAL_SAMPLE_UNCALIBRATED | IMUCAL_SAMPLE_GYRO_NON_FINITE));
  // A blob loaded afterwards ends identity.
  REQUIRE(b.rt->load(cal().data(), cal().size()) == IMUCAL_OK);
  CHECK_FALSE(b.rt->identity());
  CHECK((b.rt->correct(slotfix::probe_sample(0), out) & IMUCAL_SAMPLE_UNCALIBRATED) == 0u);
}

TEST_CASE("boot takes the newest valid slot and reports the other", "[slots]") {
  Bench b;
  REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
  imucal_boot_result_t r = b.boot();
  CHECK(r.source == IMUCAL_BOOT_SLOT_A);
  CHECK(r.slot[0].state == IMUCAL_SLOT_IN_USE);
  CHECK(r.slot[0].sequence == 1);
  CHECK(r.slot[1].state == IMUCAL_SLOT_EMPTY);
  CHECK(slotfix::fingerprint(*b.rt) == slotfix::fingerprint_of(cal()));

  REQUIRE(b.write(r.source, ref()) == IMUCAL_BOOT_SLOT_B);
  r = b.boot();
  CHECK(r.source == IMUCAL_BOOT_SLOT_B);
  CHECK(r.slot[1].state == IMUCAL_SLOT_IN_USE);
  CHECK(r.slot[1].sequence == 2);
  CHECK(r.slot[1].payload_size == ref().size());
  CHECK(r.slot[0].state == IMUCAL_SLOT_OLDER);
  CHECK(slotfix::fingerprint(*b.rt) == slotfix::fingerprint_of(ref()));

  REQUIRE(b.write(r.source, slotfix::other_calibration()) == IMUCAL_BOOT_SLOT_A);
  r = b.boot();
  CHECK(r.source == IMUCAL_BOOT_SLOT_A);
  CHECK(r.slot[0].sequence == 3);
  CHECK(r.slot[1].state == IMUCAL_SLOT_OLDER);
}

TEST_CASE("each refusal falls back to the other slot and names its reason", "[slots]") {
  Bench b;
  REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
  const Fingerprint old_fp = slotfix::fingerprint_of(cal());

  struct Case {
    const char* what;
    imucal_slot_state_t state;
  };
  auto check_fallback = [&](const Case& c, imucal_status_t blob_status = IMUCAL_OK) {
    INFO(c.what);
    const imucal_boot_result_t r = b.boot();
    CHECK(r.source == IMUCAL_BOOT_SLOT_A);
    CHECK(r.slot[0].state == IMUCAL_SLOT_IN_USE);
    CHECK(r.slot[1].state == c.state);
    CHECK(r.slot[1].blob_status == blob_status);
    CHECK(slotfix::fingerprint(*b.rt) == old_fp);
  };

  SECTION("payload bit flipped in flash after the commit") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    b.slot_bytes(1)[40 + 1000] ^= 0x04u;
    check_fallback({"payload CRC", IMUCAL_SLOT_BAD_PAYLOAD});
  }
  SECTION("header bit flipped") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    b.slot_bytes(1)[9] ^= 0x01u;  // sequence
    check_fallback({"header CRC", IMUCAL_SLOT_BAD_HEADER});
  }
  SECTION("commit marker never written") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    std::memset(b.slot_bytes(1) + 32, 0xFF, 8);
    check_fallback({"uncommitted", IMUCAL_SLOT_UNCOMMITTED});
  }
  SECTION("payload size beyond the slot (header re-sealed)") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    std::uint8_t* h = b.slot_bytes(1);
    imucal::write_u32_le(h + 12, 8192u - 39u);
    imucal::write_u32_le(h + 28, imucal::crc32(h, 28));
    check_fallback({"size", IMUCAL_SLOT_BAD_SIZE});
  }
  SECTION("blob for another sensor") {
    b.write(IMUCAL_BOOT_SLOT_A, slotfix::read_model("models/golden/reference_model.bin"));
    check_fallback({"sensor", IMUCAL_SLOT_SENSOR_MISMATCH});
  }
  SECTION("blob corrupted before the slot CRC was computed: the loader refuses it") {
    b.write(IMUCAL_BOOT_SLOT_A, slotfix::corrupted(ref()));
    check_fallback({"refused", IMUCAL_SLOT_BLOB_REFUSED}, IMUCAL_ERR_PAYLOAD_CRC);
  }
  SECTION("blob larger than the scratch buffer") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    b.scratch.resize(1024);
    check_fallback({"scratch", IMUCAL_SLOT_SCRATCH_SMALL});
  }
  SECTION("both slots unusable: identity, and both reasons") {
    b.write(IMUCAL_BOOT_SLOT_A, slotfix::read_model("models/golden/reference_model.bin"));
    b.slot_bytes(0)[40 + 100] ^= 0x80u;
    const imucal_boot_result_t r = b.boot();
    CHECK(r.source == IMUCAL_BOOT_NONE);
    CHECK(r.slot[0].state == IMUCAL_SLOT_BAD_PAYLOAD);
    CHECK(r.slot[1].state == IMUCAL_SLOT_SENSOR_MISMATCH);
    CHECK(slotfix::fingerprint(*b.rt) == slotfix::fingerprint_of({}));
  }
  SECTION("another sensor id expected: both slots are for someone else") {
    b.write(IMUCAL_BOOT_SLOT_A, ref());
    const imucal_boot_result_t r = b.boot("mpu6050-0001");
    CHECK(r.source == IMUCAL_BOOT_NONE);
    CHECK(r.slot[0].state == IMUCAL_SLOT_SENSOR_MISMATCH);
    CHECK(r.slot[1].state == IMUCAL_SLOT_SENSOR_MISMATCH);
    CHECK(b.rt->identity());
  }
  SECTION("an id that is a prefix of the blob's does not match") {
    const imucal_boot_result_t r = b.boot("xsens-mti-g-71");
    CHECK(r.source == IMUCAL_BOOT_NONE);
    CHECK(r.slot[0].state == IMUCAL_SLOT_SENSOR_MISMATCH);
  }
}

TEST_CASE("the writer never touches the slot in use, even when the other slot is newer", "[slots]") {
  Bench b;
  REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
  // B gets a newer blob for another sensor: boot stays on A.
  REQUIRE(b.write(IMUCAL_BOOT_SLOT_A, slotfix::read_model("models/golden/reference_model.bin")) ==
          IMUCAL_BOOT_SLOT_B);
  imucal_boot_result_t r = b.boot();
  REQUIRE(r.source == IMUCAL_BOOT_SLOT_A);
  const std::vector<std::uint8_t> slot_a(b.slot_bytes(0), b.slot_bytes(0) + 8192);
  REQUIRE(b.write(r.source, ref()) == IMUCAL_BOOT_SLOT_B);  // not the older A
  CHECK(std::equal(slot_a.begin(), slot_a.end(), b.slot_bytes(0)));
  r = b.boot();
  CHECK(r.source == IMUCAL_BOOT_SLOT_B);
  CHECK(r.slot[1].sequence == 3);  // newest header (2) + 1
}

TEST_CASE("writer refusals leave the flash as it was", "[slots]") {
  Bench b;
  REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
  const std::vector<std::uint8_t> before = b.flash.mem;
  std::vector<std::uint8_t> big(8192 - 40 + 1, 0x5A);
  CHECK(imucal_slot_write(&b.slots, IMUCAL_BOOT_SLOT_A, big.data(), big.size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_SIZE);
  CHECK(imucal_slot_write(&b.slots, IMUCAL_BOOT_SLOT_A, cal().data(), 0, nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_SIZE);
  CHECK(imucal_slot_write(&b.slots, IMUCAL_BOOT_SLOT_A, nullptr, 10, nullptr) == IMUCAL_SLOT_WRITE_ERR_NULL);
  CHECK(imucal_slot_write(&b.slots, static_cast<imucal_boot_source_t>(7), cal().data(), cal().size(),
                          nullptr) == IMUCAL_SLOT_WRITE_ERR_IN_USE);
  imucal_slots_t bad = b.slots;
  bad.slot_offset[1] = 4096;  // overlaps A
  CHECK(imucal_slot_write(&bad, IMUCAL_BOOT_SLOT_A, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_LAYOUT);
  bad = b.slots;
  bad.slot_offset[1] = 8192 + 100;  // not page-aligned
  CHECK(imucal_slot_write(&bad, IMUCAL_BOOT_SLOT_A, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_LAYOUT);
  imucal_flash_t dev3 = b.dev;
  dev3.write_size = 3;
  bad = b.slots;
  bad.flash = &dev3;
  CHECK(imucal_slot_write(&bad, IMUCAL_BOOT_SLOT_A, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_LAYOUT);
  // A bad geometry at boot: identity and BAD_VALUE.
  imucal_boot_result_t r{};
  CHECK(imucal::boot_from_slots(bad, slotfix::kSensor, *b.rt, b.scratch.data(), b.scratch.size(), r) ==
        IMUCAL_ERR_BAD_VALUE);
  CHECK(r.source == IMUCAL_BOOT_NONE);
  CHECK(b.rt->identity());
  // Sequence numbers exhausted.
  std::uint8_t* h = b.slot_bytes(0);
  imucal::write_u32_le(h + 8, 0xFFFFFFFEu);
  imucal::write_u32_le(h + 28, imucal::crc32(h, 28));
  const std::vector<std::uint8_t> exhausted = b.flash.mem;
  CHECK(imucal_slot_write(&b.slots, IMUCAL_BOOT_SLOT_A, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_SEQUENCE);
  CHECK(b.flash.mem == exhausted);
  imucal::write_u32_le(h + 8, 1u);
  imucal::write_u32_le(h + 28, imucal::crc32(h, 28));
  CHECK(b.flash.mem == before);
}

TEST_CASE("a flash that fails to erase or program is reported, not committed", "[slots]") {
  Bench b;
  REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
  imucal_flash_t stuck = b.dev;  // erase reports success but does nothing
  stuck.erase_page = [](void*, std::uint32_t) { return 0; };
  imucal_slots_t s = b.slots;
  s.flash = &stuck;
  REQUIRE(imucal_slot_write(&s, IMUCAL_BOOT_NONE, ref().data(), ref().size(), nullptr) ==
          IMUCAL_SLOT_WRITE_OK);  // B was empty: an erase that does nothing is harmless
  const imucal_boot_result_t r = b.boot();
  REQUIRE(r.source == IMUCAL_BOOT_SLOT_B);
  CHECK(imucal_slot_write(&s, IMUCAL_BOOT_SLOT_B, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_VERIFY);  // A still holds the old blob: caught before programming
  imucal_flash_t failing = b.dev;
  failing.program = [](void*, std::uint32_t, const std::uint8_t*, std::uint32_t) { return -5; };
  s.flash = &failing;
  CHECK(imucal_slot_write(&s, IMUCAL_BOOT_SLOT_B, cal().data(), cal().size(), nullptr) ==
        IMUCAL_SLOT_WRITE_ERR_FLASH);
  const imucal_boot_result_t r2 = b.boot();
  CHECK(r2.source == IMUCAL_BOOT_SLOT_B);
  CHECK(r2.slot[0].state == IMUCAL_SLOT_EMPTY);  // A erased, nothing programmed
}

TEST_CASE("mapped flash, 0x00-erased flash and the C API give the same boot", "[slots]") {
  for (int variant = 0; variant < 3; ++variant) {
    INFO("variant " << variant);
    Bench b(512, 16, variant == 2 ? 0x00 : 0xFF, 8192, variant == 1);
    REQUIRE(b.write(IMUCAL_BOOT_NONE, cal()) == IMUCAL_BOOT_SLOT_A);
    REQUIRE(b.write(IMUCAL_BOOT_SLOT_A, ref()) == IMUCAL_BOOT_SLOT_B);
    if (variant == 1) b.scratch.clear();  // mapped: no scratch needed
    const imucal_boot_result_t r = b.boot();
    CHECK(r.source == IMUCAL_BOOT_SLOT_B);
    CHECK(slotfix::fingerprint(*b.rt) == slotfix::fingerprint_of(ref()));

    static imucal_runtime_t c_rt;
    slotfix::init_c_runtime(&c_rt);
    imucal_boot_result_t rc{};
    REQUIRE(imucal_slots_boot(&b.slots, slotfix::kSensor, &c_rt, b.scratch.data(), b.scratch.size(), &rc) ==
            IMUCAL_OK);
    CHECK(rc.source == r.source);
    CHECK(rc.slot[0].state == r.slot[0].state);
    CHECK(rc.slot[1].sequence == r.slot[1].sequence);
    const imucal::ImuSample in = slotfix::probe_sample(3);
    float g[3], a[3];
    imucal::CorrectedSample out{};
    b.rt->reset();
    const std::uint32_t f_cpp = b.rt->correct(in, out);
    const std::uint32_t f_c = imucal_correct(&c_rt, in.gyro, in.accel, in.temp, g, a);
    CHECK(f_c == f_cpp);
    for (int i = 0; i < 3; ++i) {
      CHECK(g[i] == out.gyro[i]);
      CHECK(a[i] == out.accel[i]);
    }
  }
  static imucal_runtime_t c_rt;
  slotfix::init_c_runtime(&c_rt);
  imucal_boot_result_t rc{};
  CHECK(imucal_slots_boot(nullptr, slotfix::kSensor, &c_rt, nullptr, 0, &rc) == IMUCAL_ERR_BAD_VALUE);
  CHECK(rc.source == IMUCAL_BOOT_NONE);
  CHECK(imucal_slots_boot(nullptr, nullptr, &c_rt, nullptr, 0, &rc) == IMUCAL_ERR_NULL);
  float g[3], a[3];
  const float gi[3] = {0.1f, 0.2f, 0.3f}, ai[3] = {1, 2, 9.8f};
  CHECK(imucal_correct(&c_rt, gi, ai, 20.0f, g, a) == IMUCAL_SAMPLE_UNCALIBRATED);
  CHECK(g[1] == 0.2f);
  CHECK(a[2] == 9.8f);
  CHECK(imucal_load_identity(nullptr) == IMUCAL_ERR_NULL);
  CHECK(std::string(imucal_slot_state_name(IMUCAL_SLOT_SENSOR_MISMATCH)) == "blob for another sensor");
  CHECK(std::string(imucal_boot_source_name(static_cast<imucal_boot_source_t>(9))) == "unknown boot source");
  // Values a C caller may pass beyond the enumerators (run under UBSan: no enum load of them).
  CHECK(std::string(imucal_slot_state_name(static_cast<imucal_slot_state_t>(99))) == "unknown slot state");
  CHECK(std::string(imucal_slot_write_status_name(static_cast<imucal_slot_write_status_t>(99))) ==
        "unknown slot write status");
}

TEST_CASE("the simulated flash enforces NOR rules and tears writes at a cut", "[slots][sim]") {
  simflash::SimFlash f(1024, 256, 8, 0xFF);
  const std::uint8_t data[8] = {0x0F, 0xF0, 0x00, 0xFF, 0x12, 0x34, 0x56, 0x78};
  REQUIRE(f.program(0, data, 8) == 0);
  CHECK(f.mem[0] == 0x0F);
  CHECK(f.program(0, data, 8) == -2);    // a unit programmed twice
  CHECK(f.program(4, data, 8) == -2);    // unaligned
  CHECK(f.program(252, data, 8) == -2);  // across a page
  CHECK(f.violations.size() == 3);
  f.violations.clear();
  REQUIRE(f.erase_page(0) == 0);
  CHECK(f.mem[0] == 0xFF);
  // A torn byte has only some of its bits programmed; later calls fail until power_on().
  f.reset_events();
  f.cut_at = 2;
  const std::uint8_t zeros[8] = {};
  CHECK(f.program(0, zeros, 8) == -1);
  CHECK(f.mem[0] == 0x00);
  CHECK(f.mem[1] == 0x00);
  CHECK(f.mem[3] == 0xFF);
  CHECK(f.erase_page(0) == -1);
  std::uint8_t x;
  CHECK(f.read(0, &x, 1) == -1);
  f.power_on();
  // A torn erase leaves each bit either old or erased.
  REQUIRE(f.erase_page(256) == 0);
  REQUIRE(f.program(256, zeros, 8) == 0);
  f.reset_events();
  f.cut_at = 0;
  CHECK(f.erase_page(256) == -1);
  f.power_on();
  int erased = 0;
  for (int i = 0; i < 8; ++i) erased += f.mem[256 + i] == 0xFF;
  CHECK(erased < 8);  // 8 random bytes all 0xFF: 2^-64
  // 0x00-erased flash: programming sets bits.
  simflash::SimFlash z(512, 256, 1, 0x00);
  const std::uint8_t v = 0xA5;
  REQUIRE(z.program(3, &v, 1) == 0);
  CHECK(z.mem[3] == 0xA5);
  CHECK(f.violations.empty());
}
