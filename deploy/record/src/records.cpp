#include "records.hpp"

#include <zlib.h>

namespace fourlegs::record {

std::string opcode_name(uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::Header: return "header";
    case Opcode::Footer: return "footer";
    case Opcode::Schema: return "schema";
    case Opcode::Channel: return "channel";
    case Opcode::Message: return "message";
    case Opcode::Chunk: return "chunk";
    case Opcode::MessageIndex: return "message index";
    case Opcode::ChunkIndex: return "chunk index";
    case Opcode::Attachment: return "attachment";
    case Opcode::AttachmentIndex: return "attachment index";
    case Opcode::Statistics: return "statistics";
    case Opcode::Metadata: return "metadata";
    case Opcode::MetadataIndex: return "metadata index";
    case Opcode::SummaryOffset: return "summary offset";
    case Opcode::DataEnd: return "data end";
  }
  char text[16];
  std::snprintf(text, sizeof text, "opcode 0x%02x", opcode);
  return text;
}

namespace bytes {

uint32_t crc32(uint32_t crc, std::string_view data) {
  // zlib takes a uInt length: feed very large buffers in pieces.
  constexpr size_t kPiece = size_t{1} << 30;
  while (!data.empty()) {
    const size_t size = std::min(data.size(), kPiece);
    crc = static_cast<uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(size)));
    data.remove_prefix(size);
  }
  return crc;
}

void append_record(std::string& out, Opcode opcode, std::string_view content) {
  Writer writer(out);
  writer.u8(static_cast<uint8_t>(opcode));
  writer.u64(content.size());
  writer.raw(content);
}

}  // namespace bytes

