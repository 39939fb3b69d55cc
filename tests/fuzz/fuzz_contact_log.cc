// libFuzzer: the reader of the paper's record (tactus contact LOG.csv).
// Properties: no crash or undefined behaviour; a rejected log gives one message naming
// the input and a line; an accepted one gives a header and one finite row per contact.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "host/contact_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  tactus::host::ContactLogOptions options;
  tactus::host::ContactLogSummary summary;
  const std::string problem =
      tactus::host::ConvertContactLog(in, "input.csv", options, out, summary);
  if (!problem.empty()) {
    if (problem.rfind("input.csv", 0) != 0) {
      __builtin_printf("fuzz_contact_log: a message that does not name the file: %s\n",
                       problem.c_str());
      std::abort();
    }
    return 0;
  }
  const std::string text = out.str();
  long rows = 0;
  for (char c : text) rows += c == '\n' ? 1 : 0;
  if (rows != summary.contacts + 1 || summary.contacts > summary.rows ||
      text.find("nan") != std::string::npos || text.find("inf") != std::string::npos) {
    __builtin_printf("fuzz_contact_log: output rows %ld for %ld contacts, or a non-finite value\n",
                     rows, summary.contacts);
    std::abort();
  }
  return 0;
}
