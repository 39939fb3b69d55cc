// libFuzzer: the MCAP reader (host/mcap_reader.h) behind tactus replay --live, zstd chunks
// included.
// Properties: no crash or undefined behaviour; a rejection is one message naming the input;
// channels are filed under their own ids.
#include <cstddef>
#include <cstdint>
#include <string>

#include "host/mcap_reader.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tactus::host::McapContents mcap;
  const std::string problem = tactus::host::ReadMcap(
      std::string(reinterpret_cast<const char*>(data), size), "input.mcap", mcap);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_mcap", problem, "input.mcap");
    return 0;
  }
  for (const auto& [id, channel] : mcap.channels)
    if (channel.id != id) tactus::fuzz::Fail("fuzz_mcap", "a channel filed under another id");
  return 0;
}
