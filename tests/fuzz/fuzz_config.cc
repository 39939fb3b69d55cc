// libFuzzer: the TOML configuration reader (host/config.h).
// Properties: no crash, leak or UB; a rejection is one message naming the input; an
// accepted configuration dumps to TOML that reads back to the same dump.
#include <cstddef>
#include <cstdint>
#include <string>

#include "host/config.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tactus::host::HostConfig config;
  const std::string problem = tactus::host::ParseConfigText(text, "input.toml", config);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_config", problem, "input.toml");
    return 0;
  }
  const std::string dump = tactus::host::DumpConfig(config);
  tactus::host::HostConfig back;
  const std::string again = tactus::host::ParseConfigText(dump, "dump.toml", back);
  if (!again.empty()) tactus::fuzz::Fail("fuzz_config", "the dump does not read back: " + again);
  if (tactus::host::DumpConfig(back) != dump)
    tactus::fuzz::Fail("fuzz_config", "the dump read back differs");
  return 0;
}
