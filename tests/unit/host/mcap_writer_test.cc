// The MCAP writer's byte layout (chunks, message indexes, summary) against the specification
// (https://mcap.dev/spec), and its CRC-32 and base64 against their standards' check values.
#include "host/mcap_writer.h"

#include <gtest/gtest.h>
#include <zstd.h>

#include <string>
#include <vector>

#include "host/mcap_reader.h"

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

// One record as the file has it: opcode and body.
struct Rec {
  std::uint8_t op;
  std::string body;
  std::size_t at;  // its offset in the file
};

// Splits `f` from `at` into records until the footer (inclusive).
std::vector<Rec> Records(const std::string& f, std::size_t at) {
  std::vector<Rec> out;
  while (at + 9 <= f.size()) {
    const std::uint64_t n = U64(f, at + 1);
    out.push_back({static_cast<std::uint8_t>(f[at]), f.substr(at + 9, n), at});
    at += 9 + n;
    if (out.back().op == 0x02) break;
  }
  return out;
}

std::uint32_t U32(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(U64(s.substr(at, 4) + std::string(4, '\0'), 0));
}

TEST(McapWriter, RecordsAreLaidOutAsTheSpecificationSays) {
  StringSink sink;
  McapOptions o;
  o.library = "t";
  o.compress = false;
  McapWriter w(o, sink);
  const std::uint16_t schema = w.AddSchema("s", "jsonschema", "{}");
  const std::uint16_t channel = w.AddChannel(schema, "/a", "json");
  w.AddMessage(channel, 5, 6, "{}");
  w.AddMessage(channel, 7, 7, "{}");
  EXPECT_EQ(schema, 1);
  EXPECT_EQ(channel, 0);
  ASSERT_TRUE(w.Finish());
  const std::string& f = sink.bytes();
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), magic);
  EXPECT_EQ(f.substr(f.size() - 8), magic);
  EXPECT_EQ(w.bytes_written(), f.size());
  const std::vector<Rec> r = Records(f, 8);
  // Header, schema, channel, chunk, its message index, data end; then the summary: schema,
  // channel, statistics, chunk index; four summary offsets; the footer.
  const std::vector<std::uint8_t> ops = {0x01, 0x03, 0x04, 0x06, 0x07, 0x0f, 0x03, 0x04,
                                         0x0b, 0x08, 0x0e, 0x0e, 0x0e, 0x0e, 0x02};
  ASSERT_EQ(r.size(), ops.size());
  for (std::size_t i = 0; i < ops.size(); ++i) EXPECT_EQ(r[i].op, ops[i]) << "record " << i;
  EXPECT_EQ(r[0].body.size(), 9u);  // profile "", library "t"
  EXPECT_EQ(r[1].body.size(), 2u + (4 + 1) + (4 + 10) + (4 + 2));
  EXPECT_EQ(r[2].body.size(), 2u + 2 + (4 + 2) + (4 + 4) + 4);
  // The chunk: start 5, end 7, its records uncompressed, their CRC, then two messages.
  const std::string& chunk = r[3].body;
  EXPECT_EQ(U64(chunk, 0), 5u);
  EXPECT_EQ(U64(chunk, 8), 7u);
  const std::uint64_t size = U64(chunk, 16);
  EXPECT_EQ(U32(chunk, 28), 0u);  // compression "": its length 0
  ASSERT_EQ(U64(chunk, 32), size);
  const std::string records = chunk.substr(40);
  ASSERT_EQ(records.size(), size);
  EXPECT_EQ(U32(chunk, 24), Crc32(records));
  const std::vector<Rec> inner = Records(records, 0);
  ASSERT_EQ(inner.size(), 2u);
  EXPECT_EQ(inner[0].op, 0x05);
  EXPECT_EQ(inner[0].body.size(), 2u + 4 + 8 + 8 + 2);
  EXPECT_EQ(U32(inner[1].body, 2), 1u);  // the second message's sequence
  EXPECT_EQ(U64(inner[0].body, 6), 5u);
  EXPECT_EQ(U64(inner[0].body, 14), 6u);
  // The message index: channel 0, two (log time, offset in the records) entries.
  const std::string& index = r[4].body;
  EXPECT_EQ(U32(index, 2), 32u);
  EXPECT_EQ(U64(index, 6), 5u);
  EXPECT_EQ(U64(index, 14), 0u);
  EXPECT_EQ(U64(index, 22), 7u);
  EXPECT_EQ(U64(index, 30), inner[1].at);
  // Data end: the CRC of every byte before it.
  EXPECT_EQ(U32(r[5].body, 0), Crc32(f.substr(0, r[5].at)));
  // Statistics: 2 messages, 1 schema, 1 channel, 0, 0, 1 chunk, times 5 to 7.
  const std::string& stats = r[8].body;
  EXPECT_EQ(U64(stats, 0), 2u);
  EXPECT_EQ(U32(stats, 8 + 2), 1u);
  EXPECT_EQ(U32(stats, 8 + 2 + 4 + 4 + 4), 1u);
  EXPECT_EQ(U64(stats, 26), 5u);
  EXPECT_EQ(U64(stats, 34), 7u);
  // The chunk index points at the chunk and its message index.
  const std::string& ci = r[9].body;
  EXPECT_EQ(U64(ci, 16), r[3].at);
  EXPECT_EQ(U64(ci, 24), 9 + r[3].body.size());
  EXPECT_EQ(U32(ci, 32), 10u);      // one (channel, offset) pair
  EXPECT_EQ(U64(ci, 38), r[4].at);  // channel 0's index
  EXPECT_EQ(U64(ci, 46), 9 + r[4].body.size());
  // The footer: where the summary and its offsets start, and the summary's CRC.
  const std::string& footer = r.back().body;
  ASSERT_EQ(footer.size(), 20u);
  EXPECT_EQ(U64(footer, 0), r[6].at);
  EXPECT_EQ(U64(footer, 8), r[10].at);
  EXPECT_EQ(U32(footer, 16), Crc32(f.substr(r[6].at, r.back().at + 9 + 16 - r[6].at)));
  // Each summary offset names its group: schemas, channels, statistics, chunk indexes.
  EXPECT_EQ(static_cast<std::uint8_t>(r[10].body[0]), 0x03);
  EXPECT_EQ(U64(r[10].body, 1), r[6].at);
  EXPECT_EQ(static_cast<std::uint8_t>(r[13].body[0]), 0x08);
  EXPECT_EQ(U64(r[13].body, 9), 9 + r[9].body.size());
}

