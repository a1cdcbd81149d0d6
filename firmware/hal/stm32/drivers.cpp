#include "drivers.hpp"

#include <atomic>

namespace hyperdog::firmware::stm32 {
namespace {

constexpr uint32_t kLsi_Hz = 32000;  // IWDG clock, typical (17..47 kHz over temperature)
constexpr uint32_t kIcsrPendStSet = 1u << 26;

// Discards a register read that has a side effect (clears a status flag).
void touch(const Reg& r) {
  const uint32_t v = r;
  (void)v;
}

}  // namespace

bool wait_set(const Reg& reg, uint32_t mask, uint32_t spins) {
  for (uint32_t i = 0; i < spins; ++i)
    if (reg & mask) return true;
  return false;
}

bool wait_clear(const Reg& reg, uint32_t mask, uint32_t spins) {
  for (uint32_t i = 0; i < spins; ++i)
    if (!(reg & mask)) return true;
  return false;
}

// ---------------- I2C ----------------

void Stm32I2c::init(uint32_t pclk1_Hz, uint32_t scl_Hz) {
  pclk1_Hz_ = pclk1_Hz;
  scl_Hz_ = scl_Hz;
  // Software reset clears a stuck peripheral state machine.
  r_.CR1 = i2c::kCr1Swrst;
  r_.CR1 = 0;
  const uint32_t mhz = pclk1_Hz / 1000000u;
  r_.CR2 = mhz & 0x3Fu;
  if (scl_Hz <= 100000u) {
    // Standard mode: T_high = T_low = CCR x T_pclk; rise time 1000 ns.
    uint32_t ccr = pclk1_Hz / (2u * scl_Hz);
    if (ccr < 4) ccr = 4;
    r_.CCR = ccr & 0xFFFu;
    r_.TRISE = mhz + 1u;
  } else {
    // Fast mode, duty 2: T_low = 2 T_high, period = 3 x CCR x T_pclk; rise time 300 ns.
    uint32_t ccr = (pclk1_Hz + 3u * scl_Hz - 1u) / (3u * scl_Hz);
    if (ccr < 1) ccr = 1;
    r_.CCR = i2c::kCcrFast | (ccr & 0xFFFu);
    r_.TRISE = mhz * 300u / 1000u + 1u;
  }
  r_.CR1 = i2c::kCr1Pe;
}

I2cStatus Stm32I2c::fail(I2cStatus st) {
  set_bits(r_.CR1, i2c::kCr1Stop);
  if (st == I2cStatus::kTimeout || st == I2cStatus::kBusError) {
    ++recoveries_;
    init(pclk1_Hz_, scl_Hz_);
  }
  return st;
}

I2cStatus Stm32I2c::start(uint8_t addr_rw) {
  set_bits(r_.CR1, i2c::kCr1Start);
  if (!wait_set(r_.SR1, i2c::kSr1Sb, spins_)) return I2cStatus::kTimeout;
  r_.DR = addr_rw;
  // Address phase ends with ADDR (acknowledged) or AF (no device).
  for (uint32_t i = 0; i < spins_; ++i) {
    const uint32_t sr1 = r_.SR1;
    if (sr1 & i2c::kSr1Af) {
      r_.SR1 = ~i2c::kSr1Af;  // rc_w0
      return I2cStatus::kNack;
    }
    if (sr1 & (i2c::kSr1Arlo | i2c::kSr1Berr)) return I2cStatus::kBusError;
    if (sr1 & i2c::kSr1Addr) return I2cStatus::kOk;
  }
  return I2cStatus::kTimeout;
}

I2cStatus Stm32I2c::send(const uint8_t* tx, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    bool ready = false;
    for (uint32_t k = 0; k < spins_ && !ready; ++k) {
      const uint32_t sr1 = r_.SR1;
      if (sr1 & i2c::kSr1Af) {
        r_.SR1 = ~i2c::kSr1Af;
        return I2cStatus::kNack;
      }
      ready = sr1 & i2c::kSr1Txe;
    }
    if (!ready) return I2cStatus::kTimeout;
    r_.DR = tx[i];
  }
  // The last byte has left the shift register.
  return wait_set(r_.SR1, i2c::kSr1Btf, spins_) ? I2cStatus::kOk : I2cStatus::kTimeout;
}

