// ARM semihosting (the debugger-call ABI QEMU implements): console output, the
// command line, and the exit status that reaches the host shell.
#pragma once

#include <cstddef>

namespace tactus::board {

void SemihostWrite(const char* text, std::size_t length);
void SemihostWrite(const char* text);  // NUL-terminated
// Fills buffer with the command line QEMU was given (-semihosting-config arg=...).
// Returns false when the host does not provide one.
bool SemihostCommandLine(char* buffer, std::size_t capacity);
[[noreturn]] void SemihostExit(int status);

}  // namespace tactus::board
