/* Board support of the example firmware on QEMU mps2-an386 (Cortex-M4F): text output and exit
 * through Arm semihosting (the debugger, here QEMU, prints and ends the run). On a real board
 * replace these with the UART driver and a reset. No printf: the link has no syscalls. */
#ifndef EXAMPLE_BOARD_H
#define EXAMPLE_BOARD_H

#include <stdint.h>

void board_puts(const char* s);                        /* a NUL-terminated string */
void board_put_u32(uint32_t v);                        /* decimal */
void board_put_hex(uint32_t v);                        /* 8 lower-case hex digits, no prefix */
void board_put_fixed(float v);                         /* sign and 5 decimals ("+0.00012"), "nan", "inf" */
void board_exit(int status) __attribute__((noreturn)); /* QEMU exits with this status */

#endif /* EXAMPLE_BOARD_H */
