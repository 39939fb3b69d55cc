// A bare-metal test harness with GoogleTest's macro dialect: no heap, no exceptions,
// no iostream. Tests register themselves through static nodes; the runner prints
// GoogleTest-style lines and closes with "N passed, N failed".
//
// Supported: TEST, EXPECT/ASSERT_ TRUE FALSE EQ NE LT LE GT GE NEAR, streaming extra
// context with <<, and a test filter: `image Suite.*`, `image Suite.Name`.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace minitest {

struct TestCase {
  const char* suite;
  const char* name;
  void (*body)();
  TestCase* next;
};

void Register(TestCase* test);
struct Registrar {
  explicit Registrar(TestCase* test) { Register(test); }
};

void Write(const char* text);
void WriteInteger(long long value);
void WriteUnsigned(unsigned long long value);
void WriteDouble(double value);

template <typename T>
void WriteValue(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    Write(value ? "true" : "false");
  } else if constexpr (std::is_enum_v<T>) {
    WriteInteger(static_cast<long long>(value));
  } else if constexpr (std::is_floating_point_v<T>) {
    WriteDouble(static_cast<double>(value));
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    WriteInteger(static_cast<long long>(value));
  } else if constexpr (std::is_integral_v<T>) {
    WriteUnsigned(static_cast<unsigned long long>(value));
  } else if constexpr (std::is_convertible_v<T, const char*>) {
    Write(static_cast<const char*>(value));
  } else {
    Write("<value>");
  }
}

// A failure being reported; extra context streams into it, the line ends when it dies.
class Failure {
 public:
  Failure(const char* file, int line, const char* expression);
  ~Failure();
  Failure(const Failure&) = delete;
  Failure& operator=(const Failure&) = delete;
  template <typename A, typename B>
  Failure& Values(const A& a, const B& b) {
    Write("\n    left:  ");
    WriteValue(a);
    Write("\n    right: ");
    WriteValue(b);
    return *this;
  }
  template <typename T>
  Failure& operator<<(const T& value) {
    if (!context_started_) {
      Write("\n    ");
      context_started_ = true;
    }
    WriteValue(value);
    return *this;
  }

 private:
  bool context_started_ = false;
};

// Lets ASSERT_* `return` out of a void test body after reporting.
struct Voidify {
  void operator=(const Failure&) {}
};

int RunAll(int argc, char** argv);

template <typename A, typename B>
bool Near(const A& a, const B& b, double tolerance) {
  return std::fabs(static_cast<double>(a) - static_cast<double>(b)) <= tolerance;
}

}  // namespace minitest

#define MINITEST_NAME_(suite, name) minitest_##suite##_##name
#define TEST(suite, name)                                            \
  static void MINITEST_NAME_(suite, name)();                         \
  static ::minitest::TestCase MINITEST_NAME_(suite, name##_case){    \
      #suite, #name, &MINITEST_NAME_(suite, name), nullptr};         \
  static const ::minitest::Registrar MINITEST_NAME_(                 \
      suite, name##_registrar){&MINITEST_NAME_(suite, name##_case)}; \
  static void MINITEST_NAME_(suite, name)()

#define MINITEST_CHECK_(condition, text, on_fail) \
  if (condition) {                                \
  } else                                          \
    on_fail ::minitest::Failure(__FILE__, __LINE__, text)
#define MINITEST_CMP_(a, op, b, on_fail) \
  MINITEST_CHECK_((a)op(b), #a " " #op " " #b, on_fail).Values((a), (b))

#define MINITEST_NONFATAL_
#define MINITEST_FATAL_ return ::minitest::Voidify() =

#define EXPECT_TRUE(c) MINITEST_CHECK_(static_cast<bool>(c), #c, MINITEST_NONFATAL_)
#define EXPECT_FALSE(c) MINITEST_CHECK_(!static_cast<bool>(c), "!(" #c ")", MINITEST_NONFATAL_)
#define EXPECT_EQ(a, b) MINITEST_CMP_(a, ==, b, MINITEST_NONFATAL_)
#define EXPECT_NE(a, b) MINITEST_CMP_(a, !=, b, MINITEST_NONFATAL_)
#define EXPECT_LT(a, b) MINITEST_CMP_(a, <, b, MINITEST_NONFATAL_)
#define EXPECT_LE(a, b) MINITEST_CMP_(a, <=, b, MINITEST_NONFATAL_)
#define EXPECT_GT(a, b) MINITEST_CMP_(a, >, b, MINITEST_NONFATAL_)
#define EXPECT_GE(a, b) MINITEST_CMP_(a, >=, b, MINITEST_NONFATAL_)
#define EXPECT_NEAR(a, b, tol)                                                     \
  MINITEST_CHECK_(::minitest::Near((a), (b), (tol)), "|" #a " - " #b "| <= " #tol, \
                  MINITEST_NONFATAL_)                                              \
      .Values((a), (b))

#define ASSERT_TRUE(c) MINITEST_CHECK_(static_cast<bool>(c), #c, MINITEST_FATAL_)
#define ASSERT_FALSE(c) MINITEST_CHECK_(!static_cast<bool>(c), "!(" #c ")", MINITEST_FATAL_)
#define ASSERT_EQ(a, b) MINITEST_CMP_(a, ==, b, MINITEST_FATAL_)
#define ASSERT_NE(a, b) MINITEST_CMP_(a, !=, b, MINITEST_FATAL_)
#define ASSERT_LT(a, b) MINITEST_CMP_(a, <, b, MINITEST_FATAL_)
#define ASSERT_LE(a, b) MINITEST_CMP_(a, <=, b, MINITEST_FATAL_)
#define ASSERT_GT(a, b) MINITEST_CMP_(a, >, b, MINITEST_FATAL_)
#define ASSERT_GE(a, b) MINITEST_CMP_(a, >=, b, MINITEST_FATAL_)
#define ASSERT_NEAR(a, b, tol)                                                     \
  MINITEST_CHECK_(::minitest::Near((a), (b), (tol)), "|" #a " - " #b "| <= " #tol, \
                  MINITEST_FATAL_)                                                 \
      .Values((a), (b))