TEST(McapWriter, ChunksAreZstdAndCloseAtTheirSizeSoACutFileKeepsThem) {
  StringSink sink;
  McapOptions o;
  o.chunk_bytes = 1000;
  McapWriter w(o, sink);
  const std::uint16_t channel = w.AddChannel(w.AddSchema("s", "jsonschema", "{}"), "/a", "json");
  const std::string payload(100, 'x');
  for (std::uint64_t t = 0; t < 30; ++t) w.AddMessage(channel, t, t, payload);
  // 30 records of 9 + 22 + 100 bytes: a chunk closes at the eighth of each.
  EXPECT_EQ(w.chunks(), 3u);
  EXPECT_EQ(w.pending_messages(), 6u);
  const std::string cut = sink.bytes();  // what a crash now would leave
  ASSERT_TRUE(w.Finish());
  EXPECT_EQ(w.chunks(), 4u);
  const std::vector<Rec> r = Records(cut, 8);
  std::size_t chunks = 0, messages = 0;
  for (const Rec& rec : r) {
    if (rec.op != 0x06) continue;
    ++chunks;
    const std::uint64_t size = U64(rec.body, 16);
    const std::uint32_t name = U32(rec.body, 28);
    EXPECT_EQ(rec.body.substr(32, name), "zstd");
    const std::uint64_t compressed = U64(rec.body, 32 + name);
    EXPECT_LT(compressed, size);
    std::string records(size, '\0');
    const std::size_t n =
        ZSTD_decompress(records.data(), records.size(), rec.body.data() + 40 + name, compressed);
    ASSERT_EQ(n, size);
    EXPECT_EQ(U32(rec.body, 24), Crc32(records));
    messages += Records(records, 0).size();
  }
  EXPECT_EQ(chunks, 3u);
  EXPECT_EQ(messages, 24u);
}

TEST(McapReader, ReadsBackWhatTheWriterWroteAndACutFileUpToItsLastChunk) {
  StringSink sink;
  McapOptions o;
  o.profile = "ros2";
  o.chunk_bytes = 500;
  McapWriter w(o, sink);
  const std::uint16_t a = w.AddChannel(w.AddSchema("s", "ros2msg", "int32 x\n"), "/a", "cdr",
                                       {{"offered_qos_profiles", "q"}});
  for (std::uint64_t t = 0; t < 20; ++t) w.AddMessage(a, 100 * t, 100 * t, std::string(50, 'm'));
  const std::string cut = sink.bytes();  // 20 records of 81 bytes: 2 chunks of 7 closed
  ASSERT_TRUE(w.Finish());
  McapContents whole;
  ASSERT_EQ(ReadMcap(sink.bytes(), "f.mcap", whole), "");
  EXPECT_TRUE(whole.complete);
  EXPECT_EQ(whole.profile, "ros2");
  ASSERT_EQ(whole.channels.size(), 1u);
  EXPECT_EQ(whole.channels.at(a).topic, "/a");
  EXPECT_EQ(whole.channels.at(a).metadata.at("offered_qos_profiles"), "q");
  EXPECT_EQ(whole.schemas.at(whole.channels.at(a).schema_id).data, "int32 x\n");
  ASSERT_EQ(whole.messages.size(), 20u);
  EXPECT_EQ(whole.messages[19].log_time_ns, 1900u);
  EXPECT_EQ(whole.messages[19].data, std::string(50, 'm'));
  McapContents part;
  ASSERT_EQ(ReadMcap(cut.substr(0, cut.size() - 3), "cut.mcap", part), "");
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.messages.size(), 14u);  // the two chunks (the last index record cut)
  EXPECT_NE(ReadMcap("not mcap", "x.mcap", part).find("x.mcap: not an MCAP file"),
            std::string::npos);
}

}  // namespace
}  // namespace tactus::host
