#include "system.hpp"

#include "drivers.hpp"

namespace hyperdog::firmware::stm32 {
namespace {

constexpr uint32_t kClockSpins = 200000;  // HSE start-up is a few ms at most (16 MHz HSI here)
constexpr uint32_t kPllM = 8, kPllN = 336, kPllPCode = 0 /* /2 */, kPllQ = 7;

// Pin helpers (port 0 = A).
void pin_mode(int port, int pin, uint32_t mode) {
  modify(gpio_regs(port).MODER, 3u << (2 * pin), mode << (2 * pin));
}

void pin_af(int port, int pin, uint32_t af, bool open_drain, bool pull_up) {
  GpioRegs& g = gpio_regs(port);
  pin_mode(port, pin, gpio::kModeAf);
  modify(g.OTYPER, 1u << pin, (open_drain ? 1u : 0u) << pin);
  modify(g.OSPEEDR, 3u << (2 * pin), 2u << (2 * pin));  // high speed
  modify(g.PUPDR, 3u << (2 * pin), (pull_up ? 1u : 0u) << (2 * pin));
  modify(g.AFR[pin / 8], 0xFu << (4 * (pin % 8)), af << (4 * (pin % 8)));
}

}  // namespace

ClockTree clock_init_168mhz() {
  RccRegs& rcc = rcc_regs();
  ClockTree hsi;
  // Regulator scale 1 (required above 144 MHz).
  set_bits(rcc.APB1ENR, rcc::kApb1Pwr);
  set_bits(block<PwrRegs>(kPwrBase).CR, pwr::kCrVos);
  // HSE crystal.
  set_bits(rcc.CR, rcc::kCrHseOn);
  if (!wait_set(rcc.CR, rcc::kCrHseRdy, kClockSpins)) return hsi;
  // Main PLL: 8 MHz / M * N / P = 168 MHz; / Q = 48 MHz for USB.
  clear_bits(rcc.CR, rcc::kCrPllOn);
  rcc.PLLCFGR = kPllM | (kPllN << 6) | (kPllPCode << 16) | rcc::kPllSrcHse | (kPllQ << 24);
  set_bits(rcc.CR, rcc::kCrPllOn);
  if (!wait_set(rcc.CR, rcc::kCrPllRdy, kClockSpins)) return hsi;
  // Flash: 5 wait states at 168 MHz / 3.3 V, prefetch, caches; check it took before switching.
  FlashRegs& fl = block<FlashRegs>(kFlashIfBase);
  fl.ACR = 5u | flash::kAcrPrften | flash::kAcrIcen | flash::kAcrDcen;
  if ((fl.ACR & flash::kAcrLatencyMask) != 5u) return hsi;
  // Bus dividers, then SYSCLK = PLL.
  modify(rcc.CFGR, rcc::kCfgrHpreMask | rcc::kCfgrPpre1Mask | rcc::kCfgrPpre2Mask,
         rcc::kCfgrPpre1Div4 | rcc::kCfgrPpre2Div2);
  modify(rcc.CFGR, rcc::kCfgrSwMask, rcc::kCfgrSwPll);
  for (uint32_t i = 0; i < kClockSpins; ++i) {
    if ((rcc.CFGR & rcc::kCfgrSwsMask) == rcc::kCfgrSwsPll) return {168000000, 42000000, 84000000, true, false};
  }
  // The switch did not happen: back to HSI with undivided buses.
  modify(rcc.CFGR, rcc::kCfgrSwMask | rcc::kCfgrPpre1Mask | rcc::kCfgrPpre2Mask, 0);
  return hsi;
}

ClockTree clock_stub_qemu() {
  return {168000000, 42000000, 84000000, true, true};
}

void board_pins_init() {
  RccRegs& rcc = rcc_regs();
  set_bits(rcc.AHB1ENR, rcc::kAhb1GpioA | rcc::kAhb1GpioB | rcc::kAhb1GpioC | rcc::kAhb1GpioD);
  set_bits(rcc.APB1ENR, rcc::kApb1Usart3 | rcc::kApb1I2c1);
  set_bits(rcc.APB2ENR, rcc::kApb2Usart1 | rcc::kApb2Adc1);
  // Console USART1: PB6 TX, PB7 RX (AF7). Link USART3: PD8 TX, PD9 RX (AF7).
  pin_af(1, 6, 7, false, false);
  pin_af(1, 7, 7, false, true);
  pin_af(3, 8, 7, false, false);
  pin_af(3, 9, 7, false, true);
  // I2C1: PB8 SCL, PB9 SDA (AF4), open drain (the GY-91 and PCA9685 boards carry pull-ups).
  pin_af(1, 8, 4, true, true);
  pin_af(1, 9, 4, true, true);
  // Current-sense inputs: ADC1 IN1..6 = PA1..PA6, IN8/9 = PB0/PB1, IN11/12 = PC1/PC2, IN14/15 = PC4/PC5.
  for (int pin = 1; pin <= 6; ++pin) pin_mode(0, pin, gpio::kModeAnalog);
  pin_mode(1, 0, gpio::kModeAnalog);
  pin_mode(1, 1, gpio::kModeAnalog);
  pin_mode(2, 1, gpio::kModeAnalog);
  pin_mode(2, 2, gpio::kModeAnalog);
  pin_mode(2, 4, gpio::kModeAnalog);
  pin_mode(2, 5, gpio::kModeAnalog);
}

void nvic_enable(int irq, uint8_t prio) {
  volatile uint8_t* ipr = reinterpret_cast<volatile uint8_t*>(kNvicIprBase);
  ipr[irq] = static_cast<uint8_t>(prio << 4);  // 4 priority bits, in the top nibble
  Reg* iser = reinterpret_cast<Reg*>(kNvicIserBase);
  iser[irq / 32] = 1u << (irq % 32);
}

bool reset_was_watchdog() {
  RccRegs& rcc = rcc_regs();
  const bool wd = rcc.CSR & rcc::kCsrIwdgRstf;
  set_bits(rcc.CSR, rcc::kCsrRmvf);
  return wd;
}

}  // namespace hyperdog::firmware::stm32
