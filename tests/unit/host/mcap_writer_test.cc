// The MCAP writer's byte layout against the specification (https://mcap.dev/spec), and its
// CRC-32 and base64 against their standards' check values.
#include "host/mcap_writer.h"

#include <gtest/gtest.h>

namespace tactus::host {
namespace {

std::uint64_t U64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i)
    v = (v << 8) | static_cast<std::uint8_t>(s[at + static_cast<std::size_t>(i)]);
  return v;
}

TEST(McapWriter, Crc32AndBase64MatchTheirCheckValues) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");  // RFC 4648 section 10
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(McapWriter, RecordsAreLaidOutAsTheSpecificationSays) {
  McapWriter w("", "t");
  const std::uint16_t schema = w.AddSchema("s", "jsonschema", "{}");
  const std::uint16_t channel = w.AddChannel(schema, "/a", "json");
  w.AddMessage(channel, 5, 6, "{}");
  EXPECT_EQ(schema, 1);
  EXPECT_EQ(channel, 0);
  const std::string f = w.Finish();
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), magic);
  EXPECT_EQ(f.substr(f.size() - 8), magic);
  // Header: opcode 1, length 4 + 0 + 4 + 1, profile "", library "t".
  std::size_t at = 8;
  EXPECT_EQ(f[at], '\x01');
  EXPECT_EQ(U64(f, at + 1), 9u);
  at += 9 + 9;
  // Schema: opcode 3, id, name, encoding, data.
  EXPECT_EQ(f[at], '\x03');
  EXPECT_EQ(U64(f, at + 1), 2u + (4 + 1) + (4 + 10) + (4 + 2));
  at += 9 + U64(f, at + 1);
  // Channel: opcode 4, id, schema id, topic, encoding, empty metadata map.
  EXPECT_EQ(f[at], '\x04');
  EXPECT_EQ(U64(f, at + 1), 2u + 2 + (4 + 2) + (4 + 4) + 4);
  at += 9 + U64(f, at + 1);
  // Message: opcode 5, channel, sequence 0, log time 5, publish time 6, data.
  EXPECT_EQ(f[at], '\x05');
  EXPECT_EQ(U64(f, at + 1), 2u + 4 + 8 + 8 + 2);
  EXPECT_EQ(U64(f, at + 9 + 6), 5u);
  EXPECT_EQ(U64(f, at + 9 + 14), 6u);
  at += 9 + U64(f, at + 1);
  // Data end: opcode 15, the CRC of every byte before it.
  EXPECT_EQ(f[at], '\x0f');
  const std::uint32_t crc = static_cast<std::uint32_t>(U64(f + std::string(4, '\0'), at + 9));
  EXPECT_EQ(crc, Crc32(f.substr(0, at)));
  at += 9 + 4;
  // Footer: opcode 2, 20 bytes of zeros (no summary), then the magic.
  EXPECT_EQ(f[at], '\x02');
  EXPECT_EQ(U64(f, at + 1), 20u);
  EXPECT_EQ(at + 9 + 20 + 8, f.size());
}

}  // namespace
}  // namespace tactus::host
