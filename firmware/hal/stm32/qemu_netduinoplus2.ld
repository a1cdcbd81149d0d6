/* QEMU 7.2 netduinoplus2 (STM32F405 model): 1 MB flash, 192 KB of SRAM at 0x20000000 and
   no CCM at 0x10000000 (accesses there fault). The QEMU image keeps the board's layout but
   puts the "CCM" region (the stack) at 0x20020000, inside QEMU's SRAM. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  CCM   (rw)  : ORIGIN = 0x20020000, LENGTH = 64K
}

INCLUDE stm32f4_sections.ld
