// The re-zero (issue 23's skills): the tool held still while the signal conditioner takes
// the F/T bias again (contact/conditioning.h). The conditioner needs a request and a few
// cycles to begin; the skill holds for kMinCycles before it trusts the conditioner's "done".
//
// The explorer owns what the re-zero leads to (a side search or a top touch: two states);
// this class asks for it and says when it is over. Allocation-free.
#pragma once

#include <cstdint>

namespace tactus::explore {

class Rezero {
 public:
  // Held at least this many cycles past the request: the conditioner's flag is raised on
  // the cycle after it takes the request, so the first cycles cannot read it.
  static constexpr int kMinCycles = 2;

  enum class Progress : std::uint8_t { kHolding, kDone };

  void Begin() { cycles_ = 0; }
  // One cycle: `rezeroing`, the conditioner is still at it.
  Progress Update(bool rezeroing) {
    return ++cycles_ > kMinCycles && !rezeroing ? Progress::kDone : Progress::kHolding;
  }

 private:
  int cycles_ = 0;
};

}  // namespace tactus::explore
