// Power cut at every flash write of a calibration update (MCUboot / Zephyr NVS style), on the
// simulated NOR flash of sim_flash.hpp: every programmed byte and every page erase is a cut point,
// cut twice (torn: that byte / page left partly done with random bits; clean: power gone just
// before it). A sequence of updates runs on three flash geometries: into empty flash, A -> B,
// B -> A (the 6.7 KB reference network), a blob for another sensor, a blob whose payload was
// corrupted before the slot CRC was computed, and A -> B again. After each cut the boot must
// yield the old calibration or the new one (identity only when there was no old one), decided by
// the runtime's outputs matching a runtime loaded straight from that blob; the new one exactly
// when the commit marker's last byte got programmed; nothing outside the slot being written may
// change; and re-running the update from the cut's state must end in the update's outcome.
// Prints the count of cut points and outcomes per update (docs/slots.md quotes them).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "imucal/crc32.hpp"
#include "imucal/slots.hpp"
#include "sim_flash.hpp"
#include "slot_fixtures.hpp"

namespace {

using simflash::SimFlash;
using slotfix::Fingerprint;

struct Geometry {
  const char* name;
  std::uint32_t page;
  std::uint32_t write;
  std::uint8_t erased;
  std::uint32_t slot;
};

struct Update {
  const char* name;
  std::vector<std::uint8_t> blob;
  bool valid;                   // loads and is for kSensor: the boot should take it once committed
  imucal_boot_source_t target;  // the slot the writer must choose
};

enum class Outcome { kOld, kNew, kNone, kMix };

struct Tally {
  long long erases = 0, program_bytes = 0, program_calls = 0, cuts = 0;
  long long old_ = 0, new_ = 0, none = 0, rewrites = 0;
  Outcome done = Outcome::kMix;  // the uncut run's outcome
};

std::uint32_t crc_of(const std::vector<std::uint8_t>& b) { return imucal::crc32(b.data(), b.size()); }

struct Rig {
  SimFlash flash;
  imucal_flash_t dev_read{};
  imucal_flash_t dev_mapped{};
  imucal_slots_t slots_read{};
  imucal_slots_t slots_mapped{};
  std::unique_ptr<slotfix::TestRuntime> holder = slotfix::make_runtime();
  imucal::Runtime* rt = &holder->rt;
  std::vector<std::uint8_t> scratch = std::vector<std::uint8_t>(16384);

  explicit Rig(const Geometry& g) : flash(3 * g.page + 2 * g.slot, g.page, g.write, g.erased) {
    // Guard pages before, between and after the slots hold data that must never change.
    for (std::uint32_t i = 0; i < g.page; ++i) {
      const auto v = static_cast<std::uint8_t>(i * 37u + 11u);
      flash.mem[i] = v;
      flash.mem[g.page + g.slot + i] = v;
      flash.mem[2 * g.page + 2 * g.slot + i] = v;
    }
    dev_read = flash.device(false);
    dev_mapped = flash.device(true);
    for (imucal_slots_t* s : {&slots_read, &slots_mapped}) {
      s->flash = s == &slots_read ? &dev_read : &dev_mapped;
      s->slot_offset[0] = g.page;
      s->slot_offset[1] = 2 * g.page + g.slot;
      s->slot_size = g.slot;
    }
  }

  imucal_boot_result_t boot(bool mapped) {
    imucal_boot_result_t r{};
    dev_mapped.mapped = flash.mem.data();
    const imucal_status_t st = imucal::boot_from_slots(mapped ? slots_mapped : slots_read, slotfix::kSensor,
                                                       *rt, scratch.data(), scratch.size(), r);
    if (st != IMUCAL_OK) FAIL("boot_from_slots: " << imucal_status_name(st));
    return r;
  }
};

Outcome classify(Rig& rig, const imucal_boot_result_t& r, const Fingerprint& old_fp, std::uint32_t old_crc,
                 bool old_none, const Fingerprint& new_fp, std::uint32_t new_crc,
                 const Fingerprint& identity_fp) {
  const Fingerprint fp = slotfix::fingerprint(*rig.rt);
  if (r.source == IMUCAL_BOOT_NONE) return fp == identity_fp ? Outcome::kNone : Outcome::kMix;
  const std::uint32_t crc = r.slot[r.source == IMUCAL_BOOT_SLOT_A ? 0 : 1].payload_crc32;
  if (!old_none && fp == old_fp && crc == old_crc) return Outcome::kOld;
  if (fp == new_fp && crc == new_crc) return Outcome::kNew;
  return Outcome::kMix;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kOld: return "old";
    case Outcome::kNew: return "new";
    case Outcome::kNone: return "none (identity)";
    case Outcome::kMix: return "MIX (neither old nor new)";
  }
  return "?";
}

