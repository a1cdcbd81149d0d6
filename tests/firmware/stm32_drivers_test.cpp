// STM32 register-level drivers on the host, against plain register structs: the register
// values they program (RM0090 formulas), and that every wait on a flag that never comes
// ends with a timeout, after its spin count, instead of a hang.
#include "stm32/drivers.hpp"

#include <gtest/gtest.h>

namespace hyperdog::firmware::stm32 {
namespace {

constexpr uint32_t kSpins = 1000;

TEST(Stm32Wait, EndsAfterTheSpinCount) {
  // A flag that never comes: false after the polls. Zero polls: false even with the flag
  // there, so the count, not the flag, bounds the wait.
  Reg r = 0;
  EXPECT_FALSE(wait_set(r, 0x4, kSpins));
  r = 0x4;
  EXPECT_TRUE(wait_set(r, 0x4, 1));
  EXPECT_FALSE(wait_set(r, 0x4, 0));
  EXPECT_FALSE(wait_clear(r, 0x4, kSpins));
  EXPECT_TRUE(wait_clear(r, 0x2, 1));
  EXPECT_FALSE(wait_clear(r, 0x2, 0));
}

TEST(Stm32I2c, InitProgramsFastMode400kHzFromA42MHzBus) {
  I2cRegs r{};
  Stm32I2c i2c(r, kSpins);
  i2c.init(42000000, 400000);
  EXPECT_EQ(r.CR2 & 0x3F, 42u);           // FREQ = 42 MHz
  EXPECT_EQ(r.CCR, i2c::kCcrFast | 35u);  // 42 MHz / (3 x 400 kHz) = 35
  EXPECT_EQ(r.TRISE, 13u);                // 300 ns x 42 MHz + 1
  EXPECT_EQ(r.CR1, i2c::kCr1Pe);
  i2c.init(42000000, 100000);
  EXPECT_EQ(r.CCR, 210u);  // 42 MHz / (2 x 100 kHz)
  EXPECT_EQ(r.TRISE, 43u);
}

TEST(Stm32I2c, NoStartConditionTimesOutAndResetsThePeripheral) {
  I2cRegs r{};  // SR1 never sets SB: no clock, or a stuck bus
  Stm32I2c i2c(r, kSpins);
  i2c.init(42000000, 400000);
  const uint8_t tx[2] = {0x00, 0x21};
  EXPECT_EQ(i2c.write(0x40, tx, 2), I2cStatus::kTimeout);
  uint8_t rx[4];
  EXPECT_EQ(i2c.write_read(0x40, tx, 1, rx, 4), I2cStatus::kTimeout);
  EXPECT_EQ(i2c.recoveries(), 2u);
  EXPECT_EQ(r.CR1, i2c::kCr1Pe);  // re-initialised after the reset
}

TEST(Stm32I2c, BusyBusTimesOut) {
  I2cRegs r{};
  Stm32I2c i2c(r, kSpins);
  i2c.init(42000000, 400000);
  r.SR2 = i2c::kSr2Busy;
  const uint8_t tx[1] = {0};
  EXPECT_EQ(i2c.write(0x40, tx, 1), I2cStatus::kTimeout);
}

TEST(Stm32I2c, AcknowledgeFailureIsANack) {
  I2cRegs r{};
  Stm32I2c i2c(r, kSpins);
  i2c.init(42000000, 400000);
  r.SR1 = i2c::kSr1Sb | i2c::kSr1Af;
  const uint8_t tx[1] = {0};
  EXPECT_EQ(i2c.write(0x68, tx, 1), I2cStatus::kNack);
  EXPECT_EQ(r.DR, 0x68u << 1);         // the address byte went out
  EXPECT_TRUE(r.CR1 & i2c::kCr1Stop);  // and a STOP after the NACK
}

TEST(Stm32I2c, WriteCompletesWhenTheFlagsCome) {
  I2cRegs r{};
  Stm32I2c i2c(r, kSpins);
  i2c.init(42000000, 400000);
  r.SR1 = i2c::kSr1Sb | i2c::kSr1Addr | i2c::kSr1Txe | i2c::kSr1Btf;  // a device that answers at once
  const uint8_t tx[2] = {0xFE, 121};
  EXPECT_EQ(i2c.write(0x40, tx, 2), I2cStatus::kOk);
  EXPECT_EQ(r.DR, 121u);  // the last data byte
  EXPECT_TRUE(r.CR1 & i2c::kCr1Stop);
}

TEST(Stm32Adc, InitSetsSamplingAndPrescalerAndAMissingEocTimesOut) {
  AdcRegs r{};
  AdcCommonRegs c{};
  Stm32Adc adc(r, c, {1, 2, 3, 4, 5, 6, 8, 9, 11, 12, 14, 15}, kSpins);
  adc.init();
  EXPECT_EQ((c.CCR >> 16) & 3u, 1u);  // ADCCLK = PCLK2 / 4
  EXPECT_EQ(r.SMPR2, 0x1B6DB6DBu);    // 56 cycles (011) on IN0..9
  EXPECT_EQ(r.SMPR1, 0x036DB6DBu);    // and IN10..18
  EXPECT_EQ(r.CR2, adc::kCr2Adon);
  uint16_t code = 1234;
  EXPECT_FALSE(adc.read(10, code));  // EOC never set
  EXPECT_EQ(code, 1234);
  EXPECT_EQ(r.SQR3, 14u);  // servo channel 10 -> IN14
  EXPECT_TRUE(r.CR2 & adc::kCr2Swstart);
  EXPECT_FALSE(adc.read(12, code));  // no such servo channel
}

TEST(Stm32Iwdg, PrescalerAndReloadForTheTimeout) {
  IwdgRegs r{};
  Stm32Iwdg wd(r, kSpins);
  wd.start(50);  // 32 kHz / 4 = 8 kHz: 400 counts
  EXPECT_EQ(r.PR, 0u);
  EXPECT_EQ(r.RLR, 399u);
  EXPECT_EQ(r.KR, iwdg::kKeyReload);
  EXPECT_TRUE(wd.configured());
  wd.start(1000);  // /4 would need 8000 counts: /8 gives 4000
  EXPECT_EQ(r.PR, 1u);
  EXPECT_EQ(r.RLR, 3999u);
  r.KR = 0;
  wd.refresh();
  EXPECT_EQ(r.KR, iwdg::kKeyReload);
}

TEST(Stm32Iwdg, StuckUpdateFlagsTimeOut) {
  IwdgRegs r{};
  r.SR = iwdg::kSrPvu | iwdg::kSrRvu;
  Stm32Iwdg wd(r, kSpins);
  wd.start(50);
  EXPECT_FALSE(wd.configured());
  EXPECT_EQ(r.KR, iwdg::kKeyReload);  // still started and reloaded
}

TEST(Stm32Usart, BaudRateAndReceiveRing) {
  UsartRegs r{};
  Stm32Usart u(r, kSpins);
  u.init(42000000, 115200, true);
  EXPECT_EQ(r.BRR, 365u);  // round(42 MHz / 115200) = 364.58
  EXPECT_TRUE(r.CR1 & usart::kCr1Rxneie);
  // Bytes arrive through the interrupt.
  for (int i = 0; i < 5; ++i) {
    r.SR = usart::kSrRxne;
    r.DR = static_cast<uint32_t>('a' + i);
    u.on_irq();
  }
  uint8_t buf[8];
  ASSERT_EQ(u.read(buf, sizeof buf), 5u);
  EXPECT_EQ(buf[0], 'a');
  EXPECT_EQ(buf[4], 'e');
  EXPECT_EQ(u.read(buf, sizeof buf), 0u);
  // Overrun and a full ring count as errors.
  r.SR = usart::kSrRxne | usart::kSrOre;
  u.on_irq();
  EXPECT_EQ(u.rx_errors(), 1u);
  for (size_t i = 0; i < Stm32Usart::kRxRing + 10; ++i) {
    r.SR = usart::kSrRxne;
    u.on_irq();
  }
  EXPECT_EQ(u.rx_errors(), 1u + 11u);
}

TEST(Stm32Usart, StuckTransmitterDropsBytesInsteadOfHanging) {
  UsartRegs r{};  // TXE never set
  Stm32Usart u(r, kSpins);
  u.init(84000000, 115200, false);
  EXPECT_EQ(r.BRR, 729u);
  u.print("hello");
  EXPECT_EQ(r.DR, 0u);
  r.SR = usart::kSrTxe;
  u.print("ok");
  EXPECT_EQ(r.DR, static_cast<uint32_t>('k'));
}

TEST(SysTickClock, MicrosecondsFromTheMillisecondCountAndTheDownCounter) {
  SysTickRegs r{};
  Reg icsr = 0;
  SysTickClock clk(r, icsr);
  clk.init(168000000);
  EXPECT_EQ(r.RVR, 167999u);
  EXPECT_EQ(r.CSR, systick::kCsrEnable | systick::kCsrTickint | systick::kCsrClkCore);
  for (int i = 0; i < 5; ++i) clk.on_tick();
  r.CVR = 167999 - 1680;  // 10 us into the 6th millisecond
  EXPECT_EQ(clk.now_us(), 5010u);
  EXPECT_EQ(clk.cycles(), 5u * 168000u + 1680u);
  // A wrap the ISR has not counted yet (pending, counter just reloaded).
  icsr = 1u << 26;
  r.CVR = 167999 - 168;
  EXPECT_EQ(clk.now_us(), 6001u);
}

}  // namespace
}  // namespace hyperdog::firmware::stm32
