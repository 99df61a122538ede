/* Bare-metal support for the imucal benchmark firmware on QEMU mps2-an386 (Cortex-M4F):
 * semihosting output and exit (fw_support.c, by hand: bkpt 0xAB, no rdimon, no syscalls), stack
 * painting for a high-water mark, SysTick as an instruction counter under QEMU -icount, and
 * line formatting without printf. */
#ifndef IMUCAL_FW_SUPPORT_H
#define IMUCAL_FW_SUPPORT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- semihosting (ARM "Semihosting for AArch32 and AArch64", v2) ---- */
void fw_write0(const char* s); /* SYS_WRITE0: NUL-terminated string to the host console */
void fw_writec(char c);        /* SYS_WRITEC: one character */
__attribute__((noreturn)) void fw_exit(
    int status); /* SYS_EXIT(_EXTENDED): QEMU exits with status */

/* ---- stack ---- */
#define FW_STACK_PAINT 0xDEADBEEFu
uint32_t fw_stack_size(void);        /* bytes reserved for the stack (linker script) */
uint32_t fw_stack_top(void);         /* initial SP */
uint32_t fw_stack_pointer(void);     /* current SP */
void fw_stack_paint(void);           /* paints [stack limit, caller's SP) with FW_STACK_PAINT */
uint32_t fw_stack_lowest_used(void); /* lowest stack address that no longer holds the paint */

/* ---- SysTick (ARMv7-M SysTick, CPU clock: 25 MHz on mps2-an386) ---- */
void fw_systick_start(void); /* reload 0xFFFFFF, processor clock, no interrupt */
static inline uint32_t fw_systick_value(void) {
  return *(volatile uint32_t*)0xE000E018u; /* SYST_CVR, counts down */
}

/* ---- line building ---- */
typedef struct fw_line {
  char buf[160];
  size_t len;
} fw_line;
void fw_line_reset(fw_line* l);
void fw_line_str(fw_line* l, const char* s);
void fw_line_u32(fw_line* l, uint32_t v); /* decimal */
void fw_line_i32(fw_line* l, int32_t v);
void fw_line_hex(fw_line* l, uint32_t v);          /* 8 lower-case hex digits, no prefix */
void fw_line_end(fw_line* l);                      /* appends '\n' and writes the line */
void fw_print_kv(const char* key, uint32_t value); /* one line "key value" */

/* ---- bench statistics ---- */
void fw_sort_u32(uint32_t* v,
                 uint32_t n); /* ascending, in place (insertion sort: no heap, no libc) */

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_FW_SUPPORT_H */
