#include <fourlegs/record/mcap_writer.hpp>

#include "records.hpp"

#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fourlegs::record {

struct McapWriter::Impl {
  std::FILE* file = nullptr;
  uint64_t offset = 0;
  uint32_t data_crc = 0;  // every byte from the start of the file, up to the data end
  bool in_data = true;
  uint32_t summary_crc = 0;  // every byte from the summary's start, through the footer's offsets
  bool in_summary = false;

  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  Statistics statistics;
  std::vector<records::ChunkIndex> chunk_indexes;
  std::vector<records::MetadataIndex> metadata_indexes;

  // The chunk being filled.
  std::string chunk_records;
  std::map<uint16_t, records::MessageIndex> chunk_message_indexes;
  uint64_t chunk_start_ns = 0;
  uint64_t chunk_end_ns = 0;
  bool chunk_has_messages = false;

  ZSTD_CCtx* zstd = nullptr;
  std::string compressed;

  ~Impl() {
    if (zstd) ZSTD_freeCCtx(zstd);
    if (file) std::fclose(file);
  }
};

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  impl_->file = std::fopen(path.c_str(), "wb");
  if (!impl_->file) {
    throw McapError("cannot create " + path.string() + ": " + std::strerror(errno) +
                    " (check that its folder exists and is writable)");
  }
  impl_->zstd = ZSTD_createCCtx();
  if (!impl_->zstd) throw McapError("cannot make a zstd compressor for " + path.string());
  emit(kMagic);
  emit_record(Opcode::Header, records::encode_header(options_.profile, options_.library));
}

McapWriter::~McapWriter() { close(); }

void McapWriter::emit(std::string_view data) {
  auto& impl = *impl_;
  if (impl.in_data) impl.data_crc = bytes::crc32(impl.data_crc, data);
  if (impl.in_summary) impl.summary_crc = bytes::crc32(impl.summary_crc, data);
  impl.offset += data.size();
  stats_.file_bytes = impl.offset;
  if (!error_.empty()) return;
  if (std::fwrite(data.data(), 1, data.size(), impl.file) != data.size()) {
    error_ = "cannot write " + path_.string() + ": " + std::strerror(errno) + " (check the free disk space)";
  }
}

void McapWriter::emit_record(Opcode opcode, std::string_view content) {
  std::string head;
  bytes::Writer w(head);
  w.u8(static_cast<uint8_t>(opcode));
  w.u64(content.size());
  emit(head);
  emit(content);
}

uint16_t McapWriter::add_schema(std::string name, std::string encoding, std::string data) {
  auto& impl = *impl_;
  Schema schema{static_cast<uint16_t>(impl.schemas.size() + 1), std::move(name), std::move(encoding), std::move(data)};
  // Schemas and channels stand in the data section outside the chunks: a damaged chunk never
  // takes the definitions of later messages with it.
  emit_record(Opcode::Schema, records::encode(schema));
  impl.schemas.push_back(std::move(schema));
  return impl.schemas.back().id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, std::string topic, std::string message_encoding,
                                 std::map<std::string, std::string> metadata) {
  auto& impl = *impl_;
  if (schema_id == 0 || schema_id > impl.schemas.size()) {
    throw std::invalid_argument("channel " + topic + " names schema " + std::to_string(schema_id) +
                                ", which was not added");
  }
  Channel channel{static_cast<uint16_t>(impl.channels.size() + 1), schema_id, std::move(topic),
                  std::move(message_encoding), std::move(metadata)};
  emit_record(Opcode::Channel, records::encode(channel));
  impl.channels.push_back(std::move(channel));
  return impl.channels.back().id;
}

void McapWriter::add_metadata(const Metadata& metadata) {
  auto& impl = *impl_;
  const std::string content = records::encode(metadata);
  // Metadata records stand between chunks in the data section, never inside one.
  impl.metadata_indexes.push_back({impl.offset, 1 + 8 + content.size(), metadata.name});
  emit_record(Opcode::Metadata, content);
  ++impl.statistics.metadata_count;
}

void McapWriter::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                       std::string_view data) {
  auto& impl = *impl_;
  if (closed_) return;
  if (channel_id == 0 || channel_id > impl.channels.size()) {
    throw std::invalid_argument("message on channel " + std::to_string(channel_id) + ", which was not added");
  }
  if (options_.chunk_span_ns > 0 && impl.chunk_has_messages && log_time_ns >= impl.chunk_start_ns &&
      log_time_ns - impl.chunk_start_ns >= options_.chunk_span_ns) {
    flush_chunk();
  }
  auto& index = impl.chunk_message_indexes[channel_id];
  index.channel_id = channel_id;
  index.entries.emplace_back(log_time_ns, impl.chunk_records.size());

  std::string head;
  bytes::Writer w(head);
  w.u8(static_cast<uint8_t>(Opcode::Message));
  w.u64(2 + 4 + 8 + 8 + data.size());
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  impl.chunk_records += head;
  impl.chunk_records += data;

  if (!impl.chunk_has_messages || log_time_ns < impl.chunk_start_ns) impl.chunk_start_ns = log_time_ns;
  if (!impl.chunk_has_messages || log_time_ns > impl.chunk_end_ns) impl.chunk_end_ns = log_time_ns;
  impl.chunk_has_messages = true;

  auto& statistics = impl.statistics;
  if (statistics.message_count == 0 || log_time_ns < statistics.message_start_time_ns)
    statistics.message_start_time_ns = log_time_ns;
  if (statistics.message_count == 0 || log_time_ns > statistics.message_end_time_ns)
    statistics.message_end_time_ns = log_time_ns;
  ++statistics.message_count;
  ++statistics.channel_message_counts[channel_id];
  ++stats_.messages;

  if (impl.chunk_records.size() >= options_.chunk_bytes) flush_chunk();
}

