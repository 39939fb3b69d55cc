// Reset and exception entry for mps2-an500 (Cortex-M7, FPv5-D16): enable the FPU,
// lay out .data and .bss, run the static initialisers, call main with the
// semihosting command line, and hand main's status to the host.
#include <cstdint>
#include <cstring>

#include "firmware/boards/mps2_an500/semihosting.h"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main(int argc, char** argv);
void tactus_reset_handler();
void tactus_systick_handler();
// -nostartfiles drops crti/crtn; newlib's pieces that still name these get empty ones.
void _init() {}
void _fini() {}
}

namespace {

constexpr int kMaxArgs = 16;
char g_command_line[256];
char* g_argv[kMaxArgs + 1];

int SplitCommandLine() {
  if (!tactus::board::SemihostCommandLine(g_command_line, sizeof g_command_line)) {
    g_argv[0] = nullptr;
    return 0;
  }
  int argc = 0;
  char* p = g_command_line;
  while (*p != '\0' && argc < kMaxArgs) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    g_argv[argc++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  g_argv[argc] = nullptr;
  return argc;
}

[[noreturn]] void Fault(const char* what) {
  tactus::board::SemihostWrite(what);
  tactus::board::SemihostExit(3);
}

void HardFaultHandler() { Fault("\n*** HardFault on the Cortex-M7 image\n"); }
void MemManageHandler() { Fault("\n*** MemManage fault on the Cortex-M7 image\n"); }
void BusFaultHandler() { Fault("\n*** BusFault on the Cortex-M7 image\n"); }
void UsageFaultHandler() { Fault("\n*** UsageFault on the Cortex-M7 image\n"); }
void UnexpectedHandler() { Fault("\n*** unexpected interrupt on the Cortex-M7 image\n"); }

}  // namespace

extern "C" void tactus_reset_handler() {
  // Full access to CP10/CP11 before the first floating-point instruction.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  // Fault handlers of their own, so a crash fails a test at once instead of hanging.
  volatile std::uint32_t& shcsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED24u);
  shcsr = shcsr | (0x7u << 16);

  const auto data_bytes = static_cast<std::size_t>(reinterpret_cast<char*>(&__data_end) -
                                                   reinterpret_cast<char*>(&__data_start));
  std::memcpy(&__data_start, &__data_load, data_bytes);
  const auto bss_bytes = static_cast<std::size_t>(reinterpret_cast<char*>(&__bss_end) -
                                                  reinterpret_cast<char*>(&__bss_start));
  std::memset(&__bss_start, 0, bss_bytes);

  for (auto* f = __preinit_array_start; f != __preinit_array_end; ++f) (*f)();
  for (auto* f = __init_array_start; f != __init_array_end; ++f) (*f)();

  const int argc = SplitCommandLine();
  tactus::board::SemihostExit(main(argc, g_argv));
}

// The vector table: initial stack pointer, reset, the system exceptions, SysTick.
using Handler = void (*)();
extern "C" __attribute__((section(".isr_vector"), used))
const Handler tactus_vector_table[16 + 32] = {
    reinterpret_cast<Handler>(&__stack_top),
    tactus_reset_handler,
    UnexpectedHandler,  // NMI
    HardFaultHandler,
    MemManageHandler,
    BusFaultHandler,
    UsageFaultHandler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    UnexpectedHandler,  // SVCall
    UnexpectedHandler,  // DebugMonitor
    nullptr,
    UnexpectedHandler,  // PendSV
    tactus_systick_handler,
    // External interrupts 0..31: none are enabled.
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
    UnexpectedHandler,
};
