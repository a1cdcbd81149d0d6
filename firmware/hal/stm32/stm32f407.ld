/* STM32F407VG memory map (RM0090 2.3): 1 MB flash, 128 KB SRAM (SRAM1 112 KB + SRAM2 16 KB,
   contiguous), 64 KB CCM data RAM (core-only, no DMA). The stack sits at the bottom of CCM and
   grows down toward 0x0FFFFFFF, which is unmapped: an overflow faults instead of corrupting. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  CCM   (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}

INCLUDE stm32f4_sections.ld
