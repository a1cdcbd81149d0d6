// STM32F407 implementations of the HAL interface (hal.hpp): I2C1 master (polled), ADC1
// single conversions, USART (interrupt-driven receive ring, polled transmit), IWDG and a
// SysTick clock. Each driver works on a register block passed in, so the register-level
// sequences (and their timeouts) also run on the host against plain structs.
//
// Every wait on a hardware flag is bounded by a spin count; a timeout is reported, never hung on.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hyperdog/firmware/hal.hpp"
#include "regs.hpp"

namespace hyperdog::firmware::stm32 {

/// Spins of a flag-poll loop before giving up. One spin is one peripheral register read
/// plus a compare and branch: >= 10 core cycles at 168 MHz, so 20000 spins >= 1.2 ms —
/// longer than any byte at 400 kHz (22.5 us), short against the 1 ms tick's watchdog (50 ms).
inline constexpr uint32_t kFlagTimeoutSpins = 20000;

/// Waits until (reg & mask) != 0; false after `spins` polls.
bool wait_set(const Reg& reg, uint32_t mask, uint32_t spins);
/// Waits until (reg & mask) == 0; false after `spins` polls.
bool wait_clear(const Reg& reg, uint32_t mask, uint32_t spins);

/// I2C master on an STM32F4 I2C block, standard polled sequences of RM0090 27.3.3.
class Stm32I2c final : public I2cBus {
 public:
  Stm32I2c(I2cRegs& regs, uint32_t timeout_spins = kFlagTimeoutSpins) : r_(regs), spins_(timeout_spins) {}
  /// Peripheral set-up for `scl_Hz` (<= 100 kHz standard, else fast mode duty 2) at APB1 `pclk1_Hz`.
  void init(uint32_t pclk1_Hz, uint32_t scl_Hz);
  I2cStatus write(uint8_t addr7, const uint8_t* tx, size_t tx_len) override;
  I2cStatus write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) override;
  uint32_t recoveries() const { return recoveries_; }

 private:
  bool idle();                       // previous STOP sent, bus not busy (bounded)
  I2cStatus start(uint8_t addr_rw);  // START + address; waits SB, then ADDR (or AF)
  I2cStatus send(const uint8_t* tx, size_t n);
  I2cStatus receive(uint8_t* rx, size_t n);
  I2cStatus fail(I2cStatus st);  // STOP, and a peripheral reset after a timeout

  I2cRegs& r_;
  uint32_t spins_;
  uint32_t pclk1_Hz_ = 0, scl_Hz_ = 0;
  uint32_t recoveries_ = 0;
};

/// ADC1 software-started single conversions of the 12 current-sense inputs.
class Stm32Adc final : public CurrentAdc {
 public:
  /// `inputs[ch]`: the ADC input (0..15) wired to servo channel ch's current sensor.
  Stm32Adc(AdcRegs& regs, AdcCommonRegs& common, const std::array<uint8_t, 12>& inputs,
           uint32_t timeout_spins = kFlagTimeoutSpins)
      : r_(regs), c_(common), inputs_(inputs), spins_(timeout_spins) {}
  /// 12-bit, right-aligned, ADCCLK = PCLK2 / 4 (21 MHz), 56-cycle sampling on every input.
  void init();
  bool read(int channel, uint16_t& code) override;

 private:
  AdcRegs& r_;
  AdcCommonRegs& c_;
  std::array<uint8_t, 12> inputs_;
  uint32_t spins_;
};

/// USART 8N1: receive through the RXNE interrupt into a ring, transmit polled (bounded).
class Stm32Usart final : public SerialPort {
 public:
  static constexpr size_t kRxRing = 256;  // > 20 ms of 115200 baud
  Stm32Usart(UsartRegs& regs, uint32_t timeout_spins = kFlagTimeoutSpins) : r_(regs), spins_(timeout_spins) {}
  /// Baud from the bus clock (oversampling 16: BRR = round(pclk / baud)); `rx_irq` enables
  /// the receive interrupt (the caller enables the NVIC line).
  void init(uint32_t pclk_Hz, uint32_t baud, bool rx_irq);
  size_t read(uint8_t* buf, size_t max_len) override;
  void write(const uint8_t* data, size_t len) override;
  uint32_t rx_errors() const override { return rx_errors_; }
  /// Writes a zero-terminated string.
  void print(const char* s);
  /// The interrupt handler's body: moves the received byte into the ring.
  void on_irq();

 private:
  UsartRegs& r_;
  uint32_t spins_;
  std::array<uint8_t, kRxRing> ring_{};
  volatile uint32_t head_ = 0;  // written by the ISR
  volatile uint32_t tail_ = 0;  // written by read()
  volatile uint32_t rx_errors_ = 0;
};

/// Independent watchdog on the ~32 kHz LSI.
class Stm32Iwdg final : public Watchdog {
 public:
  Stm32Iwdg(IwdgRegs& regs, uint32_t timeout_spins = kFlagTimeoutSpins) : r_(regs), spins_(timeout_spins) {}
  /// Prescaler and reload for `timeout_ms` at 32 kHz (the smallest divider that fits 12 bits).
  void start(uint32_t timeout_ms) override;
  void refresh() override;
  /// Chosen PR code and reload (for tests and the boot report).
  uint32_t prescaler_code() const { return pr_; }
  uint32_t reload() const { return rlr_; }
  bool configured() const { return configured_; }

 private:
  IwdgRegs& r_;
  uint32_t spins_;
  uint32_t pr_ = 0, rlr_ = 0;
  bool configured_ = false;
};

/// SysTick at 1 kHz: the millisecond counter lives in the ISR; microseconds and cycles are
/// read from the down-counter in between.
class SysTickClock final : public Clock {
 public:
  /// `icsr`: SCB->ICSR (its PENDSTSET bit tells a wrap the ISR has not counted yet).
  SysTickClock(SysTickRegs& regs, const Reg& icsr) : r_(regs), icsr_(icsr) {}
  /// Reload for a 1 ms period at `core_Hz`, core clock source, interrupt on.
  void init(uint32_t core_Hz);
  uint64_t now_us() override;
  uint32_t cycles() override;
  /// The SysTick handler's body.
  void on_tick() { ms_ = ms_ + 1; }
  uint32_t ms() const { return ms_; }

 private:
  // A consistent (ms, counter) pair: re-read if the ISR ran in between.
  void sample(uint32_t& ms, uint32_t& elapsed_cycles);

  SysTickRegs& r_;
  const Reg& icsr_;
  uint32_t reload_ = 0;
  uint32_t cycles_per_us_ = 1;
  volatile uint32_t ms_ = 0;
};

}  // namespace hyperdog::firmware::stm32
