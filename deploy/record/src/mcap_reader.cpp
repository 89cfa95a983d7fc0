#include <fourlegs/record/mcap_reader.hpp>

#include "records.hpp"

#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace fourlegs::record {

std::string Problem::to_string() const { return "byte " + std::to_string(offset) + " (" + record + "): " + what; }

const Channel* McapContents::channel(const std::string& topic) const {
  for (const auto& [id, channel] : channels) {
    if (channel.topic == topic) return &channel;
  }
  return nullptr;
}

namespace {

// A chunk claiming more than this uncompressed is damaged: the writer's chunks are 1 MiB.
constexpr uint64_t kMaxChunkBytes = uint64_t{1} << 30;
constexpr size_t kRecordHeadBytes = 1 + 8;

class LinearReader {
 public:
  LinearReader(std::ifstream& file, uint64_t size, const MessageCallback& on_message, McapContents& contents)
      : file_(file), size_(size), on_message_(on_message), out_(contents) {}

  void read() {
    std::string magic(kMagic.size(), '\0');
    if (size_ < kMagic.size() || !file_.read(magic.data(), static_cast<std::streamsize>(magic.size())) ||
        magic != kMagic) {
      problem(0, "file", "does not begin with the MCAP magic bytes: not an MCAP file");
      return;
    }
    data_crc_ = bytes::crc32(0, magic);
    uint64_t offset = kMagic.size();
    bool first = true;
    while (!stopped_) {
      if (offset == size_) {
        problem(offset, "file", "ends here without a footer: the file is truncated (the writer did not finish)");
        return;
      }
      if (size_ - offset < kRecordHeadBytes) {
        problem(offset, "file",
                "ends inside a record's opcode and length (" + std::to_string(size_ - offset) +
                    " bytes left): the file is truncated");
        return;
      }
      std::string head(kRecordHeadBytes, '\0');
      file_.read(head.data(), kRecordHeadBytes);
      bytes::Reader head_reader(head);
      const uint8_t opcode = head_reader.u8("opcode");
      const uint64_t length = head_reader.u64("length");
      const std::string name = opcode_name(opcode);
      if (length > size_ - offset - kRecordHeadBytes) {
        problem(offset, name,
                "says it is " + std::to_string(length) + " bytes long, the file has " +
                    std::to_string(size_ - offset - kRecordHeadBytes) +
                    " left: the file is truncated or the record is corrupted");
        return;
      }
      std::string content(length, '\0');
      file_.read(content.data(), static_cast<std::streamsize>(length));
      if (!file_) {
        problem(offset, name, std::string("cannot be read: ") + std::strerror(errno));
        return;
      }
      if (first && opcode != static_cast<uint8_t>(Opcode::Header)) {
        problem(offset, name, "comes where the header record must be");
      }
      first = false;
      if (opcode == static_cast<uint8_t>(Opcode::DataEnd)) {
        check_data_end(offset, content);
      } else if (opcode == static_cast<uint8_t>(Opcode::Footer)) {
        read_footer(offset, head, content);
        return;
      }
      if (!out_.data_end) {
        data_crc_ = bytes::crc32(data_crc_, head);
        data_crc_ = bytes::crc32(data_crc_, content);
      }
      if (opcode != static_cast<uint8_t>(Opcode::DataEnd)) dispatch(offset, opcode, content);
      offset += kRecordHeadBytes + length;
    }
  }

 private:
  void problem(uint64_t offset, const std::string& record, const std::string& what) {
    out_.problems.push_back({offset, record, what});
  }

  void dispatch(uint64_t offset, uint8_t opcode, std::string_view content) {
    const std::string name = opcode_name(opcode);
    try {
      switch (static_cast<Opcode>(opcode)) {
        case Opcode::Header: {
          bytes::Reader r(content);
          out_.profile = r.string("profile");
          out_.library = r.string("library");
          break;
        }
        case Opcode::Schema:
        case Opcode::Channel:
        case Opcode::Message: inner_record(offset, opcode, content); break;
        case Opcode::Chunk: read_chunk(offset, content); break;
        case Opcode::Metadata:
          if (!out_.data_end) out_.metadata.push_back(records::decode_metadata(content));
          break;
        case Opcode::Statistics: out_.statistics = records::decode_statistics(content); break;
        case Opcode::MessageIndex: records::decode_message_index(content); break;
        case Opcode::ChunkIndex: records::decode_chunk_index(content); break;
        case Opcode::SummaryOffset: records::decode_summary_offset(content); break;
        case Opcode::AttachmentIndex:
        case Opcode::Attachment:
        case Opcode::MetadataIndex:
        case Opcode::Footer:
        case Opcode::DataEnd: break;
        default:
          // Records may be added within the major version (0x01-0x7F) or by applications
          // (0x80-0xFF): skipped, as the specification asks. Opcode 0 is never valid.
          if (opcode == 0) problem(offset, name, "opcode 0 is not a record: the file is corrupted here");
          break;
      }
    } catch (const bytes::Truncated& e) {
      problem(offset, name, e.what());
    }
  }

