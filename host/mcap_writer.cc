#include "host/mcap_writer.h"

#include <array>

namespace tactus::host {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

const std::array<std::uint32_t, 256>& CrcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

std::uint32_t CrcUpdate(std::uint32_t crc, const char* data, std::size_t n) {
  const auto& table = CrcTable();
  for (std::size_t i = 0; i < n; ++i) {
    crc = table[(crc ^ static_cast<std::uint8_t>(data[i])) & 0xFFu] ^ (crc >> 8);
  }
  return crc;
}

// Little-endian: the low byte first.
void PutLittleEndian(std::string& s, std::uint64_t v, unsigned bytes) {
  for (unsigned i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8u * i)) & 0xFFu));
}
void PutU16(std::string& s, std::uint16_t v) { PutLittleEndian(s, v, 2); }
void PutU32(std::string& s, std::uint32_t v) { PutLittleEndian(s, v, 4); }
void PutU64(std::string& s, std::uint64_t v) { PutLittleEndian(s, v, 8); }
void PutString(std::string& s, const std::string& v) {  // uint32 length, then the bytes
  PutU32(s, static_cast<std::uint32_t>(v.size()));
  s += v;
}

}  // namespace

std::uint32_t Crc32(const std::string& bytes) {
  return CrcUpdate(0xFFFFFFFFu, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v =
        (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i])) << 16) |
        (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1])) << 8) |
        static_cast<std::uint8_t>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(kAlphabet[(v >> (6 * k)) & 0x3Fu]);
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1])) << 8;
    out.push_back(kAlphabet[(v >> 18) & 0x3Fu]);
    out.push_back(kAlphabet[(v >> 12) & 0x3Fu]);
    out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 0x3Fu] : '=');
    out.push_back('=');
  }
  return out;
}

McapWriter::McapWriter(const std::string& profile, const std::string& library) {
  out_.append(kMagic, sizeof kMagic);
  // The data section's CRC runs from the file's first byte (as the reference writers
  // compute it: magic and header included) to the data end record.
  crc_ = CrcUpdate(crc_, out_.data(), out_.size());
  std::string header;
  PutString(header, profile);
  PutString(header, library);
  Record(0x01, header);
}

void McapWriter::Record(std::uint8_t opcode, const std::string& body) {
  const std::size_t start = out_.size();
  out_.push_back(static_cast<char>(opcode));
  PutU64(out_, body.size());
  out_ += body;
  crc_ = CrcUpdate(crc_, out_.data() + start, out_.size() - start);
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  const std::uint16_t id = next_schema_++;
  std::string body;
  PutU16(body, id);
  PutString(body, name);
  PutString(body, encoding);
  PutString(body, data);  // uint32 length, then the bytes
  Record(0x03, body);
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const std::uint16_t id = next_channel_++;
  std::string body;
  PutU16(body, id);
  PutU16(body, schema_id);
  PutString(body, topic);
  PutString(body, message_encoding);
  std::string map;  // a map is its byte length, then key/value strings
  for (const auto& [k, v] : metadata) {
    PutString(map, k);
    PutString(map, v);
  }
  PutString(body, map);
  Record(0x04, body);
  sequence_[id] = 0;
  return id;
}

void McapWriter::AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                            std::uint64_t publish_time_ns, const std::string& data) {
  std::string body;
  body.reserve(22 + data.size());
  PutU16(body, channel_id);
  PutU32(body, sequence_[channel_id]++);
  PutU64(body, log_time_ns);
  PutU64(body, publish_time_ns);
  body += data;  // the rest of the record
  Record(0x05, body);
  ++messages_;
}

std::string McapWriter::Finish() {
  if (finished_) return {};
  finished_ = true;
  std::string data_end;
  PutU32(data_end, crc_ ^ 0xFFFFFFFFu);
  out_.push_back(static_cast<char>(0x0F));
  PutU64(out_, data_end.size());
  out_ += data_end;
  std::string footer;
  PutU64(footer, 0);  // summary_start: no summary section
  PutU64(footer, 0);  // summary_offset_start
  PutU32(footer, 0);  // summary_crc
  out_.push_back(static_cast<char>(0x02));
  PutU64(out_, footer.size());
  out_ += footer;
  out_.append(kMagic, sizeof kMagic);
  return std::move(out_);
}

}  // namespace tactus::host