Outcome final_outcome_of(const Update& u, bool old_none) {
  return u.valid ? Outcome::kNew : (old_none ? Outcome::kNone : Outcome::kOld);
}

// Runs one update with a cut at every event (torn and clean); returns its tally.
Tally run_update(Rig& rig, const Geometry& g, const Update& u, std::vector<std::uint8_t>& current,
                 const Fingerprint& identity_fp) {
  SimFlash& f = rig.flash;
  const std::vector<std::uint8_t> snapshot = f.mem;
  const imucal_boot_result_t before = rig.boot(false);
  const bool old_none = current.empty();
  REQUIRE((before.source == IMUCAL_BOOT_NONE) == old_none);
  const Fingerprint old_fp = slotfix::fingerprint_of(current);
  const Fingerprint new_fp = u.valid ? slotfix::fingerprint_of(u.blob) : Fingerprint{};
  const std::uint32_t old_crc = old_none ? 0u : crc_of(current), new_crc = crc_of(u.blob);
  const auto n = static_cast<std::uint32_t>(u.blob.size());

  // The uncut run: its event count, the slot it writes, and the outcome.
  f.reset_events();
  imucal_boot_source_t written = IMUCAL_BOOT_NONE;
  REQUIRE(imucal_slot_write(&rig.slots_read, before.source, u.blob.data(), n, &written) ==
          IMUCAL_SLOT_WRITE_OK);
  REQUIRE(written == u.target);
  REQUIRE(f.violations.empty());
  Tally t;
  t.done = final_outcome_of(u, old_none);
  const long long events = f.events;
  t.erases = f.erase_calls;
  t.program_calls = f.program_calls;
  t.program_bytes = events - f.erase_calls;
  const std::vector<std::uint8_t> final_state = f.mem;
  const imucal_boot_result_t after = rig.boot(false);
  const Outcome final_outcome = t.done;
  REQUIRE(classify(rig, after, old_fp, old_crc, old_none, new_fp, new_crc, identity_fp) == final_outcome);

  // The marker's last byte is the last event but for the padding of its program unit.
  const std::uint32_t marker_unit = ((8u + g.write - 1u) / g.write) * g.write;
  const long long marker_last = events - marker_unit + 8 - 1;
  const int target = u.target == IMUCAL_BOOT_SLOT_A ? 0 : 1;
  const std::uint32_t lo = rig.slots_read.slot_offset[target], hi = lo + g.slot;
  // The rewrite after a cut is checked at every erase, header and marker event and at every 32nd
  // payload byte (the payload's cut states differ only in how many bytes are there).
  const long long header_first = events - marker_unit - ((32u + g.write - 1u) / g.write) * g.write;

  for (int clean = 0; clean < 2; ++clean) {
    for (long long k = 0; k < events; ++k) {
      f.mem = snapshot;
      f.reset_events();
      f.cut_at = k;
      f.clean = clean != 0;
      const imucal_slot_write_status_t st =
          imucal_slot_write(&rig.slots_read, before.source, u.blob.data(), n, nullptr);
      f.power_on();
      auto where = [&] {
        return std::string(g.name) + ", " + u.name + ", " + (clean ? "clean" : "torn") + " cut at event " +
               std::to_string(k) + " of " + std::to_string(events);
      };
      if (st != IMUCAL_SLOT_WRITE_ERR_FLASH)
        FAIL(where() << ": write returned " << imucal_slot_write_status_name(st));
      if (!f.violations.empty()) FAIL(where() << ": " << f.violations.front());
      if (std::memcmp(f.mem.data(), snapshot.data(), lo) != 0 ||
          std::memcmp(f.mem.data() + hi, snapshot.data() + hi, f.mem.size() - hi) != 0) {
        FAIL(where() << ": a byte outside the slot being written changed");
      }
      const imucal_boot_result_t r = rig.boot(k % 2 == 1);
      const Outcome o = classify(rig, r, old_fp, old_crc, old_none, new_fp, new_crc, identity_fp);
      // Events before k are done: the marker is complete when its last byte is among them, and
      // may be when that byte is the torn one.
      const bool marker_done = k > marker_last;
      const bool marker_maybe = !clean && k == marker_last;
      bool ok = false;
      if (o == Outcome::kNew) {
        ok = u.valid && (marker_done || marker_maybe);
      } else if (o == Outcome::kOld || o == Outcome::kNone) {
        ok = (o == Outcome::kNone) == old_none && (!u.valid || !marker_done);
      }
      if (!ok)
        FAIL(where() << ": boot gave " << outcome_name(o) << " from " << imucal_boot_source_name(r.source));
      ++t.cuts;
      (o == Outcome::kOld ? t.old_ : o == Outcome::kNew ? t.new_ : t.none) += 1;

      // Recovery: the same update again from the cut's state, with what this boot says is in use.
      if (!(k < t.erases || k >= header_first || k % 32 == 0)) continue;
      ++t.rewrites;
      const imucal_slot_write_status_t again =
          imucal_slot_write(&rig.slots_read, r.source, u.blob.data(), n, nullptr);
      if (again != IMUCAL_SLOT_WRITE_OK)
        FAIL(where() << ": rewrite returned " << imucal_slot_write_status_name(again));
      const imucal_boot_result_t r2 = rig.boot(k % 2 == 0);
      const Outcome o2 = classify(rig, r2, old_fp, old_crc, old_none, new_fp, new_crc, identity_fp);
      if (o2 != final_outcome) FAIL(where() << ": after the rewrite boot gave " << outcome_name(o2));
    }
  }
  f.mem = final_state;
  if (u.valid) current = u.blob;
  return t;
}

}  // namespace

