/* imucal A/B calibration slots in flash: power-cut-safe updates of the blob, and the boot rule.
 * C API for firmware written in C; C++ overload with imucal::Runtime in imucal/slots.hpp.
 * No heap, no exceptions; the application implements the flash device (read, erase page, program).
 * docs/slots.md is the guide; the slot layout is an outside contract (docs/interfaces.md).
 *
 * Flash: NOR-style. Erasing a page sets every byte to erased_value (0xFF on NOR); programming only
 * moves bits away from it (clears bits on NOR) and each program unit (write_size bytes, aligned) is
 * programmed at most once after an erase. Every program() call here is write_size-aligned, a
 * multiple of write_size long, and stays inside one page.
 *
 * Layout of one slot (slot_size bytes at a page-aligned offset; W = write_size, up to 64; all
 * integers little-endian):
 *   0           slot header, 32 bytes (programmed as a unit of round_up(32, W) bytes):
 *                 0 u8[4] magic "IMSL"     4 u16 layout_version (1)   6 u16 header_size (32)
 *                 8 u32 sequence (1 .. 0xFFFFFFFE; larger = newer)
 *                12 u32 payload_size (bytes of the blob)   16 u32 payload_crc32 (CRC-32 of the
 * blob) 20 u32 flags (0)   24 u32 reserved (0)   28 u32 header_crc32 (CRC-32 of bytes 0..27) H =
 * round_up(32, W) commit marker, 8 bytes "IMCOMMIT" (programmed as a unit of round_up(8, W) bytes)
 *   P = H + round_up(8, W)
 *               payload: the imucal blob itself (docs/blob-format.md), payload_size bytes; its
 *               last program unit is padded with erased_value.
 *   For W <= 8: marker at 32, payload at 40.   CRC-32 is the zlib one
 * (common/include/imucal/crc32.hpp).
 *
 * Update sequence (imucal_slot_write), into the slot NOT in use (the other one than the boot took):
 *   1. erase the pages the new image covers, first page (the header) first;
 *   2. program the payload, page by page, and read its CRC back;
 *   3. program the header (sequence = newest header-valid sequence + 1) and read it back;
 *   4. program the commit marker and read it back.
 * A cut anywhere before the last marker byte leaves that slot without a valid header + marker, so
 * boot keeps the old blob; the slot in use is never erased or programmed.
 *
 * Boot rule (imucal_slots_boot): a slot is a candidate when its header is valid (magic, version,
 * size, header CRC, zero flags), its marker is exact and its payload CRC matches. Candidates are
 * tried newest sequence first (A before B on a tie): the blob must fit the scratch buffer, load
 * (imucal_load: the blob's own checks) and carry exactly the expected sensor id. The first that
 * passes is loaded; if none does, the runtime is set to identity (outputs = inputs, every sample
 * flagged IMUCAL_SAMPLE_UNCALIBRATED, PX4's behaviour) and the source is IMUCAL_BOOT_NONE.
 *
 *   static imucal_runtime_t rt;  static uint8_t scratch[8192];
 *   imucal_boot_result_t boot;
 *   imucal_runtime_init(&rt);
 *   imucal_slots_boot(&slots, "my-imu-0042", &rt, scratch, sizeof scratch, &boot);
 *   ... later, an update received over the link:
 *   if (imucal_slot_write(&slots, boot.source, blob, blob_size, NULL) == IMUCAL_SLOT_WRITE_OK)
 *     imucal_slots_boot(&slots, "my-imu-0042", &rt, scratch, sizeof scratch, &boot);
 */
#ifndef IMUCAL_SLOTS_H
#define IMUCAL_SLOTS_H

#include <stddef.h>
#include <stdint.h>

#include "imucal/imucal_runtime.h"
#include "imucal/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The flash device, implemented by the application. Offsets are absolute device offsets. Each
 * function returns 0 on success, anything else on failure. */
typedef struct imucal_flash {
  void* ctx;            /* passed back to every call */
  uint32_t page_size;   /* erase unit, bytes */
  uint32_t write_size;  /* program unit, bytes: 1, 2, 4, 8, 16, 32 or 64; divides page_size */
  uint8_t erased_value; /* every byte after an erase: 0xFF for NOR */
  int (*read)(void* ctx, uint32_t offset, uint8_t* dst, uint32_t size);
  int (*erase_page)(void* ctx, uint32_t offset); /* offset is page-aligned */
  int (*program)(void* ctx, uint32_t offset, const uint8_t* src, uint32_t size);
  /* Optional: non-NULL when the flash is memory-mapped (on-chip NOR): byte `offset` is readable
   * at mapped[offset]; boot then loads the blob in place and needs no scratch buffer. */
  const uint8_t* mapped;
} imucal_flash_t;

/* Two slots of slot_size bytes (a multiple of page_size) at page-aligned, non-overlapping offsets.
 */
typedef struct imucal_slots {
  const imucal_flash_t* flash;
  uint32_t slot_offset[2]; /* [0] slot A, [1] slot B */
  uint32_t slot_size;
} imucal_slots_t;

typedef enum imucal_boot_source {
  IMUCAL_BOOT_NONE = 0, /* no slot usable: identity, every sample IMUCAL_SAMPLE_UNCALIBRATED */
  IMUCAL_BOOT_SLOT_A = 1,
  IMUCAL_BOOT_SLOT_B = 2
} imucal_boot_source_t;