void McapWriter::flush_chunk() {
  auto& impl = *impl_;
  if (impl.chunk_records.empty()) return;
  const std::string_view uncompressed = impl.chunk_records;
  impl.compressed.resize(ZSTD_compressBound(uncompressed.size()));
  const size_t size = ZSTD_compressCCtx(impl.zstd, impl.compressed.data(), impl.compressed.size(), uncompressed.data(),
                                        uncompressed.size(), options_.zstd_level);
  records::Chunk chunk;
  if (ZSTD_isError(size)) {
    // Never seen with a buffer of the compress bound; the chunk then goes in uncompressed.
    chunk.records = uncompressed;
  } else {
    chunk.compression = "zstd";
    chunk.records = std::string_view(impl.compressed.data(), size);
  }
  chunk.message_start_time_ns = impl.chunk_has_messages ? impl.chunk_start_ns : 0;
  chunk.message_end_time_ns = impl.chunk_has_messages ? impl.chunk_end_ns : 0;
  chunk.uncompressed_size = uncompressed.size();
  chunk.uncompressed_crc = bytes::crc32(0, uncompressed);

  records::ChunkIndex index;
  index.message_start_time_ns = chunk.message_start_time_ns;
  index.message_end_time_ns = chunk.message_end_time_ns;
  index.chunk_start_offset = impl.offset;
  index.compression = chunk.compression;
  index.compressed_size = chunk.records.size();
  index.uncompressed_size = chunk.uncompressed_size;
  emit_record(Opcode::Chunk, records::encode(chunk));
  index.chunk_length = impl.offset - index.chunk_start_offset;
  stats_.uncompressed_bytes += uncompressed.size();

  const uint64_t indexes_start = impl.offset;
  for (const auto& [channel_id, message_index] : impl.chunk_message_indexes) {
    index.message_index_offsets[channel_id] = impl.offset;
    emit_record(Opcode::MessageIndex, records::encode(message_index));
  }
  index.message_index_length = impl.offset - indexes_start;
  impl.chunk_indexes.push_back(std::move(index));
  ++impl.statistics.chunk_count;
  ++stats_.chunks;

  impl.chunk_records.clear();
  impl.chunk_message_indexes.clear();
  impl.chunk_has_messages = false;
}

void McapWriter::write_summary() {
  auto& impl = *impl_;
  const uint64_t summary_start = impl.offset;
  impl.in_summary = true;
  std::vector<records::SummaryOffset> offsets;
  // The summary's records are grouped by opcode; each group gets a summary offset.
  auto group = [&](Opcode opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const uint64_t start = impl.offset;
    for (const auto& content : contents) emit_record(opcode, content);
    offsets.push_back({static_cast<uint8_t>(opcode), start, impl.offset - start});
  };
  std::vector<std::string> contents;
  for (const auto& schema : impl.schemas) contents.push_back(records::encode(schema));
  group(Opcode::Schema, contents);
  contents.clear();
  for (const auto& channel : impl.channels) contents.push_back(records::encode(channel));
  group(Opcode::Channel, contents);
  impl.statistics.schema_count = static_cast<uint16_t>(impl.schemas.size());
  impl.statistics.channel_count = static_cast<uint32_t>(impl.channels.size());
  group(Opcode::Statistics, {records::encode(impl.statistics)});
  contents.clear();
  for (const auto& index : impl.chunk_indexes) contents.push_back(records::encode(index));
  group(Opcode::ChunkIndex, contents);
  contents.clear();
  for (const auto& index : impl.metadata_indexes) contents.push_back(records::encode(index));
  group(Opcode::MetadataIndex, contents);

  const uint64_t summary_offset_start = impl.offset;
  for (const auto& offset : offsets) emit_record(Opcode::SummaryOffset, records::encode(offset));

  // The footer's CRC covers the summary, the summary offsets and the footer up to itself.
  std::string footer;
  bytes::Writer w(footer);
  w.u8(static_cast<uint8_t>(Opcode::Footer));
  w.u64(8 + 8 + 4);
  w.raw(records::encode_footer_fields(summary_start, summary_offset_start));
  emit(footer);
  impl.in_summary = false;
  std::string crc;
  bytes::Writer(crc).u32(impl.summary_crc);
  emit(crc);
  emit(kMagic);
}

bool McapWriter::close() {
  if (closed_) return error_.empty();
  closed_ = true;
  auto& impl = *impl_;
  flush_chunk();
  const uint32_t data_crc = impl.data_crc;
  impl.in_data = false;
  emit_record(Opcode::DataEnd, records::encode_data_end(data_crc));
  write_summary();
  if (std::fclose(impl.file) != 0 && error_.empty()) {
    error_ = "cannot finish " + path_.string() + ": " + std::strerror(errno) + " (check the free disk space)";
  }
  impl.file = nullptr;
  return error_.empty();
}

}  // namespace fourlegs::record
