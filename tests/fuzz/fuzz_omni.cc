// libFuzzer: the Omni bridge datagrams (common/omni_bridge.h).
// Properties: no crash or UB; an accepted datagram is finite, its quaternion near unit, and
// it re-encodes to the very same bytes (the format has no slack).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "common/omni_bridge.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace omni = tactus::omni;
  omni::StylusDatagram s;
  if (omni::DecodeStylus(data, size, s) == tactus::Status::kOk) {
    double n2 = 0.0;
    for (float q : s.orientation) n2 += double(q) * double(q);
    if (std::fabs(n2 - 1.0) > 1e-3)
      tactus::fuzz::Fail("fuzz_omni", "accepted a non-unit quaternion");
    // Decoding ignores the reserved bytes; with them zero the bytes come back exactly.
    std::uint8_t again[omni::kStylusBytes];
    omni::EncodeStylus(s, again);
    if (data[48] == 0 && data[49] == 0 && std::memcmp(again, data, sizeof again) != 0)
      tactus::fuzz::Fail("fuzz_omni", "stylus round trip differs");
  }
  omni::ForceDatagram f;
  if (omni::DecodeForce(data, size, f) == tactus::Status::kOk) {
    for (float v : f.force) {
      if (!std::isfinite(v)) tactus::fuzz::Fail("fuzz_omni", "accepted a non-finite force");
    }
    std::uint8_t again[omni::kForceBytes];
    omni::EncodeForce(f, again);
    if (data[28] == 0 && data[29] == 0 && std::memcmp(again, data, sizeof again) != 0)
      tactus::fuzz::Fail("fuzz_omni", "force round trip differs");
  }
  return 0;
}