I2cStatus Stm32I2c::receive(uint8_t* rx, size_t n) {
  // RM0090 27.3.3 "Master receiver": the ACK/POS/STOP set-up depends on how many bytes remain.
  if (n == 1) {
    clear_bits(r_.CR1, i2c::kCr1Ack);
    touch(r_.SR1);
    touch(r_.SR2);
    set_bits(r_.CR1, i2c::kCr1Stop);
    if (!wait_set(r_.SR1, i2c::kSr1Rxne, spins_)) return I2cStatus::kTimeout;
    rx[0] = static_cast<uint8_t>(r_.DR);
    return I2cStatus::kOk;
  }
  if (n == 2) {
    set_bits(r_.CR1, i2c::kCr1Pos);
    clear_bits(r_.CR1, i2c::kCr1Ack);
    touch(r_.SR1);
    touch(r_.SR2);
    if (!wait_set(r_.SR1, i2c::kSr1Btf, spins_)) return I2cStatus::kTimeout;
    set_bits(r_.CR1, i2c::kCr1Stop);
    rx[0] = static_cast<uint8_t>(r_.DR);
    rx[1] = static_cast<uint8_t>(r_.DR);
    clear_bits(r_.CR1, i2c::kCr1Pos);
    return I2cStatus::kOk;
  }
  set_bits(r_.CR1, i2c::kCr1Ack);
  touch(r_.SR1);
  touch(r_.SR2);
  size_t i = 0;
  for (; n - i > 3; ++i) {
    if (!wait_set(r_.SR1, i2c::kSr1Rxne, spins_)) return I2cStatus::kTimeout;
    rx[i] = static_cast<uint8_t>(r_.DR);
  }
  // Three left: byte N-2 in DR, N-1 in the shift register; NACK the last one.
  if (!wait_set(r_.SR1, i2c::kSr1Btf, spins_)) return I2cStatus::kTimeout;
  clear_bits(r_.CR1, i2c::kCr1Ack);
  rx[i++] = static_cast<uint8_t>(r_.DR);
  if (!wait_set(r_.SR1, i2c::kSr1Btf, spins_)) return I2cStatus::kTimeout;
  set_bits(r_.CR1, i2c::kCr1Stop);
  rx[i++] = static_cast<uint8_t>(r_.DR);
  rx[i] = static_cast<uint8_t>(r_.DR);
  return I2cStatus::kOk;
}

bool Stm32I2c::idle() {
  // The previous STOP has gone out and the bus is free.
  return wait_clear(r_.CR1, i2c::kCr1Stop, spins_) && wait_clear(r_.SR2, i2c::kSr2Busy, spins_);
}

I2cStatus Stm32I2c::write(uint8_t addr7, const uint8_t* tx, size_t tx_len) {
  if (!idle()) return fail(I2cStatus::kTimeout);
  I2cStatus st = start(static_cast<uint8_t>(addr7 << 1));
  if (st != I2cStatus::kOk) return fail(st);
  touch(r_.SR1);
  touch(r_.SR2);
  if ((st = send(tx, tx_len)) != I2cStatus::kOk) return fail(st);
  set_bits(r_.CR1, i2c::kCr1Stop);
  return I2cStatus::kOk;
}

I2cStatus Stm32I2c::write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) {
  if (rx_len == 0) return write(addr7, tx, tx_len);
  if (!idle()) return fail(I2cStatus::kTimeout);
  I2cStatus st = start(static_cast<uint8_t>(addr7 << 1));
  if (st != I2cStatus::kOk) return fail(st);
  touch(r_.SR1);
  touch(r_.SR2);
  if ((st = send(tx, tx_len)) != I2cStatus::kOk) return fail(st);
  // Repeated START, address + R; receive() issues the STOP.
  if ((st = start(static_cast<uint8_t>((addr7 << 1) | 1u))) != I2cStatus::kOk) return fail(st);
  if ((st = receive(rx, rx_len)) != I2cStatus::kOk) return fail(st);
  set_bits(r_.CR1, i2c::kCr1Ack);
  return I2cStatus::kOk;
}

// ---------------- ADC ----------------

void Stm32Adc::init() {
  modify(c_.CCR, 3u << 16, adc::kCcrAdcpreDiv4);
  r_.CR1 = 0;  // 12-bit, no scan
  r_.CR2 = 0;
  uint32_t smpr1 = 0, smpr2 = 0;
  for (uint32_t ch = 0; ch < 10; ++ch) smpr2 |= adc::kSmp56Cycles << (3u * ch);
  for (uint32_t ch = 0; ch < 9; ++ch) smpr1 |= adc::kSmp56Cycles << (3u * ch);
  r_.SMPR1 = smpr1;
  r_.SMPR2 = smpr2;
  r_.SQR1 = 0;  // one conversion per sequence
  r_.CR2 = adc::kCr2Adon;
}

bool Stm32Adc::read(int channel, uint16_t& code) {
  if (channel < 0 || channel >= static_cast<int>(inputs_.size())) return false;
  r_.SQR3 = inputs_[static_cast<size_t>(channel)] & 0x1Fu;
  r_.SR = 0;  // clear EOC / OVR (rc_w0)
  set_bits(r_.CR2, adc::kCr2Swstart);
  if (!wait_set(r_.SR, adc::kSrEoc, spins_)) return false;
  code = static_cast<uint16_t>(r_.DR & 0xFFFu);
  return true;
}

