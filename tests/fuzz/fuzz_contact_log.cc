// libFuzzer: the reader of the paper's record (tactus contact LOG.csv).
// Properties: no crash or undefined behaviour; a rejected log gives one message naming
// the input and a line; an accepted one gives a header and one finite row per contact.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "host/contact_log.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  tactus::host::ContactLogOptions options;
  tactus::host::ContactLogSummary summary;
  const std::string problem =
      tactus::host::ConvertContactLog(in, "input.csv", options, out, summary);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_contact_log", problem, "input.csv");
    return 0;
  }
  const std::string text = out.str();
  long rows = 0;
  for (char c : text) rows += c == '\n' ? 1 : 0;
  if (rows != summary.contacts + 1 || summary.contacts > summary.rows ||
      text.find("nan") != std::string::npos || text.find("inf") != std::string::npos) {
    tactus::fuzz::Fail("fuzz_contact_log", "output rows " + std::to_string(rows) + " for " +
                                               std::to_string(summary.contacts) +
                                               " contacts, or a non-finite value");
  }
  return 0;
}
