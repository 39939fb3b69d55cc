#include "host/live_view.h"

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <charconv>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>
#include <vector>

namespace tactus::host {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::uint8_t kMessageData = 0x01;  // the server's binary opcode for a message
// How long Stop() lets clients take what is queued for them before it closes the sockets.
constexpr auto kDrainTime = std::chrono::seconds(2);

nlohmann::json ChannelJson(const LiveChannel& c) {
  return {{"id", c.id},
          {"topic", c.topic},
          {"encoding", c.encoding},
          {"schemaName", c.schema_name},
          {"schema", c.schema},
          {"schemaEncoding", c.schema_encoding}};
}

std::string Advertisement(const std::vector<LiveChannel>& channels) {
  nlohmann::json list = nlohmann::json::array();
  for (const LiveChannel& c : channels) list.push_back(ChannelJson(c));
  return nlohmann::json{{"op", "advertise"}, {"channels", list}}.dump();
}

void PutLittleEndian(std::string& s, std::uint64_t v, unsigned bytes) {
  for (unsigned i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8u * i)) & 0xFFu));
}

}  // namespace

class LiveSession;

struct LiveView::Impl {
  net::io_context ioc;
  std::optional<net::executor_work_guard<net::io_context::executor_type>> work;
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  std::uint16_t port = 0;
  // The I/O thread's own: the channels so far and the clients.
  std::vector<LiveChannel> channels;
  struct Last {
    std::uint64_t t_ns;
    std::shared_ptr<const std::string> payload;
  };
  std::map<std::uint32_t, Last> latched;  // the last message of each latched channel
  std::set<std::shared_ptr<LiveSession>> sessions;
  bool stopping = false;
  net::steady_timer drain{ioc};  // Stop()'s limit on the clients' last messages
  // Shared with the caller's thread.
  std::mutex mutex;
  std::condition_variable subscribed_cv;
  bool subscribed = false;
  std::atomic<std::uint64_t> sent{0}, dropped{0};

  void Accept();
  void Subscribed() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      subscribed = true;
    }
    subscribed_cv.notify_all();
  }
};

class LiveSession : public std::enable_shared_from_this<LiveSession> {
 public:
  LiveSession(tcp::socket socket, LiveView::Impl& owner) : ws_(std::move(socket)), owner_(owner) {}

  void Run() {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
      response.set(beast::http::field::sec_websocket_protocol, kSubprotocol);
      response.set(beast::http::field::server, "tactus");
    }));
    ws_.async_accept([self = shared_from_this()](beast::error_code ec) { self->OnAccept(ec); });
  }

  // The messages of `channel` to each of this client's subscriptions to it.
  void Deliver(std::uint32_t channel, std::uint64_t t_ns,
               const std::shared_ptr<const std::string>& payload) {
    if (!open_) return;
    for (const auto& [subscription, subscribed] : subscriptions_)
      if (subscribed == channel) Frame(subscription, t_ns, *payload);
  }

  void SendText(std::string text) {
    if (open_) Send(std::move(text), false);
  }

  // Closes once what is queued has gone (Stop()).
  void CloseWhenDrained() {
    closing_ = true;
    if (open_ && queue_.empty()) CloseHandshake();
  }

  void Abort() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

 private:
  struct Out {
    std::string bytes;
    bool binary;
  };

  void OnAccept(beast::error_code ec) {
    if (ec) return End();
    open_ = true;
    const nlohmann::json info = {{"op", "serverInfo"},
                                 {"name", "tactus"},
                                 {"capabilities", nlohmann::json::array()},
                                 {"supportedEncodings", nlohmann::json::array()},
                                 {"metadata", nlohmann::json::object()}};
    Send(info.dump(), false);
    Send(Advertisement(owner_.channels), false);
    Read();
  }

  void Read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->OnRead(ec);
    });
  }

  void OnRead(beast::error_code ec) {
    if (ec) return End();
    if (ws_.got_text()) Handle(beast::buffers_to_string(buffer_.data()));
    buffer_.consume(buffer_.size());
    Read();
  }

  // subscribe and unsubscribe; the protocol's other requests are not offered (no
  // capabilities), and what does not parse is ignored.
  void Handle(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return;
    const std::string op = j.value("op", "");
    if (op == "subscribe" && j.contains("subscriptions") && j["subscriptions"].is_array()) {
      bool any = false;
      for (const nlohmann::json& s : j["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
            !s["id"].is_number_unsigned() || !s["channelId"].is_number_unsigned())
          continue;
        const auto id = s["id"].get<std::uint32_t>();
        const auto channel = s["channelId"].get<std::uint32_t>();
        subscriptions_[id] = channel;
        any = true;
        const auto last = owner_.latched.find(channel);
        if (last != owner_.latched.end()) Frame(id, last->second.t_ns, *last->second.payload);
      }
      if (any) owner_.Subscribed();
    } else if (op == "unsubscribe" && j.contains("subscriptionIds") &&
               j["subscriptionIds"].is_array()) {
      for (const nlohmann::json& id : j["subscriptionIds"])
        if (id.is_number_unsigned()) subscriptions_.erase(id.get<std::uint32_t>());
    }
  }

  // One message to one subscription, unless the client's backlog is full.
  void Frame(std::uint32_t subscription, std::uint64_t t_ns, const std::string& payload) {
    if (queued_ + payload.size() > LiveView::kMaxQueuedBytes) {
      ++owner_.dropped;
      return;
    }
    std::string frame;
    frame.reserve(13 + payload.size());
    frame.push_back(static_cast<char>(kMessageData));
    PutLittleEndian(frame, subscription, 4);
    PutLittleEndian(frame, t_ns, 8);
    frame += payload;
    Send(std::move(frame), true);
  }

  void Send(std::string bytes, bool binary) {
    queued_ += bytes.size();
    queue_.push_back({std::move(bytes), binary});
    if (queue_.size() == 1) Write();
  }

  void Write() {
    ws_.binary(queue_.front().binary);
    ws_.async_write(
        net::buffer(queue_.front().bytes),
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->OnWrite(ec); });
  }

  void OnWrite(beast::error_code ec) {
    if (ec) return End();
    if (queue_.front().binary) ++owner_.sent;
    queued_ -= queue_.front().bytes.size();
    queue_.pop_front();
    if (!queue_.empty()) {
      Write();
    } else if (closing_) {
      CloseHandshake();
    }
  }

  void CloseHandshake() {
    open_ = false;
    ws_.async_close(websocket::close_code::normal,
                    [self = shared_from_this()](beast::error_code) { self->End(); });
  }

  void End() {
    open_ = false;
    owner_.sessions.erase(shared_from_this());
    if (owner_.stopping && owner_.sessions.empty()) owner_.drain.cancel();
  }

  websocket::stream<beast::tcp_stream> ws_;
  LiveView::Impl& owner_;
  beast::flat_buffer buffer_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  // subscription id -> channel id
  std::deque<Out> queue_;
  std::size_t queued_ = 0;
  bool open_ = false;
  bool closing_ = false;
};

