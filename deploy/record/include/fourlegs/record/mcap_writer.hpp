#pragma once
// Writes an MCAP file as the specification lays it out: the header, schema and channel records,
// zstd-compressed chunks of messages each followed by its message indexes, metadata records, the data end with the data
// section's CRC, then the summary (schemas, channels, statistics, chunk and metadata indexes) with its summary offsets,
// and the footer with the summary's CRC. An indexed reader (Foxglove, @mcap/core) seeks from the footer; a linear one
// reads it front to back.

#include <fourlegs/record/mcap.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::record {

struct McapWriterOptions {
  size_t chunk_bytes = size_t{1} << 20;  // uncompressed records per chunk: the unit of seeking
  // And a chunk ends once its messages span this much log time (0: only by size), so a reader
  // seeks to within this span and a writer that dies loses at most this much.
  uint64_t chunk_span_ns = 0;
  int zstd_level = 3;   // zstd's default: a few hundred MB/s on one core
  std::string profile;  // no well-known profile: the IDL and CDR are the project's
  std::string library = "fourlegs";
};

struct McapWriterStats {
  uint64_t messages = 0;
  uint64_t chunks = 0;
  uint64_t uncompressed_bytes = 0;  // of the chunks' records
  uint64_t file_bytes = 0;          // written so far
};

class McapWriter {
 public:
  // Creates (or replaces) the file; throws McapError naming it when it cannot.
  explicit McapWriter(const std::filesystem::path& path, McapWriterOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids are handed out from 1 in the order of the calls.
  uint16_t add_schema(std::string name, std::string encoding, std::string data);
  // Throws std::invalid_argument for a schema id that was not added.
  uint16_t add_channel(uint16_t schema_id, std::string topic, std::string message_encoding,
                       std::map<std::string, std::string> metadata = {});
  void add_metadata(const Metadata& metadata);
  // Throws std::invalid_argument for a channel id that was not added.
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             std::string_view data);

  // Writes what is pending, the summary and the footer, and closes the file. Returns false when
  // anything could not be written (error() says what); later calls do nothing.
  bool close();

  // The first write error, empty while every byte reached the file. After one the writer keeps
  // counting but writes nothing more.
  const std::string& error() const { return error_; }
  const McapWriterStats& stats() const { return stats_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  void emit(std::string_view data);
  void emit_record(Opcode opcode, std::string_view content);
  void flush_chunk();
  void write_summary();

  std::filesystem::path path_;
  McapWriterOptions options_;
  std::unique_ptr<Impl> impl_;
  std::string error_;
  McapWriterStats stats_;
  bool closed_ = false;
};

}  // namespace fourlegs::record