// ---------------- USART ----------------

void Stm32Usart::init(uint32_t pclk_Hz, uint32_t baud, bool rx_irq) {
  r_.CR1 = 0;
  r_.BRR = (pclk_Hz + baud / 2u) / baud;
  r_.CR2 = 0;
  r_.CR3 = 0;
  r_.CR1 = usart::kCr1Ue | usart::kCr1Te | usart::kCr1Re | (rx_irq ? usart::kCr1Rxneie : 0u);
}

void Stm32Usart::on_irq() {
  const uint32_t sr = r_.SR;
  if (sr & (usart::kSrOre | usart::kSrFe | usart::kSrNf | usart::kSrPe)) rx_errors_ = rx_errors_ + 1;
  if (!(sr & (usart::kSrRxne | usart::kSrOre))) return;
  const uint8_t byte = static_cast<uint8_t>(r_.DR);  // SR then DR read clears RXNE and the error flags
  const uint32_t head = head_;
  if (head - tail_ >= kRxRing) {
    rx_errors_ = rx_errors_ + 1;  // ring full: the byte is lost
    return;
  }
  ring_[head % kRxRing] = byte;
  std::atomic_signal_fence(std::memory_order_release);
  head_ = head + 1;
}

size_t Stm32Usart::read(uint8_t* buf, size_t max_len) {
  size_t n = 0;
  uint32_t tail = tail_;
  const uint32_t head = head_;
  std::atomic_signal_fence(std::memory_order_acquire);
  while (n < max_len && tail != head) buf[n++] = ring_[tail++ % kRxRing];
  tail_ = tail;
  return n;
}

void Stm32Usart::write(const uint8_t* data, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    if (!wait_set(r_.SR, usart::kSrTxe, spins_)) return;  // transmitter stuck: drop the rest
    r_.DR = data[i];
  }
}

void Stm32Usart::print(const char* s) {
  size_t n = 0;
  while (s[n] != '\0') ++n;
  write(reinterpret_cast<const uint8_t*>(s), n);
}

// ---------------- IWDG ----------------

void Stm32Iwdg::start(uint32_t timeout_ms) {
  // Smallest divider 4 << pr whose reload fits the 12-bit counter.
  uint32_t pr = 0, reload = 0;
  for (; pr < 7; ++pr) {
    reload = (timeout_ms * (kLsi_Hz / 1000u)) / (4u << pr);
    if (reload <= 4096u) break;
  }
  if (pr == 7) {
    pr = 6;
    reload = 4096;
  }
  if (reload < 1) reload = 1;
  pr_ = pr;
  rlr_ = reload - 1u;
  // Start (cannot be undone), unlock PR/RLR, set them once the previous update is through.
  r_.KR = iwdg::kKeyStart;
  r_.KR = iwdg::kKeyUnlock;
  const bool idle = wait_clear(r_.SR, iwdg::kSrPvu | iwdg::kSrRvu, spins_);
  r_.PR = pr_;
  r_.RLR = rlr_;
  const bool updated = wait_clear(r_.SR, iwdg::kSrPvu | iwdg::kSrRvu, spins_);
  configured_ = idle && updated;
  r_.KR = iwdg::kKeyReload;
}

void Stm32Iwdg::refresh() {
  r_.KR = iwdg::kKeyReload;
}

// ---------------- SysTick ----------------

void SysTickClock::init(uint32_t core_Hz) {
  reload_ = core_Hz / 1000u - 1u;
  cycles_per_us_ = core_Hz / 1000000u;
  if (cycles_per_us_ == 0) cycles_per_us_ = 1;
  r_.RVR = reload_;
  r_.CVR = 0;
  r_.CSR = systick::kCsrClkCore | systick::kCsrTickint | systick::kCsrEnable;
}

void SysTickClock::sample(uint32_t& ms, uint32_t& elapsed) {
  for (;;) {
    const uint32_t ms1 = ms_;
    const uint32_t cvr = r_.CVR;
    const bool pending = icsr_ & kIcsrPendStSet;
    const uint32_t ms2 = ms_;
    if (ms1 != ms2) continue;
    ms = ms1;
    elapsed = reload_ - (cvr & 0xFFFFFFu);
    // Wrapped but not yet counted (interrupts masked): count the period here. A large
    // counter value means the read came after the wrap.
    if (pending && cvr > reload_ / 2u) ++ms;
    return;
  }
}

uint64_t SysTickClock::now_us() {
  uint32_t ms = 0, elapsed = 0;
  sample(ms, elapsed);
  return static_cast<uint64_t>(ms) * 1000u + elapsed / cycles_per_us_;
}

uint32_t SysTickClock::cycles() {
  uint32_t ms = 0, elapsed = 0;
  sample(ms, elapsed);
  return ms * (reload_ + 1u) + elapsed;
}

}  // namespace hyperdog::firmware::stm32
