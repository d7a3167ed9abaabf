/* Linker script of the mps2-an386 firmware image. The board (qemu) has 4 MiB
 * of SSRAM at 0x0 and 4 MiB at 0x20000000; the regions below are those of a
 * typical Cortex-M4 part (512 KiB flash, 128 KiB RAM), so an image that
 * would not fit one fails to link. No heap: there is no `end` symbol for
 * _sbrk, and the link fails if malloc or operator new is pulled in. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 512K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}

STACK_SIZE = 8K;

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx*) } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.init) *(.fini) }
}

ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r), "no heap: malloc was linked in")
ASSERT(!DEFINED(_Znwj) && !DEFINED(_Znaj), "no heap: operator new was linked in")
