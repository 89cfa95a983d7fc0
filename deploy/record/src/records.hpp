#pragma once
// Content of each MCAP record the match log writes or reads, field by field as the specification
// lists them. Decoding throws bytes::Truncated when the content is too short.

#include "bytes.hpp"

#include <fourlegs/record/mcap.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::record::records {

struct Chunk {
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  std::string_view records;  // compressed as `compression` says
};

struct MessageIndex {
  uint16_t channel_id = 0;
  std::vector<std::pair<uint64_t, uint64_t>> entries;  // log time, offset in the uncompressed chunk records
};

struct ChunkIndex {
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;  // the whole record, opcode and length included
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

std::string encode_header(std::string_view profile, std::string_view library);
std::string encode(const Schema& schema);
std::string encode(const Channel& channel);
// The message record's fixed fields followed by its data.
std::string encode(const Message& message);
std::string encode(const Metadata& metadata);
std::string encode(const Chunk& chunk);
std::string encode(const MessageIndex& index);
std::string encode(const ChunkIndex& index);
std::string encode(const MetadataIndex& index);
std::string encode(const Statistics& statistics);
std::string encode(const SummaryOffset& offset);
std::string encode_data_end(uint32_t data_section_crc);
// Without the CRC: the footer's CRC covers the summary and these first two fields.
std::string encode_footer_fields(uint64_t summary_start, uint64_t summary_offset_start);

Schema decode_schema(std::string_view content);
Channel decode_channel(std::string_view content);
Message decode_message(std::string_view content);
Metadata decode_metadata(std::string_view content);
Chunk decode_chunk(std::string_view content);
MessageIndex decode_message_index(std::string_view content);
ChunkIndex decode_chunk_index(std::string_view content);
Statistics decode_statistics(std::string_view content);
SummaryOffset decode_summary_offset(std::string_view content);
Footer decode_footer(std::string_view content);
uint32_t decode_data_end(std::string_view content);

}  // namespace fourlegs::record::records