void LiveView::Impl::Accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec || stopping) return;
    beast::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);  // each message as it comes
    auto session = std::make_shared<LiveSession>(std::move(socket), *this);
    sessions.insert(session);
    session->Run();
    Accept();
  });
}

LiveView::LiveView() : impl_(std::make_unique<Impl>()) {}

LiveView::~LiveView() { Stop(); }

std::string LiveView::Start(const std::string& address, std::uint16_t port) {
  if (impl_->thread.joinable()) return "the live view is already serving";
  beast::error_code ec;
  const net::ip::address ip = net::ip::make_address(address, ec);
  if (ec) return "the live view's address '" + address + "' is not an IP address";
  const tcp::endpoint endpoint(ip, port);
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    impl_->acceptor.close(ec);
    return "the live view cannot listen on " + address + ":" + std::to_string(port) + ": " +
           ec.message();
  }
  impl_->port = impl_->acceptor.local_endpoint().port();
  impl_->work.emplace(impl_->ioc.get_executor());
  impl_->Accept();
  impl_->thread = std::thread([this] { impl_->ioc.run(); });
  return "";
}

std::uint16_t LiveView::port() const { return impl_->port; }

void LiveView::Advertise(const LiveChannel& channel) {
  net::post(impl_->ioc, [this, channel] {
    impl_->channels.push_back(channel);
    const std::string one = Advertisement({channel});
    for (const auto& s :
         std::vector<std::shared_ptr<LiveSession>>(impl_->sessions.begin(), impl_->sessions.end()))
      s->SendText(one);
  });
}

void LiveView::Publish(std::uint32_t channel, std::uint64_t log_time_ns, std::string_view payload) {
  if (!impl_->thread.joinable()) return;
  auto bytes = std::make_shared<const std::string>(payload);
  net::post(impl_->ioc, [this, channel, log_time_ns, bytes] {
    for (const LiveChannel& c : impl_->channels)
      if (c.id == channel && c.latched) impl_->latched[channel] = {log_time_ns, bytes};
    for (const auto& s :
         std::vector<std::shared_ptr<LiveSession>>(impl_->sessions.begin(), impl_->sessions.end()))
      s->Deliver(channel, log_time_ns, bytes);
  });
}

void LiveView::Status(const std::string& message) {
  const std::string text =
      nlohmann::json{{"op", "status"}, {"level", 0}, {"message", message}}.dump();
  net::post(impl_->ioc, [this, text] {
    for (const auto& s :
         std::vector<std::shared_ptr<LiveSession>>(impl_->sessions.begin(), impl_->sessions.end()))
      s->SendText(text);
  });
}

bool LiveView::WaitForSubscriber(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->subscribed_cv.wait_for(lock, timeout, [this] { return impl_->subscribed; });
}

void LiveView::Stop() {
  if (!impl_->thread.joinable()) return;
  net::post(impl_->ioc, [this] {
    impl_->stopping = true;
    beast::error_code ec;
    impl_->acceptor.close(ec);
    const std::vector<std::shared_ptr<LiveSession>> sessions(impl_->sessions.begin(),
                                                             impl_->sessions.end());
    if (sessions.empty()) return;
    for (const auto& s : sessions) s->CloseWhenDrained();
    // A client that does not take its messages or answer the close is cut off.
    impl_->drain.expires_after(kDrainTime);
    impl_->drain.async_wait([this](beast::error_code cancelled) {
      if (cancelled) return;  // every client has gone
      for (const auto& s : std::vector<std::shared_ptr<LiveSession>>(impl_->sessions.begin(),
                                                                     impl_->sessions.end()))
        s->Abort();
    });
  });
  impl_->work.reset();
  impl_->thread.join();
}

std::uint64_t LiveView::sent() const { return impl_->sent.load(); }
std::uint64_t LiveView::dropped() const { return impl_->dropped.load(); }

std::string ParseLiveAddress(const std::string& text, std::string& address, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  address = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string number = colon == std::string::npos ? text : text.substr(colon + 1);
  unsigned long value = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (number.empty() || ec != std::errc() || end != number.data() + number.size() || value > 65535)
    return "--live wants PORT or ADDRESS:PORT (a port from 0 to 65535; 0: any free one), not '" +
           text + "'";
  port = static_cast<std::uint16_t>(value);
  return "";
}

}  // namespace tactus::host
