#pragma once
// Reads an MCAP file front to back, checking what the specification lets a reader check: the
// magic at both ends, every record's length against the file, each chunk's CRC and size, the data
// section's CRC, the summary's CRC and statistics. Damage never throws: it is a Problem naming
// the byte offset and the record, and reading goes on with the next record it can trust, so a
// truncated or corrupted log still gives every message before (and around) the damage.

#include <fourlegs/record/mcap.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::record {

struct Problem {
  uint64_t offset = 0;  // of the record (or the field) where it was found
  std::string record;   // "chunk", "message", "file", ...
  std::string what;
  // "byte 1234 (chunk): ..."
  std::string to_string() const;
};

struct McapContents {
  uint64_t file_bytes = 0;
  std::string profile;
  std::string library;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<Metadata> metadata;
  std::map<uint16_t, uint64_t> message_counts;  // per channel, as read
  uint64_t messages = 0;
  uint64_t chunks = 0;
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  std::optional<Statistics> statistics;  // the summary's, when there is one
  bool data_end = false;                 // the data section ended with its record
  bool footer = false;                   // the footer and the closing magic were read
  std::vector<Problem> problems;

  // The file was read to its end without a problem.
  bool intact() const { return footer && problems.empty(); }
  const Channel* channel(const std::string& topic) const;
};

// Called for every message in file order; returning false stops the reading.
using MessageCallback = std::function<bool(const Channel& channel, const Message& message)>;

// Throws McapError only when the file cannot be opened at all.
McapContents read_mcap(const std::filesystem::path& path, const MessageCallback& on_message = {});

}  // namespace fourlegs::record
