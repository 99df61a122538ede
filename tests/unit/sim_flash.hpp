// A simulated NOR flash for the slot tests (imucal/slots.h's imucal_flash_t), with power cuts.
//
// Rules it enforces (a breach is recorded in `violations` and the call fails): erase is by whole
// page at a page-aligned offset; program() is write_size-aligned, a multiple of write_size, inside
// one page, and only onto erased bytes (each unit programmed once after an erase, as ECC flash
// requires); programming only moves bits away from the erased value (0xFF: new = old & data;
// 0x00: new = old | data).
//
// Power cuts (MCUboot / Zephyr NVS style): every programmed byte and every page erase is one
// event, numbered from 0. With cut_at = k, event k is torn and the power is gone: a torn byte has
// a random subset of its bits programmed, a torn erase leaves every byte of the page with a random
// subset of its bits erased (random content between old and erased), and every later call fails
// without effect until power_on(). `clean` cuts just before event k instead (nothing of it done).
#pragma once

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "imucal/slots.h"

namespace simflash {

struct SimFlash {
  std::vector<std::uint8_t> mem;
  std::uint32_t page_size;
  std::uint32_t write_size;
  std::uint8_t erased;
  long long events = 0;   // events done since the last reset_events()
  long long cut_at = -1;  // event that fails; -1: none
  bool clean = false;     // cut before event cut_at instead of tearing it
  bool dead = false;
  long long program_calls = 0;
  long long erase_calls = 0;
  std::mt19937 rng{12345u};
  std::vector<std::string> violations;

  SimFlash(std::uint32_t bytes, std::uint32_t page, std::uint32_t write, std::uint8_t erased_value)
      : mem(bytes, erased_value), page_size(page), write_size(write), erased(erased_value) {}

  void reset_events() {
    events = 0;
    program_calls = 0;
    erase_calls = 0;
  }
  void power_on() {
    dead = false;
    cut_at = -1;
  }

  // Physical result of programming `data` over `old`.
  std::uint8_t programmed(std::uint8_t old, std::uint8_t data) const {
    return erased == 0xFFu ? static_cast<std::uint8_t>(old & data) : static_cast<std::uint8_t>(old | data);
  }
  std::uint8_t random_bits() { return static_cast<std::uint8_t>(rng() & 0xFFu); }

  // True when event `events` is the cut: tears it (unless clean) via `tear` and kills the power.
  template <class Tear>
  bool cut_now(Tear tear) {
    if (cut_at < 0 || events != cut_at) return false;
    if (!clean) tear();
    dead = true;
    return true;
  }

  int read(std::uint32_t offset, std::uint8_t* dst, std::uint32_t size) {
    if (dead) return -1;
    if (static_cast<std::uint64_t>(offset) + size > mem.size()) {
      violations.push_back("read beyond the device at " + std::to_string(offset));
      return -2;
    }
    std::memcpy(dst, mem.data() + offset, size);
    return 0;
  }

  int erase_page(std::uint32_t offset) {
    if (dead) return -1;
    if (offset % page_size != 0u || static_cast<std::uint64_t>(offset) + page_size > mem.size()) {
      violations.push_back("erase at unaligned or out-of-range offset " + std::to_string(offset));
      return -2;
    }
    ++erase_calls;
    if (cut_now([&] {
          for (std::uint32_t i = 0; i < page_size; ++i) {
            std::uint8_t& b = mem[offset + i];
            b = static_cast<std::uint8_t>(b ^ ((b ^ erased) & random_bits()));
          }
        })) {
      return -1;
    }
    std::memset(mem.data() + offset, erased, page_size);
    ++events;
    return 0;
  }

  int program(std::uint32_t offset, const std::uint8_t* src, std::uint32_t size) {
    if (dead) return -1;
    if (size == 0u || offset % write_size != 0u || size % write_size != 0u ||
        static_cast<std::uint64_t>(offset) + size > mem.size() ||
        offset / page_size != (offset + size - 1u) / page_size) {
      violations.push_back("program of " + std::to_string(size) + " B at " + std::to_string(offset) +
                           ": unaligned, out of range or across a page");
      return -2;
    }
    for (std::uint32_t i = 0; i < size; ++i) {
      if (mem[offset + i] != erased) {
        violations.push_back("program over a non-erased byte at " + std::to_string(offset + i));
        return -2;
      }
    }
    ++program_calls;
    for (std::uint32_t i = 0; i < size; ++i) {
      std::uint8_t& b = mem[offset + i];
      const std::uint8_t target = programmed(b, src[i]);
      if (cut_now([&] { b = static_cast<std::uint8_t>(b ^ ((b ^ target) & random_bits())); })) {
        return -1;
      }
      b = target;
      ++events;
    }
    return 0;
  }

  // The imucal_flash_t for this device; `mapped`: boot reads mem in place.
  imucal_flash_t device(bool mapped) {
    imucal_flash_t f{};
    f.ctx = this;
    f.page_size = page_size;
    f.write_size = write_size;
    f.erased_value = erased;
    f.read = [](void* c, std::uint32_t o, std::uint8_t* d, std::uint32_t n) {
      return static_cast<SimFlash*>(c)->read(o, d, n);
    };
    f.erase_page = [](void* c, std::uint32_t o) { return static_cast<SimFlash*>(c)->erase_page(o); };
    f.program = [](void* c, std::uint32_t o, const std::uint8_t* s, std::uint32_t n) {
      return static_cast<SimFlash*>(c)->program(o, s, n);
    };
    f.mapped = mapped ? mem.data() : nullptr;
    return f;
  }
};

}  // namespace simflash
