/* qorient firmware images on QEMU's microbit machine: code in flash/ROM at 0x00000000, data and stack in RAM at 0x20000000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
ENTRY(qorient_reset_handler)
SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  .data : {
    . = ALIGN(4);
    qorient_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    qorient_data_end = .;
  } > RAM AT > FLASH
  qorient_data_load = LOADADDR(.data);
  .bss (NOLOAD) : {
    . = ALIGN(4);
    qorient_bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    qorient_bss_end = .;
  } > RAM
  qorient_stack_top = ORIGIN(RAM) + LENGTH(RAM);
  .init_array : { *(.preinit_array*) *(.init_array*) } > FLASH
  ASSERT(SIZEOF(.init_array) == 0, "qorient firmware: static constructors are not supported (the library has none)")
  /DISCARD/ : { *(.init) *(.fini) *(.fini_array*) }
}
