/* Vector table and reset handler of the example firmware (Cortex-M4F, QEMU mps2-an386).
 * Reset: turn the FPU on (CPACR CP10/CP11 full access) before any compiled code can use a VFP
 * register, set the stack pointer, copy .data from flash, zero .bss, call main(), exit with its
 * status. A fault prints its name and exits with status 3, so a crash fails the run instead of
 * hanging. A C firmware: no static constructors to run. */
#include <stdint.h>

#include "board.h"

extern uint32_t __data_start[], __data_end[], __data_load[]; /* mps2_an386.ld */
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_top[];

int main(void);
void Reset_Handler(void);
void c_start(void);

/* Naked: no prologue, so no instruction runs before CPACR is written. */
__attribute__((naked, noreturn)) void Reset_Handler(void) {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n" /* SCB->CPACR */
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "ldr r0, =__stack_top\n"
      "mov sp, r0\n"
      "b c_start\n"
      ".ltorg\n");
}

__attribute__((noreturn)) void c_start(void) {
  const uint32_t* src = __data_load;
  uint32_t* dst;
  for (dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (dst = __bss_start; dst < __bss_end;) *dst++ = 0u;
  board_exit(main());
}

static __attribute__((noreturn)) void fault(const char* name) {
  board_puts("fault ");
  board_puts(name);
  board_puts("\n");
  board_exit(3);
}
void NMI_Handler(void) { fault("nmi"); }
void HardFault_Handler(void) { fault("hardfault"); }
void MemManage_Handler(void) { fault("memmanage"); }
void BusFault_Handler(void) { fault("busfault"); }
void UsageFault_Handler(void) { fault("usagefault"); }
void Default_Handler(void) { fault("unexpected interrupt"); }

typedef void (*isr_fn)(void);
/* Initial SP, then the 15 system exceptions of ARMv7-M; no external interrupt is enabled. */
__attribute__((section(".isr_vector"), used)) const struct {
  uint32_t* initial_sp;
  isr_fn system[15];
} g_vectors = {__stack_top,
               {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler, BusFault_Handler,
                UsageFault_Handler, 0, 0, 0, 0, Default_Handler /* SVC */, Default_Handler /* DebugMon */, 0,
                Default_Handler /* PendSV */, Default_Handler /* SysTick */}};
