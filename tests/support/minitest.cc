#include "tests/support/minitest.h"

#include <cstring>

#include "firmware/boards/mps2_an500/instruction_counter.h"
#include "firmware/boards/mps2_an500/semihosting.h"

namespace minitest {
namespace {

TestCase* g_first = nullptr;
TestCase* g_last = nullptr;
bool g_current_failed = false;

// "Suite.*", "Suite.Name", "*" or nothing.
bool Matches(const TestCase& test, const char* filter) {
  if (filter == nullptr || std::strcmp(filter, "*") == 0) return true;
  const std::size_t suite_length = std::strlen(test.suite);
  if (std::strncmp(filter, test.suite, suite_length) != 0 || filter[suite_length] != '.') {
    return false;
  }
  const char* rest = filter + suite_length + 1;
  return std::strcmp(rest, "*") == 0 || std::strcmp(rest, test.name) == 0;
}

void WriteTestName(const TestCase& test) {
  Write(test.suite);
  Write(".");
  Write(test.name);
}

}  // namespace

void Register(TestCase* test) {
  if (g_last == nullptr) {
    g_first = test;
  } else {
    g_last->next = test;
  }
  g_last = test;
}

void Write(const char* text) { tactus::board::SemihostWrite(text); }

void WriteUnsigned(unsigned long long value) {
  char digits[24];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  char text[24];
  for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
  text[n] = '\0';
  Write(text);
}

void WriteInteger(long long value) {
  if (value < 0) {
    Write("-");
    WriteUnsigned(static_cast<unsigned long long>(-(value + 1)) + 1u);
  } else {
    WriteUnsigned(static_cast<unsigned long long>(value));
  }
}

void WriteDouble(double value) {
  // Diagnostics only: 12 significant digits in scientific notation.
  if (std::isnan(value)) return Write("nan");
  if (std::isinf(value)) return Write(value < 0 ? "-inf" : "inf");
  if (value < 0) {
    Write("-");
    value = -value;
  }
  if (value == 0.0) return Write("0");
  int exponent = static_cast<int>(std::floor(std::log10(value)));
  double mantissa = value / std::pow(10.0, exponent);
  if (mantissa >= 10.0) {
    mantissa /= 10.0;
    ++exponent;
  }
  auto scaled = static_cast<unsigned long long>(std::llround(mantissa * 1e11));
  if (scaled >= 1000000000000ull) {
    scaled /= 10;
    ++exponent;
  }
  char digits[13];
  for (int i = 11; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + scaled % 10);
    scaled /= 10;
  }
  char text[20];
  text[0] = digits[0];
  text[1] = '.';
  for (int i = 1; i < 12; ++i) text[i + 1] = digits[i];
  text[13] = '\0';
  Write(text);
  Write("e");
  WriteInteger(exponent);
}

Failure::Failure(const char* file, int line, const char* expression) {
  g_current_failed = true;
  Write(file);
  Write(":");
  WriteInteger(line);
  Write(": Failure\n    expected: ");
  Write(expression);
}

Failure::~Failure() { Write("\n"); }

int RunAll(int argc, char** argv) {
  const char* filter = argc > 1 ? argv[1] : nullptr;
  unsigned passed = 0;
  unsigned failed = 0;
  tactus::board::InstructionCounterStart();
  for (TestCase* test = g_first; test != nullptr; test = test->next) {
    if (!Matches(*test, filter)) continue;
    Write("[ RUN      ] ");
    WriteTestName(*test);
    Write("\n");
    g_current_failed = false;
    const std::uint64_t start = tactus::board::InstructionCount();
    test->body();
    const std::uint64_t instructions = tactus::board::InstructionCount() - start;
    Write(g_current_failed ? "[  FAILED  ] " : "[       OK ] ");
    WriteTestName(*test);
    Write(" (");
    WriteUnsigned(instructions);
    Write(" instructions)\n");
    (g_current_failed ? failed : passed) += 1;
  }
  Write("[==========] Cortex-M7 (QEMU mps2-an500): ");
  WriteUnsigned(passed + failed);
  Write(" tests ran\n");
  WriteUnsigned(passed);
  Write(" passed, ");
  WriteUnsigned(failed);
  Write(" failed\n");
  if (passed + failed == 0) {
    Write("no test matched the filter\n");
    return 1;
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace minitest
