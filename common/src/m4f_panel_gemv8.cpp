// The Cortex-M4F's 8-row panel blocks (nn/kernels.hpp panel_gemv_blocks8) as a routine of its own
// calling convention, so that it saves nothing: in r0 the weights (p, run on), r1 x, r2 y_in and
// r3 y_out (run on), r4 the block count (counted down to 0), r5 n / 8 (>= 0), r6 n mod 8; it
// writes r8 and ip and every s register, which the caller's asm statement declares clobbered (its
// function saves s16-s31 once, as it does for its own use: no second save, 80 bytes of stack
// fewer than a C++ function, which must save s16-s31 itself). Per block: VLDMIA of the 8 sums
// from y_in, the columns eight a turn (one VLDMIA of eight x into s24-s31, four of 16 weights, 64
// VFMA), then the last n mod 8 columns as one straight piece per count picked by a TBH, VSTMIA of
// the sums to y_out. Column by column the sums of the template panel_gemv_block<8> (one VFMA per
// weight, k = 0, 1, ...): the same bits.
#include "imucal/nn/kernels.hpp"

#if IMUCAL_NN_PANEL_ASM
// Two columns (16 weights, one VLDMIA; x in the two registers named) and one column (8 weights).
#define IMUCAL_M4F_PAIR(xa, xb) \
  "vldmia r0!, {s8-s23}\n\t" IMUCAL_M4F_VFMA8_LO(xa) IMUCAL_M4F_VFMA8_HI(xb)
#define IMUCAL_M4F_SINGLE(xa) "vldmia r0!, {s8-s15}\n\t" IMUCAL_M4F_VFMA8_LO(xa)
// clang-format off
__asm__(
      ".syntax unified\n\t"
      ".text\n\t"
      ".align 2\n\t"
      ".global imucal_m4f_panel_gemv8\n\t"
      ".type imucal_m4f_panel_gemv8, %function\n\t"
      ".thumb\n\t"
      ".thumb_func\n"
      "imucal_m4f_panel_gemv8:\n"
      "0:\n\t"
      "vldmia r2!, {s0-s7}\n\t"
      "mov r8, r1\n\t"
      "movs ip, r5\n\t"
      "beq 2f\n"
      "1:\n\t"
      "vldmia r8!, {s24-s31}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_PAIR("s26", "s27")
      IMUCAL_M4F_PAIR("s28", "s29")
      IMUCAL_M4F_PAIR("s30", "s31")
      "subs ip, ip, #1\n\t"
      "bne 1b\n"
      "2:\n\t"
      "tbh [pc, r6, lsl #1]\n"
      "3:\n\t"
      ".hword (9f - 3b) / 2, (11f - 3b) / 2, (12f - 3b) / 2, (13f - 3b) / 2\n\t"
      ".hword (14f - 3b) / 2, (15f - 3b) / 2, (16f - 3b) / 2, (17f - 3b) / 2\n"
      "11:\n\t"
      "vldmia r8, {s24}\n\t"
      IMUCAL_M4F_SINGLE("s24")
      "b 9f\n"
      "12:\n\t"
      "vldmia r8, {s24-s25}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      "b 9f\n"
      "13:\n\t"
      "vldmia r8, {s24-s26}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_SINGLE("s26")
      "b 9f\n"
      "14:\n\t"
      "vldmia r8, {s24-s27}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_PAIR("s26", "s27")
      "b 9f\n"
      "15:\n\t"
      "vldmia r8, {s24-s28}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_PAIR("s26", "s27")
      IMUCAL_M4F_SINGLE("s28")
      "b 9f\n"
      "16:\n\t"
      "vldmia r8, {s24-s29}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_PAIR("s26", "s27")
      IMUCAL_M4F_PAIR("s28", "s29")
      "b 9f\n"
      "17:\n\t"
      "vldmia r8, {s24-s30}\n\t"
      IMUCAL_M4F_PAIR("s24", "s25")
      IMUCAL_M4F_PAIR("s26", "s27")
      IMUCAL_M4F_PAIR("s28", "s29")
      IMUCAL_M4F_SINGLE("s30")
      "9:\n\t"
      "vstmia r3!, {s0-s7}\n\t"
      "subs r4, r4, #1\n\t"
      "bne 0b\n\t"
      "bx lr\n\t"
      ".size imucal_m4f_panel_gemv8, . - imucal_m4f_panel_gemv8\n");
// clang-format on
#endif
