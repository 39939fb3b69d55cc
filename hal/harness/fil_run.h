// The firmware-in-the-loop run: a shortened exploration of a built-in object on the
// simulated rig, its state transitions and contacts written as text lines that are
// byte-for-byte comparable between builds (doubles as the 16 hex digits of their IEEE-754
// bits). The M7 image (firmware/fil/) and the host twin (tests/target/fil_host.cc) both
// run this; the equivalence test compares their lines. Heap-free.
//
// Lines (one record each, '\n'-terminated):
//   T <step> <state> <reason>                     a state transition
//   C <step> <x> <y> <z> <nx> <ny> <nz> <fn>      a recorded contact (m, outward normal, N)
//   E <step> <planes> <contacts> <trip>           the end of the run
// <step> is the 1 kHz step index in decimal; names as explore::StateName / ReasonName.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/controller.h"

namespace tactus::harness {

struct FilOptions {
  const char* object = "bottle";
  std::uint64_t seed = 1;
  std::uint32_t planes = 3;          // stop once this many planes have closed
  std::uint64_t max_steps = 120000;  // and at the latest after this many steps (120 s)
};

// Receives the run's lines and, when the target counts them, each controller step's cost.
class FilSink {
 public:
  virtual void Line(const char* text, std::size_t length) = 0;
  // The cost of one Controller::Step (instructions on the target), with the explorer's
  // state before the step and whether the step ran the arm cycle (solver, explorer,
  // trajectory, IK).
  virtual void StepCost(explore::State state, bool arm_cycle, std::uint64_t cost) {
    static_cast<void>(state);
    static_cast<void>(arm_cycle);
    static_cast<void>(cost);
  }

 protected:
  ~FilSink() = default;
};

// A counter read before and after each Controller::Step (nullptr: none).
using CostCounter = std::uint64_t (*)();

// Runs the exploration; kOk when it ran (whether or not it reached `planes`), else why it
// could not start (kInvalidArgument: unknown object or bad configuration).
Status RunFil(const FilOptions& options, FilSink& sink, CostCounter counter = nullptr);

// The bytes of the Controller the run steps (its whole state: statically allocated).
std::size_t ControllerStateBytes();

// Formatting, shared with the host's comparison: `value` as 16 lowercase hex digits.
void AppendHex(char*& out, double value);
void AppendUnsigned(char*& out, std::uint64_t value);
void AppendText(char*& out, const char* text);

}  // namespace tactus::harness
