/* slots_check.elf: the A/B calibration slots (imucal/slots.h) used from C on the Cortex-M4F, on a
 * RAM-backed NOR flash with the firmware's link rules (no heap, no syscalls). The sequence: boot on
 * empty flash (identity, every sample IMUCAL_SAMPLE_UNCALIBRATED), write the linked blob (slot A),
 * boot, write it again (slot B, sequence 2), boot, flip a payload bit of B (boot falls back to A),
 * boot for another sensor id (none). Each boot's corrected samples are compared bit for bit with
 * a runtime loaded straight from the blob; one boot is measured in instructions (SysTick under
 * QEMU -icount). Prints one line per step and "status 0" when every step held. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bench_markers.h"
#include "bench_stream.h"
#include "fw_support.h"
#include "imucal/imucal_runtime.h"
#include "imucal/slots.h"

#ifndef IMUCAL_FIRMWARE_BLOB_SYMBOL
#error "IMUCAL_FIRMWARE_BLOB_SYMBOL: the blob array's name (target/firmware/CMakeLists.txt)"
#endif
#define IMUCAL_CAT_(a, b) a##b
#define IMUCAL_CAT(a, b) IMUCAL_CAT_(a, b)
extern const unsigned char IMUCAL_FIRMWARE_BLOB_SYMBOL[];
extern const unsigned int IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);

/* ---- a NOR flash in RAM: 1 KiB pages, 8-byte program units, erased 0xFF ---- */
#define FLASH_PAGE 1024u
#define FLASH_UNIT 8u
#define SLOT_BYTES 8192u
#define FLASH_BYTES (2u * SLOT_BYTES)
static uint8_t g_flash[FLASH_BYTES];
static uint32_t g_flash_violations;

static int ram_read(void* ctx, uint32_t offset, uint8_t* dst, uint32_t size) {
  (void)ctx;
  if (offset + size > FLASH_BYTES) return -1;
  memcpy(dst, g_flash + offset, size);
  return 0;
}
static int ram_erase(void* ctx, uint32_t offset) {
  (void)ctx;
  if (offset % FLASH_PAGE != 0u || offset + FLASH_PAGE > FLASH_BYTES) return -1;
  memset(g_flash + offset, 0xFF, FLASH_PAGE);
  return 0;
}
static int ram_program(void* ctx, uint32_t offset, const uint8_t* src, uint32_t size) {
  uint32_t i;
  (void)ctx;
  if (offset % FLASH_UNIT != 0u || size % FLASH_UNIT != 0u || offset + size > FLASH_BYTES ||
      offset / FLASH_PAGE != (offset + size - 1u) / FLASH_PAGE) {
    ++g_flash_violations;
    return -1;
  }
  for (i = 0; i < size; ++i) {
    if (g_flash[offset + i] != 0xFFu) { /* each unit once after an erase */
      ++g_flash_violations;
      return -1;
    }
    g_flash[offset + i] = (uint8_t)(g_flash[offset + i] & src[i]);
  }
  return 0;
}

static imucal_runtime_t g_rt;  /* the runtime the slots boot into */
static imucal_runtime_t g_ref; /* loaded straight from the blob: the expected outputs */
static uint8_t g_scratch[SLOT_BYTES];

#define N_CHECK 64u

/* Corrects N_CHECK bench samples through rt and compares them with ref (or, ref NULL, with the
 * inputs and IMUCAL_SAMPLE_UNCALIBRATED). Returns the number of samples that differ. */
static uint32_t mismatches(imucal_runtime_t* rt, imucal_runtime_t* ref) {
  imucal_bench_stream s;
  uint32_t i, bad = 0;
  imucal_reset(rt);
  if (ref != NULL) imucal_reset(ref);
  imucal_bench_stream_init(&s, IMUCAL_BENCH_STREAM_SEED);
  for (i = 0; i < N_CHECK; ++i) {
    float g[3], a[3], t, go[3], ao[3], gr[3], ar[3];
    uint32_t f, fr;
    imucal_bench_stream_next(&s, g, a, &t);
    f = imucal_correct(rt, g, a, t, go, ao);
    if (ref != NULL) {
      fr = imucal_correct(ref, g, a, t, gr, ar);
    } else {
      memcpy(gr, g, sizeof gr);
      memcpy(ar, a, sizeof ar);
      fr = IMUCAL_SAMPLE_UNCALIBRATED;
      if (!isfinite(g[0]) || !isfinite(g[1]) || !isfinite(g[2]))
        fr |= IMUCAL_SAMPLE_GYRO_NON_FINITE;
      if (!isfinite(a[0]) || !isfinite(a[1]) || !isfinite(a[2]))
        fr |= IMUCAL_SAMPLE_ACCEL_NON_FINITE;
    }
    /* by bits: a NaN output compares equal to the same NaN */
    if (f != fr || memcmp(go, gr, sizeof go) != 0 || memcmp(ao, ar, sizeof ao) != 0) ++bad;
  }
  return bad;
}

static int g_failed;

