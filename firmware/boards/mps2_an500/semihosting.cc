#include "firmware/boards/mps2_an500/semihosting.h"

#include <cstdint>
#include <cstring>

namespace tactus::board {
namespace {

constexpr std::uint32_t kSysWrite = 0x05;
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;
constexpr std::uint32_t kSysOpen = 0x01;
constexpr std::uint32_t kOpenModeWrite = 4;  // "w": ":tt" opened so is the console output

std::uint32_t SemihostCall(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

std::uint32_t ConsoleHandle() {
  static std::uint32_t handle = 0xFFFFFFFFu;
  if (handle == 0xFFFFFFFFu) {
    static const char kConsole[] = ":tt";
    const std::uint32_t block[3] = {
        static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(kConsole)), kOpenModeWrite,
        sizeof kConsole - 1};
    handle = SemihostCall(kSysOpen, block);
  }
  return handle;
}

}  // namespace

void SemihostWrite(const char* text, std::size_t length) {
  const std::uint32_t block[3] = {
      ConsoleHandle(), static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(text)),
      static_cast<std::uint32_t>(length)};
  static_cast<void>(SemihostCall(kSysWrite, block));
}

void SemihostWrite(const char* text) { SemihostWrite(text, std::strlen(text)); }

bool SemihostCommandLine(char* buffer, std::size_t capacity) {
  std::uint32_t block[2] = {static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(buffer)),
                            static_cast<std::uint32_t>(capacity)};
  return SemihostCall(kSysGetCmdline, block) == 0;
}

void SemihostExit(int status) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  static_cast<void>(SemihostCall(kSysExitExtended, block));
  // Hosts without SYS_EXIT_EXTENDED: the plain call can only say success or failure.
  static_cast<void>(SemihostCall(
      kSysExit,
      reinterpret_cast<const void*>(status == 0 ? kAdpStoppedApplicationExit : 0x20023u)));
  for (;;) {
  }
}

}  // namespace tactus::board
