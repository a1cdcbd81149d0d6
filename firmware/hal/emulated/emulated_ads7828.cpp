#include "emulated_ads7828.hpp"

namespace hyperdog::firmware::emulated {

bool EmulatedAds7828::on_write(const uint8_t* data, size_t len) {
  if (len != 1 || !(data[0] & 0x80)) return false;  // one command byte, single-ended (SD = 1)
  // C2 selects odd inputs, C1 C0 the pair (datasheet table 2).
  selected_ = ((data[0] >> 6) & 1) | (((data[0] >> 4) & 3) << 1);
  have_command_ = true;
  return true;
}

bool EmulatedAds7828::on_read(uint8_t* data, size_t len) {
  if (!have_command_) return false;
  const uint16_t c = codes_[selected_];
  for (size_t i = 0; i < len; ++i) data[i] = i % 2 == 0 ? static_cast<uint8_t>(c >> 8) : static_cast<uint8_t>(c & 0xFF);
  ++conversions_;
  return true;
}

}  // namespace hyperdog::firmware::emulated
