#pragma once
// The records of an MCAP file (the MCAP specification, https://mcap.dev/spec) that the match log
// uses: schemas, channels, messages, metadata. The writer and reader (mcap_writer.hpp,
// mcap_reader.hpp) are written from the specification; Debian ships no MCAP library.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::record {

// The opcodes of the specification's records.
enum class Opcode : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

// "chunk", "message index", ... ; "opcode 0x42" for one the specification does not name.
std::string opcode_name(uint8_t opcode);

// The eight bytes an MCAP file begins and ends with (major version 0).
inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

struct Schema {
  uint16_t id = 0;  // never 0: 0 means "no schema"
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;
  uint64_t publish_time_ns = 0;
  std::string data;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> values;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

// A file that cannot be created, written or opened; the message names the path.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fourlegs::record
