/* board.h on QEMU mps2-an386: Arm semihosting calls by hand (bkpt 0xAB with the operation in r0
 * and its argument in r1; "Semihosting for AArch32 and AArch64", v2), no librdimon, no syscalls. */
#include "board.h"

#define SYS_WRITE0 0x04u
#define SYS_EXIT 0x18u
#define SYS_EXIT_EXTENDED 0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define ADP_STOPPED_RUN_TIME_ERROR 0x20023u

static uint32_t semihost(uint32_t op, const void* arg) {
  register uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void board_puts(const char* s) { (void)semihost(SYS_WRITE0, s); }

void board_put_u32(uint32_t v) {
  char buf[11];
  int i = 10;
  buf[i] = '\0';
  do {
    buf[--i] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  board_puts(&buf[i]);
}

void board_put_hex(uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  char buf[9];
  int i;
  for (i = 0; i < 8; ++i) buf[i] = digits[(v >> (28 - 4 * i)) & 0xFu];
  buf[8] = '\0';
  board_puts(buf);
}

void board_put_fixed(float v) {
  uint32_t scaled, frac;
  int i;
  char buf[6];
  if (v != v) {
    board_puts("nan");
    return;
  }
  board_puts(v < 0.0f ? "-" : "+");
  if (v < 0.0f) v = -v;
  if (v >= 20000.0f) {
    board_puts("inf");
    return;
  }
  scaled = (uint32_t)(v * 100000.0f + 0.5f);
  board_put_u32(scaled / 100000u);
  frac = scaled % 100000u;
  for (i = 4; i >= 0; --i) {
    buf[i] = (char)('0' + frac % 10u);
    frac /= 10u;
  }
  buf[5] = '\0';
  board_puts(".");
  board_puts(buf);
}

void board_exit(int status) {
  /* AArch32 SYS_EXIT carries no status: ApplicationExit means 0, anything else 1. For a non-zero
     status SYS_EXIT_EXTENDED (reason, subcode) first, which QEMU maps to its exit code. */
  if (status != 0) {
    const uint32_t block[2] = {ADP_STOPPED_APPLICATION_EXIT, (uint32_t)status};
    (void)semihost(SYS_EXIT_EXTENDED, block);
    (void)semihost(SYS_EXIT, (const void*)(uintptr_t)ADP_STOPPED_RUN_TIME_ERROR);
  } else {
    (void)semihost(SYS_EXIT, (const void*)(uintptr_t)ADP_STOPPED_APPLICATION_EXIT);
  }
  for (;;) __asm__ volatile("wfi");
}