static void report(const char* step, const imucal_boot_result_t* r, int ok, uint32_t bad) {
  fw_line l;
  fw_line_reset(&l);
  fw_line_str(&l, "slots ");
  fw_line_str(&l, step);
  fw_line_str(&l, ": ");
  fw_line_str(&l, imucal_boot_source_name(r->source));
  fw_line_str(&l, " | A ");
  fw_line_str(&l, imucal_slot_state_name(r->slot[0].state));
  fw_line_str(&l, " seq ");
  fw_line_u32(&l, r->slot[0].sequence);
  fw_line_str(&l, " | B ");
  fw_line_str(&l, imucal_slot_state_name(r->slot[1].state));
  fw_line_str(&l, " seq ");
  fw_line_u32(&l, r->slot[1].sequence);
  fw_line_str(&l, " | mismatched ");
  fw_line_u32(&l, bad);
  fw_line_str(&l, ok && bad == 0u ? " ok" : " FAILED");
  fw_line_end(&l);
  if (!ok || bad != 0u) g_failed = 1;
}

static uint32_t ticks_to_insns(uint32_t ticks) { return (ticks * 40u + 512u) / 1024u; }

int main(void) {
  const uint8_t* blob = IMUCAL_FIRMWARE_BLOB_SYMBOL;
  const uint32_t size = IMUCAL_CAT(IMUCAL_FIRMWARE_BLOB_SYMBOL, _size);
  char id[32];
  imucal_flash_t flash;
  imucal_slots_t slots;
  imucal_boot_result_t r;
  imucal_boot_source_t written = IMUCAL_BOOT_NONE;
  imucal_slot_write_status_t w;
  uint32_t insns;
  fw_line l;

  memcpy(id, blob + 8, sizeof id); /* the blob's own sensor id: this device's */
  id[31] = '\0';
  memset(g_flash, 0xFF, sizeof g_flash);
  flash.ctx = NULL;
  flash.page_size = FLASH_PAGE;
  flash.write_size = FLASH_UNIT;
  flash.erased_value = 0xFFu;
  flash.read = ram_read;
  flash.erase_page = ram_erase;
  flash.program = ram_program;
  flash.mapped = NULL;
  slots.flash = &flash;
  slots.slot_offset[0] = 0u;
  slots.slot_offset[1] = SLOT_BYTES;
  slots.slot_size = SLOT_BYTES;
  fw_systick_start();
  imucal_runtime_init(&g_rt);
  imucal_runtime_init(&g_ref);
  if (imucal_load(&g_ref, blob, size) != IMUCAL_OK) {
    fw_write0("slots: the linked blob does not load\nstatus 3\n");
    return 3;
  }

  imucal_slots_boot(&slots, id, &g_rt, g_scratch, sizeof g_scratch, &r);
  report("empty flash", &r, r.source == IMUCAL_BOOT_NONE, mismatches(&g_rt, NULL));

  w = imucal_slot_write(&slots, r.source, blob, size, &written);
  imucal_bench_begin();
  imucal_slots_boot(&slots, id, &g_rt, g_scratch, sizeof g_scratch, &r);
  imucal_bench_end();
  insns = ticks_to_insns((imucal_bench_t0 - imucal_bench_t1) & 0x00FFFFFFu);
  report(
      "first write", &r,
      w == IMUCAL_SLOT_WRITE_OK && written == IMUCAL_BOOT_SLOT_A && r.source == IMUCAL_BOOT_SLOT_A,
      mismatches(&g_rt, &g_ref));

  w = imucal_slot_write(&slots, r.source, blob, size, &written);
  imucal_slots_boot(&slots, id, &g_rt, g_scratch, sizeof g_scratch, &r);
  report("update", &r,
         w == IMUCAL_SLOT_WRITE_OK && written == IMUCAL_BOOT_SLOT_B &&
             r.source == IMUCAL_BOOT_SLOT_B && r.slot[1].sequence == 2u &&
             r.slot[0].state == IMUCAL_SLOT_OLDER,
         mismatches(&g_rt, &g_ref));

  g_flash[SLOT_BYTES + imucal_slot_payload_offset(FLASH_UNIT) + 100u] ^= 0x01u; /* bit rot in B */
  imucal_slots_boot(&slots, id, &g_rt, g_scratch, sizeof g_scratch, &r);
  report("B corrupted", &r,
         r.source == IMUCAL_BOOT_SLOT_A && r.slot[1].state == IMUCAL_SLOT_BAD_PAYLOAD,
         mismatches(&g_rt, &g_ref));

  imucal_slots_boot(&slots, "another-sensor", &g_rt, g_scratch, sizeof g_scratch, &r);
  report("other sensor", &r,
         r.source == IMUCAL_BOOT_NONE && r.slot[0].state == IMUCAL_SLOT_SENSOR_MISMATCH,
         mismatches(&g_rt, NULL));

  fw_line_reset(&l);
  fw_line_str(&l, "slots_boot_insns ");
  fw_line_u32(&l, insns);
  fw_line_str(&l, " blob_bytes ");
  fw_line_u32(&l, size);
  fw_line_str(&l, " flash_violations ");
  fw_line_u32(&l, g_flash_violations);
  fw_line_end(&l);
  if (g_flash_violations != 0u) g_failed = 1;
  fw_line_reset(&l);
  fw_line_str(&l, "status ");
  fw_line_i32(&l, g_failed ? 2 : 0);
  fw_line_end(&l);
  return g_failed ? 2 : 0;
}
