// A throughput probe of QEMU's emulated UART0 (not part of any test): reads 64 bytes,
// answers 16, until a frame starting with 'Q'. Driven by tests/target/uart-throughput.
#include <cstdint>

#include "firmware/boards/mps2_an500/uart.h"

int main(int, char**) {
  tactus::board::UartInit();
  std::uint8_t buf[64];
  for (;;) {
    for (std::uint8_t& b : buf) b = tactus::board::UartReadByte();
    if (buf[0] == 'Q') return 0;
    tactus::board::UartWrite(buf, 16);
  }
}
