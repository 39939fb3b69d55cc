// UART0 of mps2-an500: an ARM CMSDK APB UART (registers DATA 0x00, STATE 0x04: bit 0 TX
// full, bit 1 RX full; CTRL 0x08: bit 0 TX enable, bit 1 RX enable; BAUDDIV 0x10), polled.
// QEMU connects it to its first -serial backend (docs/target.md: processor-in-the-loop).
#pragma once

#include <cstddef>
#include <cstdint>

namespace tactus::board {

void UartInit();
void UartWrite(const std::uint8_t* data, std::size_t length);
// Blocks until one byte has arrived.
std::uint8_t UartReadByte();

}  // namespace tactus::board
