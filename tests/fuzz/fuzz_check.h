// What every harness checks besides libFuzzer's own crash, leak and UB detection: a broken
// property aborts with one line naming the harness.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace tactus::fuzz {

[[noreturn]] inline void Fail(const char* harness, const std::string& what) {
  std::fprintf(stderr, "%s: property violated: %s\n", harness, what.c_str());
  std::abort();
}

// A loader's rejection must be one message that starts with the input's name.
inline void ExpectNamesInput(const char* harness, const std::string& problem,
                             const std::string& name) {
  if (problem.rfind(name, 0) != 0)
    Fail(harness, "a message that does not name the file: " + problem);
}

}  // namespace tactus::fuzz
