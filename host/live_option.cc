#include "host/live_option.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <thread>

namespace tactus::host {
namespace {

constexpr auto kSubscribeSettle = std::chrono::milliseconds(250);

}  // namespace

void AddLiveOptions(CLI::App& app, LiveOption& option) {
  app.add_option("--live", option.text,
                 "[ADDRESS:]PORT: serves the run's channels live over the Foxglove WebSocket "
                 "protocol (address 127.0.0.1 unless given; port 0: any free one, printed)");
  app.add_option("--live-wait", option.wait_s,
                 "S: with --live, waits up to S seconds for a viewer to subscribe before the "
                 "run starts")
      ->capture_default_str();
}

std::string StartLive(const LiveOption& option, const char* command, LiveView& live) {
  if (!(option.wait_s >= 0.0 && option.wait_s <= 3600.0))
    return "--live-wait wants seconds from 0 to 3600";
  if (!option.enabled()) return "";
  std::string address;
  std::uint16_t port = 0;
  std::string problem = ParseLiveAddress(option.text, address, port);
  if (problem.empty()) problem = live.Start(address, port);
  if (!problem.empty()) return problem;
  std::cerr << "tactus " << command << ": live view on ws://" << address << ":" << live.port()
            << " (Foxglove: Open connection, Foxglove WebSocket)" << std::endl;
  return "";
}

void WaitForViewer(const LiveOption& option, const char* command, LiveView& live) {
  if (!option.enabled()) return;
  if (option.wait_s > 0.0) {
    std::cerr << "tactus " << command << ": waiting up to " << option.wait_s
              << " s for a live viewer" << std::endl;
    const bool viewer = live.WaitForSubscriber(
        std::chrono::milliseconds(static_cast<long long>(option.wait_s * 1e3)));
    // A viewer subscribes channel by channel (Foxglove: one request each): the rest of its
    // requests come within this of the first.
    if (viewer) std::this_thread::sleep_for(kSubscribeSettle);
    std::cerr << "tactus " << command << ": " << (viewer ? "a viewer subscribed" : "no viewer came")
              << "; the run starts" << std::endl;
  }
  live.Status("run started");
}

void StopLive(const LiveOption& option, const char* command, LiveView& live) {
  if (!option.enabled()) return;
  live.Stop();
  std::cerr << "tactus " << command << ": live view: " << live.sent() << " messages sent, "
            << live.dropped() << " dropped (a viewer too slow)\n";
}

}  // namespace tactus::host
