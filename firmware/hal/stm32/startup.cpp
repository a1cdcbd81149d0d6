// Reset handler and vector table of the STM32F407 (16 core exceptions + 82 interrupts):
// enable the FPU, copy .data, zero .bss, run static constructors, call main.
#include <cstdint>

#include "regs.hpp"

extern "C" {
// Linker-script symbols (stm32f407.ld).
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];
extern uint32_t _estack[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();

void Reset_Handler();
// Anything unexpected parks the core; the independent watchdog then resets it.
void Default_Handler() {
  for (;;) {
  }
}
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void USART1_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART3_IRQHandler() __attribute__((weak, alias("Default_Handler")));

// The C++ runtime hooks a bare-metal image needs (no heap, no exceptions).
void __cxa_pure_virtual() {
  Default_Handler();
}
void* __dso_handle = nullptr;
}

namespace {

using Handler = void (*)();
constexpr int kNumVectors = 16 + hyperdog::firmware::stm32::kNumIrqs;

/// Initial stack pointer, then the handlers (index = exception number - 1).
struct VectorTable {
  const void* stack_top;
  Handler handlers[kNumVectors - 1];
};

constexpr VectorTable make_vectors() {
  VectorTable t{_estack, {}};
  for (Handler& h : t.handlers) h = Default_Handler;
  t.handlers[0] = Reset_Handler;
  t.handlers[1] = NMI_Handler;
  t.handlers[2] = HardFault_Handler;
  t.handlers[3] = MemManage_Handler;
  t.handlers[4] = BusFault_Handler;
  t.handlers[5] = UsageFault_Handler;
  t.handlers[10] = SVC_Handler;
  t.handlers[11] = DebugMon_Handler;
  t.handlers[13] = PendSV_Handler;
  t.handlers[14] = SysTick_Handler;
  t.handlers[15 + hyperdog::firmware::stm32::kIrqUsart1] = USART1_IRQHandler;
  t.handlers[15 + hyperdog::firmware::stm32::kIrqUsart3] = USART3_IRQHandler;
  return t;
}

}  // namespace

__attribute__((section(".isr_vector"), used)) constinit const VectorTable g_vectors = make_vectors();

extern "C" void Reset_Handler() {
  // FPU: full access to CP10/CP11, before any floating-point instruction.
  hyperdog::firmware::stm32::Reg& cpacr =
      *reinterpret_cast<hyperdog::firmware::stm32::Reg*>(hyperdog::firmware::stm32::kCpacrAddr);
  cpacr = cpacr | (0xFu << 20);
  __asm__ volatile("dsb\n isb" ::: "memory");
  // .data from flash, .bss zeroed.
  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) *dst++ = *src++;
  for (uint32_t* dst = _sbss; dst < _ebss;) *dst++ = 0;
  // Static constructors.
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  main();
  Default_Handler();
}
