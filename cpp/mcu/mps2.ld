/* QEMU's mps2-an500 (Cortex-M7) and mps2-an386 (Cortex-M4), which share this map: code in SSRAM1 at 0, data in SSRAM2 at 0x20000000.
   The stack is a fixed block at the end of .bss, so that the RAM the image
   needs is all in arm-none-eabi-size's data + bss. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)
STACK_SIZE = 2304;  /* 2.25 KB: the deepest measured by the paint in startup.cpp is 1,908 B (M7 paper image, 2026-12-18 evening) */
SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  __data_load = LOADADDR(.data);
  .data : {
    __data_start = .;
    *(.data*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM
}
