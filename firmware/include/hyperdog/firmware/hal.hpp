// The hardware abstraction the firmware is written against: an I2C master, the current-sense
// ADC, the gamepad link's serial port, the independent watchdog and a clock. The STM32F407
// build implements it with registers (firmware/hal/stm32/), the host build with fakes and
// emulated devices (firmware/hal/host/), so the same drivers and main loop run in both.
//
// Rules for implementations: no heap, no exceptions; every call returns in bounded time (a
// wait on a hardware flag gives up after a timeout and reports it).
#pragma once

#include <cstddef>
#include <cstdint>

namespace hyperdog::firmware {

/// Result of one I2C transaction.
enum class I2cStatus : uint8_t {
  kOk = 0,
  kNack = 1,      // the addressed device (or a data byte) was not acknowledged
  kTimeout = 2,   // a bus flag did not come within the driver's timeout (bus stuck, no clock)
  kBusError = 3,  // bus error or arbitration lost
};

/// I2C master, 7-bit addresses. Each call is one complete transaction (START .. STOP).
class I2cBus {
 public:
  /// START, addr+W, `tx[0..tx_len)`, STOP.
  virtual I2cStatus write(uint8_t addr7, const uint8_t* tx, size_t tx_len) = 0;
  /// START, addr+W, `tx`, repeated START, addr+R, `rx_len` bytes into `rx`, STOP.
  /// Register reads: tx = the register address.
  virtual I2cStatus write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) = 0;

 protected:
  ~I2cBus() = default;  // never deleted through the interface (no heap)
};

/// The servo current-sense ADC: one conversion of one servo channel's sensor.
class CurrentAdc {
 public:
  /// Converts servo channel `channel` (0..11; the implementation maps it to an ADC input).
  /// Returns false (and leaves `code` alone) if the conversion did not complete in time.
  virtual bool read(int channel, uint16_t& code) = 0;

 protected:
  ~CurrentAdc() = default;
};

/// A byte-stream serial port (the gamepad link, or the console).
class SerialPort {
 public:
  /// Moves up to `max_len` received bytes into `buf`; returns how many (0 if none). Never waits.
  virtual size_t read(uint8_t* buf, size_t max_len) = 0;
  /// Sends `len` bytes (may wait for the transmitter, with a timeout; drops bytes on timeout).
  virtual void write(const uint8_t* data, size_t len) = 0;
  /// Bytes lost in reception (overrun, framing or noise errors, full receive buffer).
  virtual uint32_t rx_errors() const = 0;

 protected:
  ~SerialPort() = default;
};

/// The independent watchdog: once started it cannot be stopped; a missed refresh resets the MCU.
class Watchdog {
 public:
  /// Starts the watchdog with a timeout of about `timeout_ms`.
  virtual void start(uint32_t timeout_ms) = 0;
  /// Reloads the counter.
  virtual void refresh() = 0;

 protected:
  ~Watchdog() = default;
};

/// Time since boot.
class Clock {
 public:
  /// Microseconds since boot, non-decreasing.
  virtual uint64_t now_us() = 0;
  /// A free-running cycle counter for profiling (core clock cycles on the STM32; 0 if none).
  virtual uint32_t cycles() = 0;

 protected:
  ~Clock() = default;
};

/// Everything the firmware touches, by reference (the board owns the single instances).
struct Hal {
  I2cBus& i2c;         // PCA9685 PWM driver, IMU board
  CurrentAdc& adc;     // 12 servo current sensors
  SerialPort& link;    // gamepad frames from the host
  Watchdog& watchdog;  // independent watchdog
  Clock& clock;        // time since boot
};

}  // namespace hyperdog::firmware
