// Reading an MCAP file back (https://mcap.dev/spec, major version 0): the stream of records
// from the start, chunks decompressed (zstd or none), as `tactus replay --live` needs it to
// play a run.mcap. A file cut by a crash reads up to its last whole record, and says so.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tactus::host {

struct McapContents {
  struct Schema {
    std::uint16_t id = 0;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id = 0, schema_id = 0;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct Message {
    std::uint16_t channel_id = 0;
    std::uint64_t log_time_ns = 0;
    std::string data;
  };
  std::string profile;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;  // in the file's order
  bool complete = false;          // read to the footer and the closing magic
};

// "" or the problem, naming `name`; a file cut short is not a problem (`complete` false).
std::string ReadMcap(const std::string& bytes, const std::string& name, McapContents& out);

}  // namespace tactus::host
