// A CAN interface's kind, state and bit rate from the kernel's RTM_NEWLINK answer
// (hal/linux/can_link.h): the answer built here byte by byte as the kernel lays it out
// (linux/netlink.h, linux/rtnetlink.h, linux/if_link.h, linux/can/netlink.h), and the check
// that refuses an interface at another rate than the board's. The real kernel: `lo` (not a
// CAN interface) here, vcan0 in the kernel guest (tests/kernel/socketcan_guest.cc).
#include "hal/linux/can_link.h"

#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>

#include <cstring>
#include <vector>

#include "tests/support/test.h"

namespace tactus::hal {
namespace {

// A netlink message written field by field, little-endian as on this machine.
class Message {
 public:
  void U16(std::uint16_t v) { Put(&v, 2); }
  void U32(std::uint32_t v) { Put(&v, 4); }
  void Pad() {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  }
  // An attribute's header; Close(at) writes its length once its payload is in.
  std::size_t Open(std::uint16_t type) {
    const std::size_t at = bytes_.size();
    U16(0);
    U16(type);
    return at;
  }
  void Close(std::size_t at) {
    const auto len = static_cast<std::uint16_t>(bytes_.size() - at);
    std::memcpy(&bytes_[at], &len, 2);
    Pad();
  }
  void Text(const char* s) { Put(s, std::strlen(s) + 1); }
  void Put(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// RTM_NEWLINK for an interface named `name` of `kind` (none: ""), up or not, with a bit
// timing at `bitrate` when above zero.
std::vector<std::uint8_t> NewLink(const char* name, const char* kind, bool up,
                                  std::uint32_t bitrate, std::uint16_t type = RTM_NEWLINK) {
  Message m;
  m.U32(0);  // nlmsg_len, below
  m.U16(type);
  m.U16(0);    // flags
  m.U32(1);    // seq
  m.U32(0);    // pid
  m.U16(0);    // ifi_family (AF_UNSPEC) and its pad
  m.U16(280);  // ifi_type ARPHRD_CAN
  m.U32(5);    // ifi_index
  m.U32(up ? IFF_UP | IFF_RUNNING : 0);
  m.U32(0);  // ifi_change
  std::size_t a = m.Open(IFLA_IFNAME);
  m.Text(name);
  m.Close(a);
  a = m.Open(IFLA_MTU);
  m.U32(16);
  m.Close(a);
  if (kind[0] != '\0') {
    const std::size_t info = m.Open(IFLA_LINKINFO | NLA_F_NESTED);
    a = m.Open(IFLA_INFO_KIND);
    m.Text(kind);
    m.Close(a);
    if (bitrate > 0) {
      const std::size_t data = m.Open(IFLA_INFO_DATA | NLA_F_NESTED);
      a = m.Open(IFLA_CAN_BITTIMING);
      const std::uint32_t timing[8] = {bitrate, 875, 250, 6, 7, 2, 1, 1};
      m.Put(timing, sizeof timing);
      m.Close(a);
      a = m.Open(IFLA_CAN_STATE);
      m.U32(0);
      m.Close(a);
      m.Close(data);
    }
    m.Close(info);
  }
  const auto total = static_cast<std::uint32_t>(m.bytes().size());
  std::memcpy(m.bytes().data(), &total, 4);
  return m.bytes();
}

TEST(CanLink, ReadsTheKindTheStateAndTheBitRateFromTheKernelsAnswer) {
  CanLinkInfo info;
  std::vector<std::uint8_t> reply = NewLink("can0", "can", true, 250000);
  ASSERT_TRUE(ParseCanLinkReply(reply.data(), reply.size(), info));
  EXPECT_EQ(info.kind, "can");
  EXPECT_TRUE(info.up);
  EXPECT_TRUE(info.has_bitrate);
  EXPECT_EQ(info.bitrate, 250000u);

  reply = NewLink("vcan0", "vcan", true, 0);
  ASSERT_TRUE(ParseCanLinkReply(reply.data(), reply.size(), info));
  EXPECT_EQ(info.kind, "vcan");
  EXPECT_FALSE(info.has_bitrate);

  reply = NewLink("eth0", "", false, 0);
  ASSERT_TRUE(ParseCanLinkReply(reply.data(), reply.size(), info));
  EXPECT_EQ(info.kind, "");
  EXPECT_FALSE(info.up);
}

TEST(CanLink, AnErrorAnswerOrABrokenOneIsNotRead) {
  CanLinkInfo info;
  std::vector<std::uint8_t> reply = NewLink("can0", "can", true, 250000, NLMSG_ERROR);
  EXPECT_FALSE(ParseCanLinkReply(reply.data(), reply.size(), info));
  reply = NewLink("can0", "can", true, 250000);
  // Cut inside the bit timing: the attribute runs past the end.
  const std::size_t cut = reply.size() - 20;
  const auto shorter = static_cast<std::uint32_t>(cut);
  std::memcpy(reply.data(), &shorter, 4);
  EXPECT_FALSE(ParseCanLinkReply(reply.data(), cut, info));
  EXPECT_FALSE(ParseCanLinkReply(reply.data(), 8, info));
  EXPECT_FALSE(ParseCanLinkReply(nullptr, 0, info));
}

TEST(CanLink, AnInterfaceAtAnotherRateIsRefusedWithTheCommandsThatSetIt) {
  CanLinkInfo can{"can", true, true, 1000000};
  EXPECT_EQ(CheckCanLink("can0", can, 250000),
            "'can0' runs at 1000000 bit/s, the configuration wants 250000 (devices.can_bitrate: "
            "the F/T board's rate, which tactus ati --set-bitrate sets; as it ships 250000); the "
            "interface, as root: ip link set can0 down && ip link set can0 type can bitrate "
            "250000 && ip link set can0 up");
  EXPECT_EQ(CheckCanLink("can0", can, 1000000), "");
  EXPECT_EQ(CheckCanLink("can0", can, 0), "");  // not checked
  can.up = false;
  EXPECT_EQ(CheckCanLink("can0", can, 1000000), "'can0' is down (as root: ip link set can0 up)");
  const CanLinkInfo unset{"can", false, false, 0};
  EXPECT_NE(CheckCanLink("can0", unset, 250000).find("has no bit rate set"), std::string::npos);
  const CanLinkInfo vcan{"vcan", true, false, 0};
  EXPECT_EQ(CheckCanLink("vcan0", vcan, 250000), "");  // a virtual bus has no rate
  const CanLinkInfo eth{"", true, false, 0};
  EXPECT_EQ(CheckCanLink("eth0", eth, 250000), "'eth0' is not a CAN interface (its kind: none)");
}

TEST(CanLink, TheKernelAnswersForLoopbackWhichIsNoCanInterface) {
  CanLinkInfo info;
  ASSERT_EQ(ReadCanLink("lo", info), "");
  EXPECT_EQ(info.kind, "");
  EXPECT_TRUE(info.up);
  EXPECT_EQ(CheckCanLink("lo", info, 250000), "'lo' is not a CAN interface (its kind: none)");
  EXPECT_EQ(ReadCanLink("can-none9", info), "no network interface 'can-none9' (ip link show)");
}

}  // namespace
}  // namespace tactus::hal
