/* Linker script of the example firmware for QEMU's mps2-an386 (ARM MPS2+ AN386: Cortex-M4 with
 * FPv4-SP). Code in SSRAM1 at 0x00000000 (the vector table is read from 0 at reset), data in
 * SSRAM2/3 at 0x20000000. No heap section: nothing for a malloc to grow into. 4 KiB of stack. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)   /* the calibration blob (const) stays in flash */
    . = ALIGN(4);
  } > FLASH
  .ARM.extab : { *(.ARM.extab*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)   /* the imucal_runtime_t storage */
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    . += 0x1000;
    __stack_top = .;
  } > RAM
}
