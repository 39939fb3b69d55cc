#include "host/mcap_reader.h"

#include <zstd.h>

#include <cstring>

namespace tactus::host {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
// A chunk larger than this is refused (tactus writes 1 MiB ones; other writers a few MiB).
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{64} << 20;

// Little-endian fields from a record's body; `ok` goes false past its end.
class Fields {
 public:
  explicit Fields(const std::string& s) : s_(s) {}
  std::uint64_t Unsigned(unsigned bytes) {
    if (!Has(bytes)) return 0;
    std::uint64_t v = 0;
    for (unsigned i = 0; i < bytes; ++i)
      v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(s_[at_ + i])) << (8u * i);
    at_ += bytes;
    return v;
  }
  std::string Bytes(std::uint64_t n) {
    if (!Has(n)) return {};
    std::string v = s_.substr(at_, n);
    at_ += n;
    return v;
  }
  std::string String() { return Bytes(Unsigned(4)); }  // uint32 length, then the bytes
  std::string Rest() { return Bytes(s_.size() - at_); }
  bool ok() const { return ok_; }

 private:
  bool Has(std::uint64_t n) {
    if (!ok_ || n > s_.size() - at_) ok_ = false;
    return ok_;
  }
  const std::string& s_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

// Reads the records of `data` from `at`; the chunks' inside too. Returns "" or the problem;
// `cut` says the last record was cut short.
std::string Records(const std::string& data, std::size_t at, McapContents& out, bool& cut,
                    bool& footer, int depth);

std::string Chunk(const std::string& body, McapContents& out) {
  Fields f(body);
  f.Unsigned(8);  // message start time
  f.Unsigned(8);  // message end time
  const std::uint64_t size = f.Unsigned(8);
  f.Unsigned(4);  // the CRC of the records (not checked here)
  const std::string compression = f.String();
  const std::string records = f.Bytes(f.Unsigned(8));
  if (!f.ok()) return "a chunk's fields run past its end";
  std::string plain;
  if (compression.empty()) {
    plain = records;
  } else if (compression == "zstd") {
    if (size > kMaxChunkBytes) return "a chunk says it holds more than 64 MiB";
    // The frame's own size first: a chunk that lies about its size allocates nothing.
    const unsigned long long framed = ZSTD_getFrameContentSize(records.data(), records.size());
    if (framed != size) return "a zstd chunk does not decompress to its size";
    plain.resize(size);
    const std::size_t n =
        ZSTD_decompress(plain.data(), plain.size(), records.data(), records.size());
    if (ZSTD_isError(n) != 0u || n != size) return "a zstd chunk does not decompress to its size";
  } else {
    return "a chunk compressed with '" + compression + "', not zstd";
  }
  bool cut = false, footer = false;
  std::string problem = Records(plain, 0, out, cut, footer, 1);
  if (!problem.empty()) return problem;
  if (cut) return "a chunk's records run past its end";
  return "";
}

std::string Records(const std::string& data, std::size_t at, McapContents& out, bool& cut,
                    bool& footer, int depth) {
  while (at < data.size()) {
    if (data.size() - at < 9) {
      cut = true;
      return "";
    }
    const auto op = static_cast<std::uint8_t>(data[at]);
    std::uint64_t length = 0;
    for (unsigned i = 0; i < 8; ++i)
      length |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(data[at + 1 + i])) << (8u * i);
    if (length > data.size() - at - 9) {
      cut = true;
      return "";
    }
    const std::string body = data.substr(at + 9, length);
    at += 9 + length;
    Fields f(body);
    switch (op) {
      case 0x01:  // header
        out.profile = f.String();
        break;
      case 0x02:  // footer: the magic follows
        footer = true;
        return "";
      case 0x03: {  // schema
        McapContents::Schema s;
        s.id = static_cast<std::uint16_t>(f.Unsigned(2));
        s.name = f.String();
        s.encoding = f.String();
        s.data = f.String();
        if (f.ok()) out.schemas.emplace(s.id, s);
        break;
      }
      case 0x04: {  // channel
        McapContents::Channel c;
        c.id = static_cast<std::uint16_t>(f.Unsigned(2));
        c.schema_id = static_cast<std::uint16_t>(f.Unsigned(2));
        c.topic = f.String();
        c.message_encoding = f.String();
        const std::string map = f.String();
        Fields m(map);
        for (std::size_t read = 0; m.ok() && read < map.size();) {
          std::string k = m.String(), v = m.String();
          read += 8 + k.size() + v.size();
          if (m.ok()) c.metadata.emplace(std::move(k), std::move(v));
        }
        if (f.ok()) out.channels.emplace(c.id, c);
        break;
      }
      case 0x05: {  // message
        McapContents::Message m;
        m.channel_id = static_cast<std::uint16_t>(f.Unsigned(2));
        f.Unsigned(4);  // sequence
        m.log_time_ns = f.Unsigned(8);
        f.Unsigned(8);  // publish time
        m.data = f.Rest();
        if (f.ok()) out.messages.push_back(std::move(m));
        break;
      }
      case 0x06:  // chunk
        if (depth > 0) return "a chunk inside a chunk";
        if (std::string problem = Chunk(body, out); !problem.empty()) return problem;
        break;
      default:  // indexes, the summary, data end, ...: not needed to play it
        break;
    }
    if (!f.ok()) return "a record (opcode " + std::to_string(op) + ") runs past its end";
  }
  return "";
}

}  // namespace

std::string ReadMcap(const std::string& bytes, const std::string& name, McapContents& out) {
  out = McapContents{};
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return name + ": not an MCAP file (no magic)";
  bool cut = false, footer = false;
  const std::string problem = Records(bytes, sizeof kMagic, out, cut, footer, 0);
  if (!problem.empty()) return name + ": " + problem;
  out.complete =
      footer && bytes.size() >= 2 * sizeof kMagic &&
      std::memcmp(bytes.data() + bytes.size() - sizeof kMagic, kMagic, sizeof kMagic) == 0;
  return "";
}

}  // namespace tactus::host
