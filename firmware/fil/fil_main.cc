// Firmware-in-the-loop image for mps2-an500 (QEMU): the core's Controller with the
// simulated rig compiled in, running a shortened exploration (hal/harness/fil_run.h) and
// streaming its transitions and contacts over semihosting. Each Controller::Step is
// counted in instructions (SysTick under -icount shift=0) and reported by the explorer's
// state, split into sample-only steps and arm-cycle steps (solver, explorer, trajectory,
// IK); the stack's high-water mark is measured by painting it.
//
//   qemu-m7 fil_explore_m7.elf [object=NAME] [seed=N] [planes=N] [steps=N] [budget=INSTRUCTIONS]
//
// planes: stop once this many have closed (default 3; 99: the whole exploration);
// steps: at the latest after this many 1 kHz steps (default 120,000).
//
// Exit status: 0 done, 1 a step over the budget, 2 bad arguments or the run could not start.
#include <cstdint>
#include <cstring>

#include "firmware/boards/mps2_an500/instruction_counter.h"
#include "firmware/boards/mps2_an500/semihosting.h"
#include "hal/harness/fil_run.h"

extern std::uint32_t __stack_bottom, __stack_top;

namespace {

using tactus::explore::State;

constexpr std::uint32_t kPaint = 0xA5C3E1F7u;
constexpr int kStates = static_cast<int>(State::kDone) + 1;

struct Cost {
  std::uint64_t count = 0, sum = 0, max = 0;
  void Add(std::uint64_t c) {
    ++count;
    sum += c;
    if (c > max) max = c;
  }
};

class Sink final : public tactus::harness::FilSink {
 public:
  void Line(const char* text, std::size_t length) override {
    tactus::board::SemihostWrite(text, length);
  }
  void StepCost(State state, bool arm_cycle, std::uint64_t cost) override {
    cost_[static_cast<int>(state)][arm_cycle ? 1 : 0].Add(cost);
    all_.Add(cost);
  }
  const Cost& cost(int state, int arm) const { return cost_[state][arm]; }
  const Cost& all() const { return all_; }

 private:
  Cost cost_[kStates][2];
  Cost all_;
};

Sink g_sink;

void Write(const char* text) { tactus::board::SemihostWrite(text); }

void WriteCost(const char* what, const char* kind, const Cost& c) {
  char line[160];
  char* p = line;
  using tactus::harness::AppendText;
  using tactus::harness::AppendUnsigned;
  AppendText(p, "P ");
  AppendText(p, what);
  AppendText(p, " ");
  AppendText(p, kind);
  AppendText(p, " steps ");
  AppendUnsigned(p, c.count);
  AppendText(p, " mean ");
  AppendUnsigned(p, c.count > 0 ? c.sum / c.count : 0);
  AppendText(p, " max ");
  AppendUnsigned(p, c.max);
  AppendText(p, "\n");
  tactus::board::SemihostWrite(line, static_cast<std::size_t>(p - line));
}

bool ParseUnsigned(const char* text, std::uint64_t& value) {
  if (*text == '\0') return false;
  value = 0;
  for (; *text != '\0'; ++text) {
    if (*text < '0' || *text > '9' || value > 1'000'000'000'000ull) return false;
    value = value * 10 + static_cast<std::uint64_t>(*text - '0');
  }
  return true;
}

// Paints the unused stack below the current frame (with a margin) so the high-water
// mark can be read after the run.
__attribute__((noinline)) void PaintStack() {
  std::uint32_t here = 0;
  auto* top = reinterpret_cast<std::uint32_t*>(reinterpret_cast<std::uintptr_t>(&here) - 256);
  for (std::uint32_t* w = &__stack_bottom; w < top; ++w) *w = kPaint;
}

std::uint32_t StackUsedBytes() {
  const std::uint32_t* w = &__stack_bottom;
  while (w < &__stack_top && *w == kPaint) ++w;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(w));
}

}  // namespace

int main(int argc, char** argv) {
  tactus::harness::FilOptions options;
  std::uint64_t budget = 0;  // 0: not checked
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    std::uint64_t v = 0;
    if (std::strncmp(a, "object=", 7) == 0) {
      options.object = a + 7;
    } else if (std::strncmp(a, "seed=", 5) == 0 && ParseUnsigned(a + 5, v)) {
      options.seed = v;
    } else if (std::strncmp(a, "planes=", 7) == 0 && ParseUnsigned(a + 7, v) && v > 0 && v < 100) {
      options.planes = static_cast<std::uint32_t>(v);
    } else if (std::strncmp(a, "steps=", 6) == 0 && ParseUnsigned(a + 6, v) && v > 0) {
      options.max_steps = v;
    } else if (std::strncmp(a, "budget=", 7) == 0 && ParseUnsigned(a + 7, v)) {
      budget = v;
    } else {
      Write("fil: bad argument '");
      Write(a);
      Write("' (object=NAME seed=N planes=1..99 steps=N budget=INSTRUCTIONS)\n");
      return 2;
    }
  }
  PaintStack();
  tactus::board::InstructionCounterStart();
  const tactus::Status s =
      tactus::harness::RunFil(options, g_sink, &tactus::board::InstructionCount);
  if (s != tactus::Status::kOk) {
    Write("fil: the run could not start (unknown object or bad configuration)\n");
    return 2;
  }
  for (int state = 0; state < kStates; ++state) {
    for (int arm = 0; arm < 2; ++arm) {
      const Cost& c = g_sink.cost(state, arm);
      if (c.count > 0) {
        WriteCost(tactus::explore::StateName(static_cast<State>(state)), arm ? "arm" : "sample", c);
      }
    }
  }
  WriteCost("all", "all", g_sink.all());
  char line[96];
  char* p = line;
  tactus::harness::AppendText(p, "M controller_bytes ");
  tactus::harness::AppendUnsigned(p, tactus::harness::ControllerStateBytes());
  tactus::harness::AppendText(p, " stack_used_bytes ");
  tactus::harness::AppendUnsigned(p, StackUsedBytes());
  tactus::harness::AppendText(p, "\n");
  tactus::board::SemihostWrite(line, static_cast<std::size_t>(p - line));
  if (budget > 0 && g_sink.all().max > budget) {
    Write("fil: a control step took more instructions than the budget\n");
    return 1;
  }
  return 0;
}
