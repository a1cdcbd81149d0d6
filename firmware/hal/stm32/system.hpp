// Clock tree, pins and interrupts of the STM32F407 board (STM32F4DISCOVERY, 8 MHz HSE crystal).
#pragma once

#include <cstdint>

#include "regs.hpp"

namespace hyperdog::firmware::stm32 {

/// The clock tree after set-up.
struct ClockTree {
  uint32_t core_Hz = 16000000;   // SYSCLK = HCLK
  uint32_t pclk1_Hz = 16000000;  // APB1 (I2C1, USART3, IWDG bus)
  uint32_t pclk2_Hz = 16000000;  // APB2 (USART1, ADC1)
  bool pll = false;              // false: still on the 16 MHz HSI (HSE or PLL timed out)
  bool stub = false;             // QEMU build: RCC not programmed (see README)
};

/// HSE 8 MHz -> PLL (M 8, N 336, P 2, Q 7) -> 168 MHz SYSCLK, AHB /1, APB1 /4 = 42 MHz,
/// APB2 /2 = 84 MHz; voltage scale 1, flash 5 wait states, prefetch and caches on. Every
/// ready flag is waited for with a bounded spin; on a timeout the clock stays on the HSI.
ClockTree clock_init_168mhz();

/// QEMU build: QEMU's netduinoplus2 models no RCC (reads 0, so every ready flag would time
/// out) and clocks the core at 168 MHz itself; report the tree it emulates.
ClockTree clock_stub_qemu();

/// Peripheral clocks and pin functions: USART1 PB6/PB7, USART3 PD8/PD9, I2C1 PB8/PB9
/// (open drain), ADC1 inputs of the 12 current sensors (analog).
void board_pins_init();

/// ADC1 input wired to each servo channel's current sensor (index = channel).
inline constexpr uint8_t kCurrentAdcInputs[12] = {1, 2, 3, 4, 5, 6, 8, 9, 11, 12, 14, 15};

/// NVIC: enable interrupt `irq` at priority `prio` (0 highest, 15 lowest).
void nvic_enable(int irq, uint8_t prio);

/// True if the last reset came from the independent watchdog (and clears the flags).
bool reset_was_watchdog();

}  // namespace hyperdog::firmware::stm32
