// The live view: a run's channels served as the run goes over the Foxglove WebSocket protocol
// (https://github.com/foxglove/ws-protocol, subprotocol foxglove.websocket.v1), so that
// Foxglove (Open connection, Foxglove WebSocket, ws://127.0.0.1:PORT) draws it live.
//   on connect  the server sends serverInfo, then advertise with every channel
//   subscribe   the client names channels; each message on them then comes as a binary
//               frame: opcode 0x01, uint32 subscription id, uint64 log time (ns), payload
// Bound to the loopback address unless another is given. One I/O thread (Boost.Asio and
// Boost.Beast) serves every client; Publish() only hands a message to it, so the run's loop
// never waits for a client. A client that reads too slowly loses messages (counted) once
// kMaxQueuedBytes wait for it.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>  // before Boost: 1.74's asio/awaitable.hpp uses std::exchange unincluded

namespace tactus::host {

struct LiveChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         // "cdr", "json"
  std::string schema_name;      // "geometry_msgs/msg/WrenchStamped"
  std::string schema_encoding;  // "ros2msg", "jsonschema"
  std::string schema;           // its text
  // Its last message goes to each new subscriber too, as ROS 2's transient local (/tf_static).
  bool latched = false;
};

class LiveView {
 public:
  static constexpr std::size_t kMaxQueuedBytes = std::size_t{16} << 20;  // a client's backlog

  LiveView();
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  // Binds `address`:`port` (0: any free port) and starts serving. "" or the problem.
  std::string Start(const std::string& address, std::uint16_t port);
  std::uint16_t port() const;
  // Adds a channel; clients connected now are sent its advertisement too.
  void Advertise(const LiveChannel& channel);
  // A message on `channel` to every client subscribed to it. Thread-safe; never blocks.
  void Publish(std::uint32_t channel, std::uint64_t log_time_ns, std::string_view payload);
  // An info status message to every client (e.g. "run started").
  void Status(const std::string& message);
  // Waits until a client has subscribed to a channel, or `timeout`; true if one has.
  bool WaitForSubscriber(std::chrono::milliseconds timeout);
  // Closes every connection and stops the thread (the destructor does it too).
  void Stop();

  std::uint64_t sent() const;     // message frames handed to clients' sockets
  std::uint64_t dropped() const;  // lost to a slow client's full backlog

  struct Impl;  // the server (host/live_view.cc)

 private:
  std::unique_ptr<Impl> impl_;
};

// "PORT" or "ADDRESS:PORT" (IPv4) into its parts; "" or the problem.
std::string ParseLiveAddress(const std::string& text, std::string& address, std::uint16_t& port);

}  // namespace tactus::host