namespace records {

std::string encode_header(std::string_view profile, std::string_view library) {
  std::string out;
  bytes::Writer w(out);
  w.string(profile);
  w.string(library);
  return out;
}

std::string encode(const Schema& schema) {
  std::string out;
  bytes::Writer w(out);
  w.u16(schema.id);
  w.string(schema.name);
  w.string(schema.encoding);
  w.string(schema.data);  // uint32 length-prefixed bytes
  return out;
}

std::string encode(const Channel& channel) {
  std::string out;
  bytes::Writer w(out);
  w.u16(channel.id);
  w.u16(channel.schema_id);
  w.string(channel.topic);
  w.string(channel.message_encoding);
  w.string_map(channel.metadata);
  return out;
}

std::string encode(const Message& message) {
  std::string out;
  out.reserve(22 + message.data.size());
  bytes::Writer w(out);
  w.u16(message.channel_id);
  w.u32(message.sequence);
  w.u64(message.log_time_ns);
  w.u64(message.publish_time_ns);
  w.raw(message.data);
  return out;
}

std::string encode(const Metadata& metadata) {
  std::string out;
  bytes::Writer w(out);
  w.string(metadata.name);
  w.string_map(metadata.values);
  return out;
}

std::string encode(const Chunk& chunk) {
  std::string out;
  out.reserve(40 + chunk.compression.size() + chunk.records.size());
  bytes::Writer w(out);
  w.u64(chunk.message_start_time_ns);
  w.u64(chunk.message_end_time_ns);
  w.u64(chunk.uncompressed_size);
  w.u32(chunk.uncompressed_crc);
  w.string(chunk.compression);
  w.u64(chunk.records.size());  // uint64 length-prefixed bytes
  w.raw(chunk.records);
  return out;
}

std::string encode(const MessageIndex& index) {
  std::string out;
  bytes::Writer w(out);
  w.u16(index.channel_id);
  w.u32(static_cast<uint32_t>(index.entries.size() * 16));
  for (const auto& [time, offset] : index.entries) {
    w.u64(time);
    w.u64(offset);
  }
  return out;
}

std::string encode(const ChunkIndex& index) {
  std::string out;
  bytes::Writer w(out);
  w.u64(index.message_start_time_ns);
  w.u64(index.message_end_time_ns);
  w.u64(index.chunk_start_offset);
  w.u64(index.chunk_length);
  w.u16_u64_map(index.message_index_offsets);
  w.u64(index.message_index_length);
  w.string(index.compression);
  w.u64(index.compressed_size);
  w.u64(index.uncompressed_size);
  return out;
}

std::string encode(const MetadataIndex& index) {
  std::string out;
  bytes::Writer w(out);
  w.u64(index.offset);
  w.u64(index.length);
  w.string(index.name);
  return out;
}

std::string encode(const Statistics& statistics) {
  std::string out;
  bytes::Writer w(out);
  w.u64(statistics.message_count);
  w.u16(statistics.schema_count);
  w.u32(statistics.channel_count);
  w.u32(statistics.attachment_count);
  w.u32(statistics.metadata_count);
  w.u32(statistics.chunk_count);
  w.u64(statistics.message_start_time_ns);
  w.u64(statistics.message_end_time_ns);
  w.u16_u64_map(statistics.channel_message_counts);
  return out;
}

std::string encode(const SummaryOffset& offset) {
  std::string out;
  bytes::Writer w(out);
  w.u8(offset.group_opcode);
  w.u64(offset.group_start);
  w.u64(offset.group_length);
  return out;
}

std::string encode_data_end(uint32_t data_section_crc) {
  std::string out;
  bytes::Writer(out).u32(data_section_crc);
  return out;
}

std::string encode_footer_fields(uint64_t summary_start, uint64_t summary_offset_start) {
  std::string out;
  bytes::Writer w(out);
  w.u64(summary_start);
  w.u64(summary_offset_start);
  return out;
}

Schema decode_schema(std::string_view content) {
  bytes::Reader r(content);
  Schema schema;
  schema.id = r.u16("id");
  schema.name = r.string("name");
  schema.encoding = r.string("encoding");
  schema.data = r.string("data");
  return schema;
}

Channel decode_channel(std::string_view content) {
  bytes::Reader r(content);
  Channel channel;
  channel.id = r.u16("id");
  channel.schema_id = r.u16("schema_id");
  channel.topic = r.string("topic");
  channel.message_encoding = r.string("message_encoding");
  channel.metadata = r.string_map("metadata");
  return channel;
}

Message decode_message(std::string_view content) {
  bytes::Reader r(content);
  Message message;
  message.channel_id = r.u16("channel_id");
  message.sequence = r.u32("sequence");
  message.log_time_ns = r.u64("log_time");
  message.publish_time_ns = r.u64("publish_time");
  message.data = std::string(r.rest());
  return message;
}

Metadata decode_metadata(std::string_view content) {
  bytes::Reader r(content);
  Metadata metadata;
  metadata.name = r.string("name");
  metadata.values = r.string_map("metadata");
  return metadata;
}

Chunk decode_chunk(std::string_view content) {
  bytes::Reader r(content);
  Chunk chunk;
  chunk.message_start_time_ns = r.u64("message_start_time");
  chunk.message_end_time_ns = r.u64("message_end_time");
  chunk.uncompressed_size = r.u64("uncompressed_size");
  chunk.uncompressed_crc = r.u32("uncompressed_crc");
  chunk.compression = r.string("compression");
  chunk.records = r.raw(r.u64("records"), "records");
  return chunk;
}

MessageIndex decode_message_index(std::string_view content) {
  bytes::Reader r(content);
  MessageIndex index;
  index.channel_id = r.u16("channel_id");
  bytes::Reader entries(r.raw(r.u32("records"), "records"));
  while (!entries.at_end()) {
    const auto time = entries.u64("records");
    index.entries.emplace_back(time, entries.u64("records"));
  }
  return index;
}

ChunkIndex decode_chunk_index(std::string_view content) {
  bytes::Reader r(content);
  ChunkIndex index;
  index.message_start_time_ns = r.u64("message_start_time");
  index.message_end_time_ns = r.u64("message_end_time");
  index.chunk_start_offset = r.u64("chunk_start_offset");
  index.chunk_length = r.u64("chunk_length");
  index.message_index_offsets = r.u16_u64_map("message_index_offsets");
  index.message_index_length = r.u64("message_index_length");
  index.compression = r.string("compression");
  index.compressed_size = r.u64("compressed_size");
  index.uncompressed_size = r.u64("uncompressed_size");
  return index;
}

Statistics decode_statistics(std::string_view content) {
  bytes::Reader r(content);
  Statistics statistics;
  statistics.message_count = r.u64("message_count");
  statistics.schema_count = r.u16("schema_count");
  statistics.channel_count = r.u32("channel_count");
  statistics.attachment_count = r.u32("attachment_count");
  statistics.metadata_count = r.u32("metadata_count");
  statistics.chunk_count = r.u32("chunk_count");
  statistics.message_start_time_ns = r.u64("message_start_time");
  statistics.message_end_time_ns = r.u64("message_end_time");
  statistics.channel_message_counts = r.u16_u64_map("channel_message_counts");
  return statistics;
}

SummaryOffset decode_summary_offset(std::string_view content) {
  bytes::Reader r(content);
  SummaryOffset offset;
  offset.group_opcode = r.u8("group_opcode");
  offset.group_start = r.u64("group_start");
  offset.group_length = r.u64("group_length");
  return offset;
}

Footer decode_footer(std::string_view content) {
  bytes::Reader r(content);
  Footer footer;
  footer.summary_start = r.u64("summary_start");
  footer.summary_offset_start = r.u64("summary_offset_start");
  footer.summary_crc = r.u32("summary_crc");
  return footer;
}

uint32_t decode_data_end(std::string_view content) { return bytes::Reader(content).u32("data_section_crc"); }

}  // namespace records
}  // namespace fourlegs::record