/* What boot found in one slot. Values are part of the outside contract: append, never renumber. */
typedef enum imucal_slot_state {
  IMUCAL_SLOT_EMPTY = 0,       /* the 32 header bytes are all erased_value */
  IMUCAL_SLOT_BAD_HEADER = 1,  /* magic, version, size, flags or header CRC wrong (torn/foreign) */
  IMUCAL_SLOT_BAD_SIZE = 2,    /* payload_size 0 or beyond the slot's end */
  IMUCAL_SLOT_UNCOMMITTED = 3, /* header valid, commit marker missing or torn */
  IMUCAL_SLOT_BAD_PAYLOAD = 4, /* payload CRC-32 differs from the header's */
  IMUCAL_SLOT_READ_ERROR = 5,  /* the flash read() failed */
  IMUCAL_SLOT_SCRATCH_SMALL = 6,   /* the blob does not fit the scratch buffer given to boot */
  IMUCAL_SLOT_BLOB_REFUSED = 7,    /* imucal_load refused the blob: why in blob_status */
  IMUCAL_SLOT_SENSOR_MISMATCH = 8, /* the blob is valid but for another sensor id */
  IMUCAL_SLOT_OLDER = 9,           /* complete and CRC-valid, not tried: a newer slot loaded */
  IMUCAL_SLOT_IN_USE = 10          /* this slot's blob is loaded */
} imucal_slot_state_t;

typedef struct imucal_slot_info {
  imucal_slot_state_t state;
  imucal_status_t blob_status; /* IMUCAL_SLOT_BLOB_REFUSED: imucal_load's status; else IMUCAL_OK */
  uint32_t sequence;           /* from a valid header, else 0 */
  uint32_t payload_size;       /* from a valid header, else 0 */
  uint32_t payload_crc32;      /* from a valid header, else 0 */
} imucal_slot_info_t;

typedef struct imucal_boot_result {
  imucal_boot_source_t source;
  imucal_slot_info_t slot[2]; /* [0] slot A, [1] slot B */
} imucal_boot_result_t;

/* Results of imucal_slot_write. */
typedef enum imucal_slot_write_status {
  IMUCAL_SLOT_WRITE_OK = 0,
  IMUCAL_SLOT_WRITE_ERR_NULL = 1,     /* null slots, flash, callback or blob */
  IMUCAL_SLOT_WRITE_ERR_LAYOUT = 2,   /* geometry invalid (see imucal_slots_t, imucal_flash_t) */
  IMUCAL_SLOT_WRITE_ERR_SIZE = 3,     /* blob empty or larger than slot_size - payload offset */
  IMUCAL_SLOT_WRITE_ERR_FLASH = 4,    /* read/erase/program returned non-zero */
  IMUCAL_SLOT_WRITE_ERR_VERIFY = 5,   /* read-back differs (erase or program did not take) */
  IMUCAL_SLOT_WRITE_ERR_SEQUENCE = 6, /* sequence numbers exhausted (0xFFFFFFFE reached) */
  IMUCAL_SLOT_WRITE_ERR_IN_USE = 7    /* in_use is not an imucal_boot_source_t value */
} imucal_slot_write_status_t;

/* Boot: validates both slots, loads the newest usable blob for `expected_sensor_id` into `rt`
 * (initialised with imucal_runtime_init), else sets identity (imucal_load_identity). The scratch
 * buffer (>= the largest blob; may be NULL/0 with a mapped flash) holds the blob while it loads.
 * `result` gets the source and each slot's state. Returns IMUCAL_OK, IMUCAL_ERR_NULL (rt, id or
 * result NULL) or IMUCAL_ERR_BAD_VALUE (invalid geometry); on both errors, if rt is not NULL it is
 * set to identity and the source is IMUCAL_BOOT_NONE. */
imucal_status_t imucal_slots_boot(const imucal_slots_t* slots, const char* expected_sensor_id,
                                  imucal_runtime_t* rt, uint8_t* scratch, size_t scratch_size,
                                  imucal_boot_result_t* result);

/* Writes `blob` (size bytes) into the slot that is not `in_use` (the source of the last boot) by
 * the update sequence above; with in_use = IMUCAL_BOOT_NONE it takes a slot without a valid
 * header, else the older one. The slot in use is only read. On success, *written_slot (if not NULL)
 * is the slot written (IMUCAL_BOOT_SLOT_A or _B); it becomes the boot's choice at the next boot if
 * its blob loads for the sensor. The blob is not parsed here: boot does that. */
imucal_slot_write_status_t imucal_slot_write(const imucal_slots_t* slots,
                                             imucal_boot_source_t in_use, const uint8_t* blob,
                                             size_t size, imucal_boot_source_t* written_slot);

/* Byte offset of the payload inside a slot for a program unit of write_size (40 for <= 8; a slot
 * holds blobs up to slot_size minus it). 0 for an invalid write_size. */
uint32_t imucal_slot_payload_offset(uint32_t write_size);

/* Short constant English names, never NULL. */
const char* imucal_boot_source_name(imucal_boot_source_t source);
const char* imucal_slot_state_name(imucal_slot_state_t state);
const char* imucal_slot_write_status_name(imucal_slot_write_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_SLOTS_H */