TEST_CASE("a power cut at any flash write of an update boots the old or the new calibration",
          "[slots][power-cut]") {
  const std::vector<std::uint8_t> cal = slotfix::read_model("models/xsens-mti-g-710-default.bin");
  const std::vector<std::uint8_t> net = slotfix::read_model("models/golden/format_v1_network.bin");
  const std::vector<std::uint8_t> ref_ours =
      slotfix::with_sensor_id(slotfix::read_model("models/golden/reference_model.bin"), slotfix::kSensor);
  const std::vector<Update> updates = {
      {"empty -> A (classical, 228 B)", cal, true, IMUCAL_BOOT_SLOT_A},
      {"A -> B (reference LSTM, 6716 B)", ref_ours, true, IMUCAL_BOOT_SLOT_B},
      {"B -> A (network, 1196 B)", net, true, IMUCAL_BOOT_SLOT_A},
      {"other sensor -> B (1196 B)", slotfix::with_sensor_id(net, "mpu6050-0001"), false, IMUCAL_BOOT_SLOT_B},
      {"corrupted payload -> B (228 B)", slotfix::corrupted(slotfix::other_calibration()), false,
       IMUCAL_BOOT_SLOT_B},
      {"A -> B (classical, 228 B)", slotfix::other_calibration(), true, IMUCAL_BOOT_SLOT_B},
  };
  const Fingerprint identity_fp = slotfix::fingerprint_of({});
  const Geometry geometries[] = {
      {"256 B pages, 1 B writes, erased 0xFF", 256, 1, 0xFF, 8192},
      {"2 KiB pages, 8 B writes, erased 0xFF", 2048, 8, 0xFF, 8192},
      {"512 B pages, 16 B writes, erased 0x00", 512, 16, 0x00, 8192},
  };
  Tally total;
  std::printf(
      "slot power-cut test: every programmed byte and every page erase of each update is a\n"
      "cut point, cut torn (partly done, random bits) and clean (just before it)\n");
  for (const Geometry& g : geometries) {
    Rig rig(g);
    std::vector<std::uint8_t> current;
    std::printf("\n%s, slots of %u B:\n", g.name, g.slot);
    std::printf("  %-34s %6s %6s %5s %6s %6s %4s %5s %8s %5s\n", "update", "erases", "bytes", "calls", "cuts",
                "old", "new", "none", "rewrites", "uncut");
    for (const Update& u : updates) {
      const Tally t = run_update(rig, g, u, current, identity_fp);
      std::printf("  %-34s %6lld %6lld %5lld %6lld %6lld %4lld %5lld %8lld %5s\n", u.name, t.erases,
                  t.program_bytes, t.program_calls, t.cuts, t.old_, t.new_, t.none, t.rewrites,
                  t.done == Outcome::kNew   ? "new"
                  : t.done == Outcome::kOld ? "old"
                                            : "none");
      total.cuts += t.cuts;
      total.old_ += t.old_;
      total.new_ += t.new_;
      total.none += t.none;
      total.rewrites += t.rewrites;
    }
  }
  std::printf(
      "\nall: %lld cuts: %lld old, %lld new, %lld none (identity: only while the first "
      "update was cut), 0 mixed; %lld rewrites after a cut, all ending as the uncut run\n",
      total.cuts, total.old_, total.new_, total.none, total.rewrites);
  REQUIRE(total.cuts == total.old_ + total.new_ + total.none);
}
