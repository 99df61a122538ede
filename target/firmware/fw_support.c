/* fw_support.h implemented for QEMU mps2-an386 (Cortex-M4F): semihosting output and exit
 * (bkpt 0xAB by hand: no rdimon, no syscalls), stack painting for a high-water mark, SysTick as an
 * instruction counter under QEMU -icount, line formatting without printf, and a heap-free sort. */
#include "fw_support.h"

extern uint32_t __stack_limit[], __stack_top[];

/* ---- semihosting ---- */
#define SYS_WRITEC 0x03u
#define SYS_WRITE0 0x04u
#define SYS_EXIT 0x18u
#define SYS_EXIT_EXTENDED 0x20u
#define ADP_Stopped_ApplicationExit 0x20026u
#define ADP_Stopped_RunTimeErrorUnknown 0x20023u

static uint32_t semihost(uint32_t op, const void* arg) {
  register uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void fw_write0(const char* s) { (void)semihost(SYS_WRITE0, s); }

void fw_writec(char c) { (void)semihost(SYS_WRITEC, &c); }

void fw_exit(int status) {
  /* AArch32 SYS_EXIT carries no status: ApplicationExit means 0, anything else 1. For a
     non-zero status try SYS_EXIT_EXTENDED (reason, subcode) first, which QEMU maps to the code. */
  if (status != 0) {
    const uint32_t block[2] = {ADP_Stopped_ApplicationExit, (uint32_t)status};
    (void)semihost(SYS_EXIT_EXTENDED, block);
    (void)semihost(SYS_EXIT, (const void*)(uintptr_t)ADP_Stopped_RunTimeErrorUnknown);
  } else {
    (void)semihost(SYS_EXIT, (const void*)(uintptr_t)ADP_Stopped_ApplicationExit);
  }
  for (;;) __asm__ volatile("wfi");
}

/* ---- stack ---- */
uint32_t fw_stack_size(void) {
  return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_limit);
}

uint32_t fw_stack_top(void) { return (uint32_t)(uintptr_t)__stack_top; }

uint32_t fw_stack_pointer(void) {
  uint32_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/* Naked and leaf: touches no stack, so it paints everything below the caller's SP. */
__attribute__((naked, noinline)) void fw_stack_paint(void) {
  __asm__ volatile(
      "ldr r0, =__stack_limit\n"
      "mov r1, sp\n"
      "ldr r2, =0xDEADBEEF\n"
      "1: cmp r0, r1\n"
      "bhs 2f\n"
      "str r2, [r0], #4\n"
      "b 1b\n"
      "2: bx lr\n"
      ".ltorg\n");
}

uint32_t fw_stack_lowest_used(void) {
  const uint32_t* p = __stack_limit;
  while (p < __stack_top && *p == FW_STACK_PAINT) ++p;
  return (uint32_t)(uintptr_t)p;
}

/* ---- SysTick ---- */
void fw_systick_start(void) {
  volatile uint32_t* const syst = (volatile uint32_t*)0xE000E010u;
  syst[0] = 0u;          /* CSR: stop */
  syst[1] = 0x00FFFFFFu; /* RVR */
  syst[2] = 0u;          /* CVR: any write clears */
  syst[0] = 0x5u;        /* CSR: CLKSOURCE = processor clock, ENABLE, no TICKINT */
}

/* ---- lines ---- */
void fw_line_reset(fw_line* l) {
  l->len = 0;
  l->buf[0] = '\0';
}

__attribute__((noinline)) static void line_putc(fw_line* l, char c) {
  if (l->len + 2 < sizeof l->buf) {
    l->buf[l->len++] = c;
    l->buf[l->len] = '\0';
  }
}

void fw_line_str(fw_line* l, const char* s) {
  while (*s != '\0') line_putc(l, *s++);
}

void fw_line_u32(fw_line* l, uint32_t v) {
  char tmp[10];
  int n = 0;
  do {
    tmp[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  while (n > 0) line_putc(l, tmp[--n]);
}

void fw_line_i32(fw_line* l, int32_t v) {
  if (v < 0) {
    line_putc(l, '-');
    fw_line_u32(l, 0u - (uint32_t)v);
  } else {
    fw_line_u32(l, (uint32_t)v);
  }
}

void fw_line_hex(fw_line* l, uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  for (int shift = 28; shift >= 0; shift -= 4) line_putc(l, digits[(v >> shift) & 0xFu]);
}

void fw_line_end(fw_line* l) {
  l->buf[l->len++] = '\n';
  l->buf[l->len] = '\0';
  fw_write0(l->buf);
  fw_line_reset(l);
}

void fw_print_kv(const char* key, uint32_t value) {
  fw_line l;
  fw_line_reset(&l);
  fw_line_str(&l, key);
  fw_line_str(&l, " ");
  fw_line_u32(&l, value);
  fw_line_end(&l);
}

void fw_sort_u32(uint32_t* v, uint32_t n) {
  for (uint32_t i = 1; i < n; ++i) {
    const uint32_t x = v[i];
    uint32_t j = i;
    for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
    v[j] = x;
  }
}
