// The STM32F407 board: clock tree, pins, drivers behind the HAL, the firmware instance and
// the 1 kHz loop (SysTick). Built twice: hyperdog_firmware (the hardware) and, with
// HYPERDOG_FW_QEMU, hyperdog_firmware_qemu for qemu-system-arm -M netduinoplus2 (RCC, I2C1
// and ADC1 replaced as README "QEMU build" says; after kQemuReportTicks ticks it prints the
// report and exits through semihosting).
#include <cstdint>

#include "drivers.hpp"
#include "hyperdog/firmware/firmware.hpp"
#include "hyperdog/firmware/report.hpp"
#include "hyperdog/model/model_params.hpp"
#include "regs.hpp"
#include "system.hpp"

#if HYPERDOG_FW_QEMU
#include "../emulated/emulated_pca9685.hpp"
#endif

namespace {

using namespace hyperdog::firmware;
using namespace hyperdog::firmware::stm32;

constexpr uint32_t kConsoleBaud = 115200;
constexpr uint32_t kLinkBaud = 115200;
constexpr uint32_t kI2cScl_Hz = 400000;
constexpr uint8_t kLinkIrqPriority = 5;

#if HYPERDOG_FW_QEMU
constexpr uint32_t kQemuReportTicks = HYPERDOG_FW_QEMU_TICKS;

/// QEMU's STM32F2xx ADC model never sets SR.EOC and returns a +7 ramp: the stub reads every
/// current sensor at mid-scale (0 A).
class QemuAdcStub final : public CurrentAdc {
 public:
  bool read(int channel, uint16_t& code) override {
    if (channel < 0 || channel >= kNumServos) return false;
    code = 2048;
    return true;
  }
};
#endif

// The board's single instances (drivers on their register blocks).
Stm32Usart g_console(block<UsartRegs>(kUsart1Base));
Stm32Usart g_link(block<UsartRegs>(kUsart3Base));
SysTickClock g_clock(block<SysTickRegs>(kSysTickBase), block<ScbRegs>(kScbBase).ICSR);
Stm32Iwdg g_iwdg(block<IwdgRegs>(kIwdgBase));
#if HYPERDOG_FW_QEMU
emulated::EmulatedPca9685 g_pca;
emulated::EmulatedI2cBus g_i2c;
QemuAdcStub g_adc;
#else
Stm32I2c g_i2c(block<I2cRegs>(kI2c1Base));
Stm32Adc g_adc(block<AdcRegs>(kAdc1Base), block<AdcCommonRegs>(kAdcCommonBase),
               {kCurrentAdcInputs[0], kCurrentAdcInputs[1], kCurrentAdcInputs[2], kCurrentAdcInputs[3],
                kCurrentAdcInputs[4], kCurrentAdcInputs[5], kCurrentAdcInputs[6], kCurrentAdcInputs[7],
                kCurrentAdcInputs[8], kCurrentAdcInputs[9], kCurrentAdcInputs[10], kCurrentAdcInputs[11]});
#endif
Hal g_hal{g_i2c, g_adc, g_link, g_iwdg, g_clock};
// Geometry and calibration from the model file, through the generated header.
const FirmwareConfig g_config = default_firmware_config(hyperdog::model::controller_params());
Firmware g_fw(g_hal, g_config);
char g_text[1024];

}  // namespace

/// The controller parameter set's SHA-256 (generated header), findable in the image:
/// `arm-none-eabi-nm hyperdog_firmware.elf | grep hyperdog_params_sha256` or
/// `strings hyperdog_firmware.elf | grep hyperdog-params-sha256:`; printed at boot.
extern "C" const char hyperdog_params_sha256[];
const char hyperdog_params_sha256[] = "hyperdog-params-sha256:" HYPERDOG_PARAMS_SHA256;

