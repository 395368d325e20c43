/* MPS2 boards under QEMU (mps2-an385 Cortex-M3, mps2-an386 Cortex-M4F, mps2-an500 Cortex-M7):
 * 4 MB SSRAM at 0x00000000 holds the image, 4 MB SSRAM at 0x20000000 the data and stack. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

INCLUDE cm_sections.ld
