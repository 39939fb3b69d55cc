// The few C-library hooks a bare-metal image can still reach, answered without a heap
// or an OS. assert() and Eigen's eigen_assert end here: report and fail the run.

#include "firmware/boards/mps2_an500/semihosting.h"

extern "C" [[noreturn]] void __assert_func(const char* file, int line, const char* function,
                                           const char* expression) {
  char line_text[12];
  int n = 0;
  char digits[12];
  unsigned value = line < 0 ? 0u : static_cast<unsigned>(line);
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0 && n < 11);
  for (int i = 0; i < n; ++i) line_text[i] = digits[n - 1 - i];
  line_text[n] = '\0';
  using tactus::board::SemihostWrite;
  SemihostWrite("\n*** assertion failed: ");
  SemihostWrite(expression != nullptr ? expression : "?");
  SemihostWrite(" at ");
  SemihostWrite(file != nullptr ? file : "?");
  SemihostWrite(":");
  SemihostWrite(line_text);
  SemihostWrite(" in ");
  SemihostWrite(function != nullptr ? function : "?");
  SemihostWrite("\n");
  tactus::board::SemihostExit(4);
}

// There is no heap. If anything reaches malloc, this keeps the link going so that
// cmake/CheckNoHeap.cmake can name the culprit instead of a bare "undefined `end'".
// With --gc-sections it is not even in an image that never allocates.
extern "C" void* _sbrk(int) { return reinterpret_cast<void*>(-1); }
