// A minimal MCAP writer (https://mcap.dev/spec, major version 0), to memory: the magic, a
// header, schemas, channels and messages in the data section, a data-end record with the
// data section's CRC-32 (from the file's first byte, as the reference writers do), no
// summary section (the spec makes it optional: readers scan
// the data section), a footer, the magic. Little-endian throughout.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace tactus::host {

class McapWriter {
 public:
  // Starts the file: magic and header (profile "" for none, library names the writer).
  McapWriter(const std::string& profile, const std::string& library);
  // Returns the schema id (1, 2, ...). `encoding`: e.g. "jsonschema".
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  // Returns the channel id (0, 1, ...). `message_encoding`: e.g. "json".
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  // One message; `log_time_ns` and `publish_time_ns` in nanoseconds. The sequence number
  // counts per channel.
  void AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns, const std::string& data);
  // Ends the file (data end, footer, magic) and returns its bytes; the writer is spent.
  std::string Finish();

  std::uint64_t messages() const { return messages_; }

 private:
  void Record(std::uint8_t opcode, const std::string& body);

  std::string out_;
  std::uint32_t crc_ = 0xFFFFFFFFu;  // running CRC-32 over the data section
  std::uint16_t next_schema_ = 1;
  std::uint16_t next_channel_ = 0;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t messages_ = 0;
  bool finished_ = false;
};

// CRC-32 (ISO-HDLC: reflected, polynomial 0xEDB88320, as zlib), for tests.
std::uint32_t Crc32(const std::string& bytes);

// Base64 (RFC 4648, with padding): how the JSON message encoding carries bytes fields.
std::string Base64(const std::string& bytes);

}  // namespace tactus::host
