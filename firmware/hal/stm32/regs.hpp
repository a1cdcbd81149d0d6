// STM32F407 register definitions used by this firmware, written from the reference manual
// RM0090 (rev. 19) and the Cortex-M4 generic user guide: base addresses, register layouts as
// structs of 32-bit volatile words, and the bits we use. The project's own; no vendor header.
//
// Drivers take a register block by reference, so host tests can hand them a plain struct.
// C++20 deprecates compound assignment on volatile: use set_bits / clear_bits / modify.
#pragma once

#include <cstdint>

namespace hyperdog::firmware::stm32 {

using Reg = volatile uint32_t;

inline void set_bits(Reg& r, uint32_t mask) {
  r = r | mask;
}
inline void clear_bits(Reg& r, uint32_t mask) {
  r = r & ~mask;
}
/// Replaces the bits under `mask` with `value` (already shifted).
inline void modify(Reg& r, uint32_t mask, uint32_t value) {
  r = (r & ~mask) | (value & mask);
}

// ---- Memory map (RM0090 table 1) ----
inline constexpr uintptr_t kFlashBase = 0x08000000;
inline constexpr uintptr_t kCcmBase = 0x10000000;
inline constexpr uintptr_t kSramBase = 0x20000000;
inline constexpr uintptr_t kIwdgBase = 0x40003000;
inline constexpr uintptr_t kUsart2Base = 0x40004400;
inline constexpr uintptr_t kUsart3Base = 0x40004800;
inline constexpr uintptr_t kI2c1Base = 0x40005400;
inline constexpr uintptr_t kPwrBase = 0x40007000;
inline constexpr uintptr_t kUsart1Base = 0x40011000;
inline constexpr uintptr_t kAdc1Base = 0x40012000;
inline constexpr uintptr_t kAdcCommonBase = 0x40012300;
inline constexpr uintptr_t kGpioABase = 0x40020000;  // GPIOx = A + 0x400 * x
inline constexpr uintptr_t kRccBase = 0x40023800;
inline constexpr uintptr_t kFlashIfBase = 0x40023C00;
inline constexpr uintptr_t kSysTickBase = 0xE000E010;
inline constexpr uintptr_t kNvicIserBase = 0xE000E100;
inline constexpr uintptr_t kNvicIprBase = 0xE000E400;
inline constexpr uintptr_t kScbBase = 0xE000ED00;
inline constexpr uintptr_t kCpacrAddr = 0xE000ED88;

// ---- RCC (RM0090 6.3) ----
struct RccRegs {
  Reg CR, PLLCFGR, CFGR, CIR, AHB1RSTR, AHB2RSTR, AHB3RSTR, reserved0;
  Reg APB1RSTR, APB2RSTR, reserved1[2];
  Reg AHB1ENR, AHB2ENR, AHB3ENR, reserved2;
  Reg APB1ENR, APB2ENR, reserved3[2];
  Reg AHB1LPENR, AHB2LPENR, AHB3LPENR, reserved4;
  Reg APB1LPENR, APB2LPENR, reserved5[2];
  Reg BDCR, CSR;
};
static_assert(sizeof(RccRegs) == 0x78);
namespace rcc {
inline constexpr uint32_t kCrHsiOn = 1u << 0, kCrHsiRdy = 1u << 1, kCrHseOn = 1u << 16, kCrHseRdy = 1u << 17;
inline constexpr uint32_t kCrPllOn = 1u << 24, kCrPllRdy = 1u << 25;
inline constexpr uint32_t kPllSrcHse = 1u << 22;  // PLLCFGR: M [5:0], N [14:6], P [17:16], Q [27:24]
inline constexpr uint32_t kCfgrSwMask = 3u << 0, kCfgrSwPll = 2u << 0, kCfgrSwsMask = 3u << 2, kCfgrSwsPll = 2u << 2;
inline constexpr uint32_t kCfgrHpreMask = 0xFu << 4, kCfgrPpre1Mask = 7u << 10, kCfgrPpre2Mask = 7u << 13;
inline constexpr uint32_t kCfgrPpre1Div4 = 5u << 10, kCfgrPpre2Div2 = 4u << 13;
inline constexpr uint32_t kAhb1GpioA = 1u << 0, kAhb1GpioB = 1u << 1, kAhb1GpioC = 1u << 2, kAhb1GpioD = 1u << 3;
inline constexpr uint32_t kApb1Usart2 = 1u << 17, kApb1Usart3 = 1u << 18, kApb1I2c1 = 1u << 21, kApb1Pwr = 1u << 28;
inline constexpr uint32_t kApb2Usart1 = 1u << 4, kApb2Adc1 = 1u << 8;
inline constexpr uint32_t kCsrLsiOn = 1u << 0, kCsrLsiRdy = 1u << 1, kCsrRmvf = 1u << 24;
inline constexpr uint32_t kCsrIwdgRstf = 1u << 29;
}  // namespace rcc

// ---- Flash interface (RM0090 3.9) and PWR (5.4) ----
struct FlashRegs {
  Reg ACR, KEYR, OPTKEYR, SR, CR, OPTCR;
};
namespace flash {
inline constexpr uint32_t kAcrLatencyMask = 7u, kAcrPrften = 1u << 8, kAcrIcen = 1u << 9, kAcrDcen = 1u << 10;
}  // namespace flash
struct PwrRegs {
  Reg CR, CSR;
};
namespace pwr {
inline constexpr uint32_t kCrVos = 1u << 14;  // scale 1 (needed for 168 MHz)
}  // namespace pwr

// ---- GPIO (RM0090 8.4) ----
struct GpioRegs {
  Reg MODER, OTYPER, OSPEEDR, PUPDR, IDR, ODR, BSRR, LCKR, AFR[2];
};
static_assert(sizeof(GpioRegs) == 0x28);
namespace gpio {
inline constexpr uint32_t kModeInput = 0, kModeOutput = 1, kModeAf = 2, kModeAnalog = 3;
}  // namespace gpio

// ---- USART (RM0090 30.6) ----
struct UsartRegs {
  Reg SR, DR, BRR, CR1, CR2, CR3, GTPR;
};
static_assert(sizeof(UsartRegs) == 0x1C);
namespace usart {
inline constexpr uint32_t kSrPe = 1u << 0, kSrFe = 1u << 1, kSrNf = 1u << 2, kSrOre = 1u << 3;
inline constexpr uint32_t kSrRxne = 1u << 5, kSrTc = 1u << 6, kSrTxe = 1u << 7;
inline constexpr uint32_t kCr1Re = 1u << 2, kCr1Te = 1u << 3, kCr1Rxneie = 1u << 5, kCr1Ue = 1u << 13;
}  // namespace usart

// ---- I2C (RM0090 27.6) ----
struct I2cRegs {
  Reg CR1, CR2, OAR1, OAR2, DR, SR1, SR2, CCR, TRISE, FLTR;
};
static_assert(sizeof(I2cRegs) == 0x28);
namespace i2c {
inline constexpr uint32_t kCr1Pe = 1u << 0, kCr1Start = 1u << 8, kCr1Stop = 1u << 9, kCr1Ack = 1u << 10;
inline constexpr uint32_t kCr1Pos = 1u << 11, kCr1Swrst = 1u << 15;
inline constexpr uint32_t kSr1Sb = 1u << 0, kSr1Addr = 1u << 1, kSr1Btf = 1u << 2, kSr1Rxne = 1u << 6;
inline constexpr uint32_t kSr1Txe = 1u << 7, kSr1Berr = 1u << 8, kSr1Arlo = 1u << 9, kSr1Af = 1u << 10;
inline constexpr uint32_t kSr2Busy = 1u << 1;
inline constexpr uint32_t kCcrFast = 1u << 15;
}  // namespace i2c

// ---- ADC (RM0090 13.13) ----
struct AdcRegs {
  Reg SR, CR1, CR2, SMPR1, SMPR2, JOFR[4], HTR, LTR, SQR1, SQR2, SQR3, JSQR, JDR[4], DR;
};
static_assert(sizeof(AdcRegs) == 0x50);
struct AdcCommonRegs {
  Reg CSR, CCR, CDR;
};
namespace adc {
inline constexpr uint32_t kSrEoc = 1u << 1, kSrOvr = 1u << 5;
inline constexpr uint32_t kCr2Adon = 1u << 0, kCr2Swstart = 1u << 30;
inline constexpr uint32_t kCcrAdcpreDiv4 = 1u << 16;
inline constexpr uint32_t kSmp56Cycles = 3;  // SMPx code
}  // namespace adc

// ---- IWDG (RM0090 21.4) ----
struct IwdgRegs {
  Reg KR, PR, RLR, SR;
};
namespace iwdg {
inline constexpr uint32_t kKeyStart = 0xCCCC, kKeyReload = 0xAAAA, kKeyUnlock = 0x5555;
inline constexpr uint32_t kSrPvu = 1u << 0, kSrRvu = 1u << 1;
}  // namespace iwdg

// ---- Cortex-M4 core: SysTick, NVIC, SCB ----
struct SysTickRegs {
  Reg CSR, RVR, CVR, CALIB;
};
namespace systick {
inline constexpr uint32_t kCsrEnable = 1u << 0, kCsrTickint = 1u << 1, kCsrClkCore = 1u << 2;
}  // namespace systick
struct ScbRegs {
  Reg CPUID, ICSR, VTOR, AIRCR, SCR, CCR, SHPR[3], SHCSR, CFSR, HFSR, DFSR, MMFAR, BFAR;
};

// ---- Interrupt numbers (RM0090 table 61) ----
inline constexpr int kIrqUsart1 = 37;
inline constexpr int kIrqUsart2 = 38;
inline constexpr int kIrqUsart3 = 39;
inline constexpr int kNumIrqs = 82;  // 0..81 (FPU = 81)

/// Register blocks at their addresses.
template <typename T>
inline T& block(uintptr_t addr) {
  return *reinterpret_cast<T*>(addr);
}
inline RccRegs& rcc_regs() {
  return block<RccRegs>(kRccBase);
}
inline GpioRegs& gpio_regs(int port) {
  return block<GpioRegs>(kGpioABase + 0x400u * static_cast<uintptr_t>(port));
}

}  // namespace hyperdog::firmware::stm32
