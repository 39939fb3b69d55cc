// The --live and --live-wait options the commands share (explore, teleop): parse them,
// start the live view (host/live_view.h), wait for a viewer, and say what it sent.
#pragma once

#include <string>

#include "host/live_view.h"

namespace CLI {
class App;
}

namespace tactus::host {

struct LiveOption {
  std::string text;     // "[ADDRESS:]PORT"; "" for no live view
  double wait_s = 0.0;  // before the run starts, for a viewer to subscribe
  bool enabled() const { return !text.empty(); }
};

void AddLiveOptions(CLI::App& app, LiveOption& option);
// Checks the options and, if asked, starts `live` and prints its URL as "tactus COMMAND:
// live view on ws://...". "" or the problem.
std::string StartLive(const LiveOption& option, const char* command, LiveView& live);
// With --live-wait, waits for a viewer (its first subscription, then 250 ms for the rest),
// and says whether one came; then sends the status "run started".
void WaitForViewer(const LiveOption& option, const char* command, LiveView& live);
// Closes the connections once the clients have what was sent; prints the counts.
void StopLive(const LiveOption& option, const char* command, LiveView& live);

}  // namespace tactus::host