namespace {

void print_boot(const ClockTree& clk, bool watchdog_reset) {
  TextBuffer t(g_text, sizeof g_text);
  t.str("hyperdog-fw: boot core_hz=").u32(clk.core_Hz).str(" pll=").u32(clk.pll).str(" rcc_stub=").u32(clk.stub);
  t.str(" watchdog_reset=").u32(watchdog_reset).str("\n");
  t.str("hyperdog-fw: params sha256=").str(hyperdog_params_sha256 + sizeof "hyperdog-params-sha256:" - 1).str("\n");
  g_console.print(t.c_str());
}

void print_init() {
  const FirmwareStatus& s = g_fw.status();
  TextBuffer t(g_text, sizeof g_text);
  t.str("hyperdog-fw: init ok pca9685=").u32(s.pca_ok).str(" prescale=").u32(g_fw.pca().prescale());
  t.str(" mpu9250=").u32(s.imu.mpu).str(" ak8963=").u32(s.imu.mag).str(" bmp280=").u32(s.imu.baro);
  t.str(" iwdg_pr=").u32(g_iwdg.prescaler_code()).str(" iwdg_rlr=").u32(g_iwdg.reload());
  t.str(" i2c_stub=").u32(HYPERDOG_FW_QEMU).str(" adc_stub=").u32(HYPERDOG_FW_QEMU).str("\n");
  g_console.print(t.c_str());
}

#if HYPERDOG_FW_QEMU
[[noreturn]] void semihosting_exit(bool ok) {
  // SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit (0x20026) or RunTimeErrorUnknown (0x20023).
  register uint32_t r0 __asm__("r0") = 0x18;
  register uint32_t r1 __asm__("r1") = ok ? 0x20026u : 0x20023u;
  __asm__ volatile("bkpt 0xAB" : : "r"(r0), "r"(r1) : "memory");
  for (;;) {
  }
}

void qemu_report_and_exit(uint32_t overruns) {
  TextBuffer t(g_text, sizeof g_text);
  format_report(g_fw, t);
  emulated::format_pca_pulses(g_pca, t);
  t.str("hyperdog-fw: overruns=").u32(overruns).str(" link_rx_errors=").u32(g_fw.status().link_rx_errors);
  t.str("\nhyperdog-fw: done\n");
  g_console.print(t.c_str());
  semihosting_exit(true);
}
#endif

}  // namespace

extern "C" void SysTick_Handler() {
  g_clock.on_tick();
}
extern "C" void USART3_IRQHandler() {
  g_link.on_irq();
}

int main() {
  const bool watchdog_reset = reset_was_watchdog();
  // Clock tree, pins, SysTick, console, link.
#if HYPERDOG_FW_QEMU
  const ClockTree clk = clock_stub_qemu();
#else
  const ClockTree clk = clock_init_168mhz();
#endif
  board_pins_init();
  g_clock.init(clk.core_Hz);
  g_console.init(clk.pclk2_Hz, kConsoleBaud, false);
  g_link.init(clk.pclk1_Hz, kLinkBaud, true);
  nvic_enable(kIrqUsart3, kLinkIrqPriority);
  print_boot(clk, watchdog_reset);
  // I2C bus and ADC.
#if HYPERDOG_FW_QEMU
  g_i2c.attach(kPca9685DefaultAddr, g_pca);
#else
  g_i2c.init(clk.pclk1_Hz, kI2cScl_Hz);
  g_adc.init();
#endif
  // Firmware: PCA9685 all-off, IMU, controller, watchdog.
  g_fw.init();
  print_init();
  // The control loop: one tick per SysTick millisecond; missed milliseconds are counted.
  uint32_t last_ms = g_clock.ms();
  uint32_t overruns = 0;
  for (;;) {
    __asm__ volatile("cpsid i" ::: "memory");
    while (g_clock.ms() == last_ms) {
      __asm__ volatile("wfi\n cpsie i\n cpsid i" ::: "memory");  // a pending tick wakes WFI
    }
    __asm__ volatile("cpsie i" ::: "memory");
    const uint32_t now_ms = g_clock.ms();
    overruns += now_ms - last_ms - 1u;
    last_ms = now_ms;
    g_fw.tick();
#if HYPERDOG_FW_QEMU
    if (g_fw.status().ticks == kQemuReportTicks) qemu_report_and_exit(overruns);
#endif
  }
}
