// An MCAP writer (https://mcap.dev/spec, major version 0) that streams its file as it goes:
//   magic, header                      at construction
//   schema and channel records         as they are added (outside the chunks)
//   chunk, its message index records   as each chunk closes (zstd-compressed records)
//   data end, summary section (schemas, channels, statistics, chunk indexes), summary
//   offsets, footer, magic             at Finish()
// A file cut before Finish() (a crash) holds every closed chunk whole after its schemas and
// channels, so a stream reader recovers the messages up to the last closed chunk.
// Little-endian throughout. The data section's CRC runs from the file's first byte (magic
// and header included, as the reference writers compute it) to the data end record.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "host/background_writer.h"

namespace tactus::host {

// Where the file's bytes go, in order.
class McapSink {
 public:
  virtual ~McapSink() = default;
  // False if the bytes could not be taken (the writer then stops writing).
  virtual bool Write(std::string_view bytes) = 0;
  // Called after each chunk and at the end: a file hands its buffer to the kernel.
  virtual void Flush() {}
};

// The file in memory (tests, and a folder written whole).
class StringSink final : public McapSink {
 public:
  bool Write(std::string_view bytes) override {
    bytes_.append(bytes);
    return true;
  }
  const std::string& bytes() const { return bytes_; }
  std::string Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// A file on disk; `Flush` fflush()es it (the bytes survive a SIGKILL of the process). Routed
// through a BackgroundWriter, its bytes go to the writer's thread, which writes and syncs
// them, and Write never waits for the disk.
class FileSink final : public McapSink {
 public:
  FileSink() = default;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  ~FileSink() override { Close(); }
  // "" or the problem.
  std::string Open(const std::string& path);
  bool Write(std::string_view bytes) override;
  void Flush() override;
  // Flushes and fdatasync()s (the bytes survive a power loss).
  void Sync();
  void Close();
  bool is_open() const { return file_ != nullptr; }
  // From now on the file is `writer`'s to write (nullptr: back to this sink, everything
  // routed written first).
  void Route(BackgroundWriter* writer);

 private:
  std::FILE* file_ = nullptr;
  BackgroundWriter* writer_ = nullptr;
  int routed_ = -1;  // the file's index in writer_
};

struct McapOptions {
  std::string profile;  // "" for none, "ros2"
  std::string library = "tactus";
  // A chunk closes once its uncompressed records reach this many bytes (or on CloseChunk).
  std::size_t chunk_bytes = std::size_t{1} << 20;
  bool compress = true;  // zstd; uncompressed chunks otherwise
  int zstd_level = 3;
};

class McapWriter {
 public:
  // Writes the magic and the header to `sink`, which must outlive the writer.
  McapWriter(const McapOptions& options, McapSink& sink);
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the schema id (1, 2, ...). `encoding`: e.g. "jsonschema", "ros2msg".
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  // Returns the channel id (0, 1, ...). `message_encoding`: e.g. "json", "cdr".
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  // One message into the open chunk; times in nanoseconds; the sequence counts per channel.
  void AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns, std::string_view data);
  // Writes the open chunk (if it holds a message) and its message indexes now.
  void CloseChunk();
  // Closes the chunk and writes the data end, the summary, the footer and the magic; the
  // writer is spent. False if the sink refused bytes at any point.
  bool Finish();

  bool ok() const { return ok_; }
  std::uint64_t messages() const { return messages_; }
  std::uint32_t chunks() const { return chunk_count_; }
  std::uint64_t bytes_written() const { return offset_; }
  // Messages in the open chunk, not yet written.
  std::size_t pending_messages() const { return chunk_.messages; }

 private:
  // An open chunk: its records, times and each channel's (log time, offset) index.
  struct OpenChunk {
    std::string records;
    std::size_t messages = 0;
    std::uint64_t start_ns = 0, end_ns = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  };
  void Emit(const std::string& record);
  void EmitData(const std::string& record);  // and into the data section's CRC

  McapOptions options_;
  McapSink& sink_;
  bool ok_ = true;
  bool finished_ = false;
  std::uint64_t offset_ = 0;         // bytes written so far
  std::uint32_t crc_ = 0xFFFFFFFFu;  // running CRC-32 over the data section
  std::uint16_t next_schema_ = 1;
  std::uint16_t next_channel_ = 0;
  std::vector<std::string> schema_records_, channel_records_, chunk_indexes_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::map<std::uint16_t, std::uint64_t> channel_messages_;
  std::uint64_t messages_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;  // over every message
  std::uint32_t chunk_count_ = 0;
  OpenChunk chunk_;
};

// CRC-32 (ISO-HDLC: reflected, polynomial 0xEDB88320, as zlib), for tests.
std::uint32_t Crc32(std::string_view bytes);

// Base64 (RFC 4648, with padding): how the JSON message encoding carries bytes fields.
std::string Base64(std::string_view bytes);

}  // namespace tactus::host