  // Schema, channel or message, at the top level or inside a chunk.
  void inner_record(uint64_t offset, uint8_t opcode, std::string_view content) {
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::Schema: {
        auto schema = records::decode_schema(content);
        if (schema.id == 0) {
          problem(offset, "schema", "has id 0, which means no schema");
          return;
        }
        out_.schemas[schema.id] = std::move(schema);
        return;
      }
      case Opcode::Channel: {
        auto channel = records::decode_channel(content);
        if (channel.schema_id != 0 && !out_.schemas.count(channel.schema_id)) {
          problem(offset, "channel",
                  "'" + channel.topic + "' names schema " + std::to_string(channel.schema_id) +
                      ", which comes nowhere before it");
        }
        out_.channels[channel.id] = std::move(channel);
        return;
      }
      case Opcode::Message: {
        if (out_.data_end) {
          problem(offset, "message", "stands after the data end record");
          return;
        }
        auto message = records::decode_message(content);
        const auto channel = out_.channels.find(message.channel_id);
        if (channel == out_.channels.end()) {
          problem(offset, "message",
                  "is on channel " + std::to_string(message.channel_id) + ", which comes nowhere before it");
          return;
        }
        if (out_.messages == 0 || message.log_time_ns < out_.message_start_time_ns)
          out_.message_start_time_ns = message.log_time_ns;
        if (out_.messages == 0 || message.log_time_ns > out_.message_end_time_ns)
          out_.message_end_time_ns = message.log_time_ns;
        ++out_.messages;
        ++out_.message_counts[message.channel_id];
        if (on_message_ && !on_message_(channel->second, message)) stopped_ = true;
        return;
      }
      default: problem(offset, opcode_name(opcode), "may not stand inside a chunk"); return;
    }
  }

  void read_chunk(uint64_t offset, std::string_view content) {
    const auto chunk = records::decode_chunk(content);
    ++out_.chunks;
    std::string plain;
    if (chunk.compression.empty()) {
      plain = std::string(chunk.records);
    } else if (chunk.compression == "zstd") {
      const auto frame_size = ZSTD_getFrameContentSize(chunk.records.data(), chunk.records.size());
      if (chunk.uncompressed_size > kMaxChunkBytes || frame_size != chunk.uncompressed_size) {
        problem(offset, "chunk",
                "its compressed records do not hold the " + std::to_string(chunk.uncompressed_size) +
                    " bytes it claims: corrupted, its messages are skipped");
        return;
      }
      plain.resize(chunk.uncompressed_size);
      const size_t size = ZSTD_decompress(plain.data(), plain.size(), chunk.records.data(), chunk.records.size());
      if (ZSTD_isError(size) || size != chunk.uncompressed_size) {
        problem(offset, "chunk",
                std::string("its records do not decompress (") +
                    (ZSTD_isError(size) ? ZSTD_getErrorName(size) : "short") +
                    "): corrupted, its messages are skipped");
        return;
      }
    } else {
      problem(offset, "chunk",
              "uses compression '" + chunk.compression + "', which this reader does not have (zstd or none)");
      return;
    }
    if (chunk.compression.empty() && plain.size() != chunk.uncompressed_size) {
      problem(offset, "chunk",
              "holds " + std::to_string(plain.size()) + " bytes of records, claims " +
                  std::to_string(chunk.uncompressed_size));
      return;
    }
    if (chunk.uncompressed_crc != 0 && bytes::crc32(0, plain) != chunk.uncompressed_crc) {
      problem(offset, "chunk", "its records do not match their CRC: corrupted, its messages are skipped");
      return;
    }
    // The records inside; an offset into them is reported from the chunk's start.
    uint64_t inner = 0;
    while (inner < plain.size() && !stopped_) {
      if (plain.size() - inner < kRecordHeadBytes) {
        problem(offset, "chunk", "its records end inside a record head at inner byte " + std::to_string(inner));
        return;
      }
      bytes::Reader head(std::string_view(plain).substr(inner, kRecordHeadBytes));
      const uint8_t opcode = head.u8("opcode");
      const uint64_t length = head.u64("length");
      if (length > plain.size() - inner - kRecordHeadBytes) {
        problem(offset, "chunk",
                "its " + opcode_name(opcode) + " record at inner byte " + std::to_string(inner) +
                    " runs past the chunk's end");
        return;
      }
      try {
        inner_record(offset, opcode, std::string_view(plain).substr(inner + kRecordHeadBytes, length));
      } catch (const bytes::Truncated& e) {
        problem(offset, "chunk",
                "its " + opcode_name(opcode) + " record at inner byte " + std::to_string(inner) + ": " + e.what());
      }
      inner += kRecordHeadBytes + length;
    }
  }

