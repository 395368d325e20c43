/* Linker script of the flash-footprint firmware (test/target/fw_size.c): flash at 0, RAM at
 * 0x20000000; the vector table first; everything that is loaded from flash (.text, .rodata,
 * .data's initial values, unwind tables) counts as flash. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 1M
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 256K
}
ENTRY(fw_reset)
SECTIONS
{
    .text : { KEEP(*(.vectors)) *(.text*) *(.rodata*) } > FLASH
    .ARM.exidx : { *(.ARM.exidx*) } > FLASH
    .data : { *(.data*) } > RAM AT > FLASH
    .bss (NOLOAD) : { *(.bss*) *(COMMON) } > RAM
}
