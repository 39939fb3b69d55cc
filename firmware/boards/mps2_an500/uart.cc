#include "firmware/boards/mps2_an500/uart.h"

namespace tactus::board {
namespace {

constexpr std::uintptr_t kUart0 = 0x40004000u;
constexpr std::uint32_t kTxFull = 1u << 0;
constexpr std::uint32_t kRxFull = 1u << 1;
constexpr std::uint32_t kTxEnable = 1u << 0;
constexpr std::uint32_t kRxEnable = 1u << 1;

volatile std::uint32_t& Register(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kUart0 + offset);
}

}  // namespace

void UartInit() {
  Register(0x10) = 16;  // BAUDDIV: the smallest the CMSDK UART accepts
  Register(0x08) = kTxEnable | kRxEnable;
}

void UartWrite(const std::uint8_t* data, std::size_t length) {
  for (std::size_t i = 0; i < length; ++i) {
    while ((Register(0x04) & kTxFull) != 0) {
    }
    Register(0x00) = data[i];
  }
}

std::uint8_t UartReadByte() {
  while ((Register(0x04) & kRxFull) == 0) {
  }
  return static_cast<std::uint8_t>(Register(0x00) & 0xffu);
}

}  // namespace tactus::board
