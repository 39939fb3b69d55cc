// The live view (host/live_view.h) against a WebSocket client (Boost.Beast's): the
// subprotocol, serverInfo and advertise on connect, subscribe, the binary message frame's
// layout, a latched channel's last message to a late subscriber, and a clean stop.
#include "host/live_view.h"

#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

namespace tactus::host {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

class Client {
 public:
  explicit Client(std::uint16_t port) : ws_(ioc_) {
    beast::get_lowest_layer(ws_).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    ws_.set_option(websocket::stream_base::decorator([](websocket::request_type& request) {
      request.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    ws_.handshake(response_, "127.0.0.1", "/");
  }
  std::string protocol() const {
    return std::string(response_[beast::http::field::sec_websocket_protocol]);
  }
  // The next message; `binary` says which kind it was.
  std::string Read(bool& binary) {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    binary = ws_.got_binary();
    return beast::buffers_to_string(buffer.data());
  }
  nlohmann::json ReadJson() {
    bool binary = true;
    const std::string text = Read(binary);
    EXPECT_FALSE(binary);
    return nlohmann::json::parse(text);
  }
  void Write(const nlohmann::json& j) {
    ws_.text(true);
    ws_.write(net::buffer(j.dump()));
  }

 private:
  net::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
  websocket::response_type response_;
};

std::uint32_t U32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
std::uint64_t U64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}

TEST(LiveView, AClientIsToldTheChannelsAndGetsTheMessagesItSubscribedTo) {
  LiveView live;
  ASSERT_EQ(live.Start("127.0.0.1", 0), "");
  ASSERT_NE(live.port(), 0);
  live.Advertise({3, "/wrench", "cdr", "geometry_msgs/msg/WrenchStamped", "ros2msg", "x", false});
  live.Advertise({4, "/tf_static", "cdr", "tf2_msgs/msg/TFMessage", "ros2msg", "y", true});
  live.Publish(4, 5, "static");  // before anyone subscribed: latched
  live.Publish(3, 6, "lost");    // before anyone subscribed: gone
  Client client(live.port());
  EXPECT_EQ(client.protocol(), "foxglove.websocket.v1");
  const nlohmann::json info = client.ReadJson();
  EXPECT_EQ(info["op"], "serverInfo");
  const nlohmann::json advertise = client.ReadJson();
  ASSERT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  EXPECT_EQ(advertise["channels"][0]["topic"], "/wrench");
  EXPECT_EQ(advertise["channels"][0]["schemaEncoding"], "ros2msg");
  EXPECT_EQ(advertise["channels"][1]["id"], 4);
  client.Write({{"op", "subscribe"},
                {"subscriptions", {{{"id", 7}, {"channelId", 3}}, {{"id", 8}, {"channelId", 4}}}}});
  ASSERT_TRUE(live.WaitForSubscriber(std::chrono::seconds(5)));
  // The latched channel's last message comes on subscribing.
  bool binary = false;
  std::string frame = client.Read(binary);
  ASSERT_TRUE(binary);
  ASSERT_EQ(frame.size(), 1u + 4 + 8 + 6);
  EXPECT_EQ(frame[0], '\x01');
  EXPECT_EQ(U32(frame, 1), 8u);
  EXPECT_EQ(U64(frame, 5), 5u);
  EXPECT_EQ(frame.substr(13), "static");
  live.Publish(3, 123456789012ull, "payload");
  frame = client.Read(binary);
  ASSERT_TRUE(binary);
  EXPECT_EQ(U32(frame, 1), 7u);
  EXPECT_EQ(U64(frame, 5), 123456789012ull);
  EXPECT_EQ(frame.substr(13), "payload");
  client.Write({{"op", "unsubscribe"}, {"subscriptionIds", {7}}});
  client.Write({{"op", "nonsense"}});  // ignored
  live.Status("done");
  EXPECT_EQ(client.ReadJson()["message"], "done");
  live.Stop();
  EXPECT_EQ(live.sent(), 2u);
  EXPECT_EQ(live.dropped(), 0u);
  EXPECT_THROW(client.Read(binary), boost::system::system_error);  // closed
}

TEST(LiveView, AddressesAreParsedAndBadOnesRefused) {
  std::string address;
  std::uint16_t port = 1;
  EXPECT_EQ(ParseLiveAddress("8765", address, port), "");
  EXPECT_EQ(address, "127.0.0.1");
  EXPECT_EQ(port, 8765);
  EXPECT_EQ(ParseLiveAddress("0.0.0.0:0", address, port), "");
  EXPECT_EQ(address, "0.0.0.0");
  EXPECT_EQ(port, 0);
  EXPECT_NE(ParseLiveAddress("70000", address, port), "");
  EXPECT_NE(ParseLiveAddress("host:", address, port), "");
  EXPECT_NE(ParseLiveAddress("12x", address, port), "");
  LiveView live;
  EXPECT_NE(live.Start("not-an-address", 0), "");
}

}  // namespace
}  // namespace tactus::host
