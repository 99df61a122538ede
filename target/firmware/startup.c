/* Vector table, reset handler and fault handlers of the mps2-an386 benchmark firmware.
 * Reset: enable the FPU (CPACR CP10/CP11 full access) before any C runs, copy .data, zero .bss,
 * paint the stack, run static constructors, call main(), exit through semihosting with its status.
 * Faults print their name and exit with status 3 so a crash fails the test instead of hanging.
 * The support functions they call (fw_support.h) are in fw_support.c. */
#include "fw_support.h"

extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
typedef void (*fw_init_fn)(void);
extern fw_init_fn __preinit_array_start[], __preinit_array_end[];
extern fw_init_fn __init_array_start[], __init_array_end[];

int main(void);
void Reset_Handler(void);
void fw_start(void);

/* ---- reset ---- */
/* Naked: enables CP10/CP11 before the compiler may emit any FP instruction, then jumps to C. */
__attribute__((naked, noreturn, section(".text.Reset_Handler"))) void Reset_Handler(void) {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n" /* SCB->CPACR */
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "ldr r0, =__stack_top\n"
      "mov sp, r0\n"
      "bl fw_stack_paint\n"
      "b fw_start\n"
      ".ltorg\n");
}

__attribute__((noreturn)) void fw_start(void) {
  const uint32_t* src = __data_load;
  for (uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0u;
  for (fw_init_fn* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (fw_init_fn* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  fw_exit(main());
}

/* ---- exceptions ---- */
static __attribute__((noreturn)) void fault(const char* name) {
  fw_write0("fault ");
  fw_write0(name);
  fw_write0("\n");
  fw_exit(3);
}
void NMI_Handler(void) { fault("nmi"); }
void HardFault_Handler(void) { fault("hardfault"); }
void MemManage_Handler(void) { fault("memmanage"); }
void BusFault_Handler(void) { fault("busfault"); }
void UsageFault_Handler(void) { fault("usagefault"); }
void Default_Handler(void) { fault("unexpected interrupt"); }

typedef void (*fw_isr)(void);
/* Cortex-M vector table: initial SP, then 15 system exceptions; mps2-an386 has 32 external IRQs,
   none enabled here, all routed to Default_Handler. */
struct fw_vector_table {
  uint32_t* initial_sp;
  fw_isr system[15];
  fw_isr irq[32];
};

__attribute__((section(".isr_vector"), used)) const struct fw_vector_table fw_vectors = {
    __stack_top,
    {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler, BusFault_Handler,
     UsageFault_Handler, 0, 0, 0, 0, Default_Handler /* SVC */, Default_Handler /* DebugMon */, 0,
     Default_Handler /* PendSV */, Default_Handler /* SysTick */},
    {Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, Default_Handler}};
