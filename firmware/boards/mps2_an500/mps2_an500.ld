/* mps2-an500 (QEMU): ZBT SSRAM1 at 0x0 stands in for flash, SSRAM2/3 at 0x20000000
 * for RAM. An STM32H7 has 2 MiB flash and 1 MiB SRAM (DTCM 128 KiB), so the image is
 * also sized against those in docs/target.md. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(tactus_reset_handler)

__stack_size = 64K;

SECTIONS
{
  .isr_vector : ALIGN(128) { KEEP(*(.isr_vector)) } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(8);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .preinit_array : { PROVIDE_HIDDEN(__preinit_array_start = .); KEEP(*(.preinit_array*)); PROVIDE_HIDDEN(__preinit_array_end = .); } > FLASH
  .init_array : { PROVIDE_HIDDEN(__init_array_start = .); KEEP(*(SORT(.init_array.*))); KEEP(*(.init_array*)); PROVIDE_HIDDEN(__init_array_end = .); } > FLASH
  .fini_array : { PROVIDE_HIDDEN(__fini_array_start = .); KEEP(*(SORT(.fini_array.*))); KEEP(*(.fini_array*)); PROVIDE_HIDDEN(__fini_array_end = .); } > FLASH

  __data_load = LOADADDR(.data);
  .data : ALIGN(8) { __data_start = .; *(.data .data.*) . = ALIGN(8); __data_end = .; } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(8) { __bss_start = .; *(.bss .bss.* COMMON) . = ALIGN(8); __bss_end = .; } > RAM

  /* No heap: nothing may call malloc (see tactus_check_no_heap in cmake/). */
  .stack (NOLOAD) : ALIGN(8) { __stack_bottom = .; . += __stack_size; __stack_top = .; } > RAM

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
