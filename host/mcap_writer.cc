#include "host/mcap_writer.h"

#include <unistd.h>
#include <zstd.h>

#include <array>
#include <cerrno>
#include <cstring>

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
void PutString(std::string& s, std::string_view v) {  // uint32 length, then the bytes
  PutU32(s, static_cast<std::uint32_t>(v.size()));
  s += v;
}
// A record: opcode, uint64 body length, body.
std::string Record(std::uint8_t opcode, const std::string& body) {
  std::string r;
  r.reserve(9 + body.size());
  r.push_back(static_cast<char>(opcode));
  PutU64(r, body.size());
  r += body;
  return r;
}

// The record opcodes (the specification's table).
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

}  // namespace

std::uint32_t Crc32(std::string_view bytes) {
  return CrcUpdate(0xFFFFFFFFu, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
}

std::string Base64(std::string_view bytes) {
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

std::string FileSink::Open(const std::string& path) {
  Close();
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) return "cannot write '" + path + "': " + std::strerror(errno);
  return "";
}

bool FileSink::Write(std::string_view bytes) {
  if (file_ == nullptr) return false;
  if (writer_ != nullptr) {
    writer_->Append(routed_, bytes);
    return true;
  }
  return std::fwrite(bytes.data(), 1, bytes.size(), file_) == bytes.size();
}

void FileSink::Flush() {
  if (file_ != nullptr && writer_ == nullptr) std::fflush(file_);
}

void FileSink::Sync() {
  if (file_ == nullptr) return;
  if (writer_ != nullptr) {
    writer_->Flush();
    return;
  }
  std::fflush(file_);
  ::fdatasync(::fileno(file_));
}

void FileSink::Route(BackgroundWriter* writer) {
  if (writer_ != nullptr) {
    static_cast<void>(writer_->Release(routed_));
    writer_ = nullptr;
    routed_ = -1;
  }
  if (writer == nullptr || file_ == nullptr) return;
  std::fflush(file_);
  writer_ = writer;
  routed_ = writer->Adopt(file_);
}

void FileSink::Close() {
  Route(nullptr);
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

McapWriter::McapWriter(const McapOptions& options, McapSink& sink)
    : options_(options), sink_(sink) {
  EmitData(std::string(kMagic, sizeof kMagic));
  std::string header;
  PutString(header, options_.profile);
  PutString(header, options_.library);
  EmitData(Record(kHeader, header));
}

void McapWriter::Emit(const std::string& record) {
  if (ok_) ok_ = sink_.Write(record);
  offset_ += record.size();
}

void McapWriter::EmitData(const std::string& record) {
  crc_ = CrcUpdate(crc_, record.data(), record.size());
  Emit(record);
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  const std::uint16_t id = next_schema_++;
  std::string body;
  PutU16(body, id);
  PutString(body, name);
  PutString(body, encoding);
  PutString(body, data);  // uint32 length, then the bytes
  schema_records_.push_back(Record(kSchema, body));
  EmitData(schema_records_.back());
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
  channel_records_.push_back(Record(kChannel, body));
  EmitData(channel_records_.back());
  sequence_[id] = 0;
  channel_messages_[id] = 0;
  return id;
}

void McapWriter::AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                            std::uint64_t publish_time_ns, std::string_view data) {
  if (finished_) return;
  std::string body;
  body.reserve(22 + data.size());
  PutU16(body, channel_id);
  PutU32(body, sequence_[channel_id]++);
  PutU64(body, log_time_ns);
  PutU64(body, publish_time_ns);
  body += data;  // the rest of the record
  OpenChunk& c = chunk_;
  if (c.messages == 0 || log_time_ns < c.start_ns) c.start_ns = log_time_ns;
  if (c.messages == 0 || log_time_ns > c.end_ns) c.end_ns = log_time_ns;
  if (messages_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (messages_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  c.index[channel_id].emplace_back(log_time_ns, c.records.size());
  c.records += Record(kMessage, body);
  ++c.messages;
  ++messages_;
  ++channel_messages_[channel_id];
  if (c.records.size() >= options_.chunk_bytes) CloseChunk();
}

void McapWriter::CloseChunk() {
  OpenChunk& c = chunk_;
  if (c.messages == 0 || finished_) return;
  std::string records;
  std::string compression;
  if (options_.compress) {
    records.resize(ZSTD_compressBound(c.records.size()));
    const std::size_t n = ZSTD_compress(records.data(), records.size(), c.records.data(),
                                        c.records.size(), options_.zstd_level);
    if (ZSTD_isError(n) != 0u) {
      records = c.records;  // cannot happen with a bound-sized buffer; stored as it is
    } else {
      records.resize(n);
      compression = "zstd";
    }
  } else {
    records = c.records;
  }
  std::string body;
  PutU64(body, c.start_ns);
  PutU64(body, c.end_ns);
  PutU64(body, c.records.size());
  PutU32(body, Crc32(c.records));
  PutString(body, compression);
  PutU64(body, records.size());  // the records: uint64 length, then the bytes
  body += records;
  const std::uint64_t chunk_start = offset_;
  const std::string chunk = Record(kChunk, body);
  EmitData(chunk);
  // Each channel's message index right after the chunk.
  std::string offsets;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : c.index) {
    PutU16(offsets, channel);
    PutU64(offsets, offset_);
    std::string index;
    PutU16(index, channel);
    PutU32(index, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, at] : entries) {
      PutU64(index, t);
      PutU64(index, at);
    }
    EmitData(Record(kMessageIndex, index));
  }
  std::string ci;
  PutU64(ci, c.start_ns);
  PutU64(ci, c.end_ns);
  PutU64(ci, chunk_start);
  PutU64(ci, chunk.size());
  PutString(ci, offsets);  // a map: uint32 byte length, then (channel id, offset) pairs
  PutU64(ci, offset_ - indexes_start);
  PutString(ci, compression);
  PutU64(ci, records.size());
  PutU64(ci, c.records.size());
  chunk_indexes_.push_back(Record(kChunkIndex, ci));
  ++chunk_count_;
  c = OpenChunk{};
  sink_.Flush();
}

bool McapWriter::Finish() {
  if (finished_) return ok_;
  CloseChunk();
  finished_ = true;
  std::string data_end;
  PutU32(data_end, crc_ ^ 0xFFFFFFFFu);
  Emit(Record(kDataEnd, data_end));
  // The summary: each group's records, with its offset for the summary offset section.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0xFFFFFFFFu;
  auto summary_record = [&](const std::string& record) {
    summary_crc = CrcUpdate(summary_crc, record.data(), record.size());
    Emit(record);
  };
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t opcode, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& r : records) summary_record(r);
    groups.push_back({opcode, start, offset_ - start});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  std::string stats;
  PutU64(stats, messages_);
  PutU16(stats, static_cast<std::uint16_t>(schema_records_.size()));
  PutU32(stats, static_cast<std::uint32_t>(channel_records_.size()));
  PutU32(stats, 0);  // attachments
  PutU32(stats, 0);  // metadata
  PutU32(stats, chunk_count_);
  PutU64(stats, start_ns_);
  PutU64(stats, end_ns_);
  std::string counts;
  for (const auto& [channel, n] : channel_messages_) {
    PutU16(counts, channel);
    PutU64(counts, n);
  }
  PutString(stats, counts);
  group(kStatistics, {Record(kStatistics, stats)});
  group(kChunkIndex, chunk_indexes_);
  const std::uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    std::string so;
    so.push_back(static_cast<char>(g.opcode));
    PutU64(so, g.start);
    PutU64(so, g.length);
    summary_record(Record(kSummaryOffset, so));
  }
  // The footer: its summary CRC covers the summary, the offsets and the footer up to it.
  std::string footer;
  footer.push_back(static_cast<char>(kFooter));
  PutU64(footer, 20);
  PutU64(footer, summary_start);
  PutU64(footer, summary_offset_start);
  summary_crc = CrcUpdate(summary_crc, footer.data(), footer.size());
  PutU32(footer, summary_crc ^ 0xFFFFFFFFu);
  Emit(footer);
  Emit(std::string(kMagic, sizeof kMagic));
  sink_.Flush();
  return ok_;
}

}  // namespace tactus::host