  void check_data_end(uint64_t offset, std::string_view content) {
    out_.data_end = true;
    try {
      const uint32_t crc = records::decode_data_end(content);
      if (crc != 0 && crc != data_crc_) {
        problem(offset, "data end", "the data section does not match its CRC: some record before here is corrupted");
      }
    } catch (const bytes::Truncated& e) {
      problem(offset, "data end", e.what());
    }
  }

  void read_footer(uint64_t offset, std::string_view head, std::string_view content) {
    records::Footer footer;
    try {
      footer = records::decode_footer(content);
    } catch (const bytes::Truncated& e) {
      problem(offset, "footer", e.what());
      return;
    }
    if (!out_.data_end) problem(offset, "footer", "comes without a data end record before it");
    if (footer.summary_crc != 0 && footer.summary_start != 0) {
      if (footer.summary_start > offset) {
        problem(offset, "footer",
                "its summary start " + std::to_string(footer.summary_start) + " lies past the footer");
      } else {
        uint32_t crc = crc_of_range(footer.summary_start, offset);
        crc = bytes::crc32(crc, head);
        crc = bytes::crc32(crc, content.substr(0, 16));
        if (crc != footer.summary_crc) problem(offset, "footer", "the summary does not match its CRC: corrupted");
      }
    }
    std::string magic(kMagic.size(), '\0');
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(offset + kRecordHeadBytes + content.size()));
    if (!file_.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic) {
      problem(offset + kRecordHeadBytes + content.size(), "file", "does not end with the MCAP magic bytes");
      return;
    }
    if (offset + kRecordHeadBytes + content.size() + kMagic.size() != size_) {
      problem(offset, "file", "has bytes after its closing magic");
    }
    out_.footer = true;
  }

  uint32_t crc_of_range(uint64_t begin, uint64_t end) {
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(begin));
    uint32_t crc = 0;
    std::string buffer(1 << 16, '\0');
    uint64_t left = end - begin;
    while (left > 0 && file_) {
      const auto piece = static_cast<std::streamsize>(std::min<uint64_t>(left, buffer.size()));
      file_.read(buffer.data(), piece);
      crc = bytes::crc32(crc, std::string_view(buffer.data(), static_cast<size_t>(file_.gcount())));
      left -= static_cast<uint64_t>(file_.gcount());
      if (file_.gcount() == 0) break;
    }
    return crc;
  }

 public:
  bool stopped() const { return stopped_; }

 private:
  std::ifstream& file_;
  uint64_t size_;
  const MessageCallback& on_message_;
  McapContents& out_;
  uint32_t data_crc_ = 0;
  bool stopped_ = false;
};

}  // namespace

McapContents read_mcap(const std::filesystem::path& path, const MessageCallback& on_message) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw McapError("cannot open " + path.string() + ": " + std::strerror(errno));
  std::error_code error;
  McapContents contents;
  contents.file_bytes = std::filesystem::file_size(path, error);
  if (error) throw McapError("cannot read the size of " + path.string() + ": " + error.message());
  LinearReader reader(file, contents.file_bytes, on_message, contents);
  reader.read();
  // The summary's statistics must agree with what the data section held.
  if (!reader.stopped() && contents.statistics && contents.problems.empty() && contents.footer) {
    const auto& statistics = *contents.statistics;
    if (statistics.message_count != contents.messages) {
      contents.problems.push_back({0, "statistics",
                                   "counts " + std::to_string(statistics.message_count) + " messages, the file holds " +
                                       std::to_string(contents.messages)});
    }
    if (statistics.chunk_count != contents.chunks) {
      contents.problems.push_back({0, "statistics",
                                   "counts " + std::to_string(statistics.chunk_count) + " chunks, the file holds " +
                                       std::to_string(contents.chunks)});
    }
  }
  return contents;
}

}  // namespace fourlegs::record
