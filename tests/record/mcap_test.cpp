// The MCAP writer and reader against the specification's rules: what is written is read back
// with its schemas, channels, metadata and statistics; the indexes point at the messages; and a
// file cut short or damaged anywhere is reported with its offset and record, never a crash,
// with every message before the damage still read.
#include <fourlegs/record/mcap_reader.hpp>
#include <fourlegs/record/mcap_writer.hpp>

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace fourlegs::record {
namespace {

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& path, std::string_view data) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
}

uint64_t u64_at(std::string_view data, size_t at) {
  uint64_t value = 0;
  for (size_t i = 0; i < 8; ++i) value |= static_cast<uint64_t>(static_cast<uint8_t>(data[at + i])) << (8 * i);
  return value;
}

// Where the top-level records with `opcode` begin, walking the file from its header.
std::vector<size_t> records_of(std::string_view data, Opcode opcode) {
  std::vector<size_t> found;
  for (size_t at = kMagic.size(); at + 9 <= data.size() - kMagic.size();) {
    if (static_cast<uint8_t>(data[at]) == static_cast<uint8_t>(opcode)) found.push_back(at);
    if (static_cast<uint8_t>(data[at]) == static_cast<uint8_t>(Opcode::Footer)) break;
    at += 9 + u64_at(data, at + 1);
  }
  return found;
}

// Two channels, `messages` messages alternating between them, small chunks so there are several.
void write_sample(const std::filesystem::path& path, int messages, size_t chunk_bytes = 256) {
  McapWriter writer(path, {.chunk_bytes = chunk_bytes});
  writer.add_metadata({"match", {{"seed", "7"}, {"match_id", "abc"}}});
  const auto schema = writer.add_schema("fourlegs::Thing", "omgidl", "module fourlegs { struct Thing { long x; }; };");
  const auto a = writer.add_channel(schema, "a/topic", "cdr", {{"k", "v"}});
  const auto b = writer.add_channel(schema, "b/topic", "cdr");
  for (int i = 0; i < messages; ++i) {
    const std::string data = "payload-" + std::to_string(i);
    writer.write(i % 2 == 0 ? a : b, static_cast<uint32_t>(i / 2), 1000 * static_cast<uint64_t>(i),
                 1000 * static_cast<uint64_t>(i), data);
  }
  ASSERT_TRUE(writer.close()) << writer.error();
}

TEST(Mcap, WhatIsWrittenIsReadBackWithItsSummary) {
  testing::TempDir dir;
  const auto path = dir.path() / "a.mcap";
  write_sample(path, 100);
  std::vector<Message> seen;
  const auto contents = read_mcap(path, [&](const Channel& channel, const Message& message) {
    EXPECT_EQ(channel.id, message.channel_id);
    seen.push_back(message);
    return true;
  });
  EXPECT_TRUE(contents.intact()) << (contents.problems.empty() ? "" : contents.problems.front().to_string());
  ASSERT_EQ(seen.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(seen[i].data, "payload-" + std::to_string(i));
    EXPECT_EQ(seen[i].log_time_ns, 1000u * static_cast<uint64_t>(i));
    EXPECT_EQ(seen[i].sequence, static_cast<uint32_t>(i / 2));
  }
  ASSERT_EQ(contents.channels.size(), 2u);
  EXPECT_EQ(contents.channels.at(1).topic, "a/topic");
  EXPECT_EQ(contents.channels.at(1).metadata.at("k"), "v");
  EXPECT_EQ(contents.schemas.at(1).encoding, "omgidl");
  ASSERT_EQ(contents.metadata.size(), 1u);
  EXPECT_EQ(contents.metadata[0].values.at("seed"), "7");
  EXPECT_GT(contents.chunks, 3u) << "256-byte chunks: the 100 messages span several";
  ASSERT_TRUE(contents.statistics);
  EXPECT_EQ(contents.statistics->message_count, 100u);
  EXPECT_EQ(contents.statistics->chunk_count, contents.chunks);
  EXPECT_EQ(contents.statistics->channel_message_counts.at(2), 50u);
  EXPECT_EQ(contents.statistics->message_end_time_ns, 99000u);
  EXPECT_EQ(contents.library, "fourlegs");
}

TEST(Mcap, AReaderCanStopEarly) {
  testing::TempDir dir;
  write_sample(dir.path() / "a.mcap", 50);
  int seen = 0;
  const auto contents = read_mcap(dir.path() / "a.mcap", [&](const Channel&, const Message&) { return ++seen < 5; });
  EXPECT_EQ(seen, 5);
  EXPECT_TRUE(contents.problems.empty());
}

// The footer leads to the summary offsets, they to the chunk indexes, and those to the chunks
// and their message indexes, whose offsets land on message records: the path Foxglove takes.
TEST(Mcap, TheFooterLeadsThroughTheIndexesToEveryChunk) {
  testing::TempDir dir;
  const auto path = dir.path() / "a.mcap";
  write_sample(path, 40);
  const std::string data = file_bytes(path);
  ASSERT_EQ(data.substr(0, 8), kMagic);
  ASSERT_EQ(data.substr(data.size() - 8), kMagic);
  const size_t footer = data.size() - 8 - (1 + 8 + 20);
  ASSERT_EQ(static_cast<uint8_t>(data[footer]), static_cast<uint8_t>(Opcode::Footer));
  const uint64_t summary_start = u64_at(data, footer + 9);
  const uint64_t summary_offset_start = u64_at(data, footer + 17);
  ASSERT_GT(summary_offset_start, summary_start);
  // Walk the summary offsets; find the chunk index group.
  uint64_t chunk_group_start = 0, chunk_group_length = 0;
  for (size_t at = summary_offset_start; at < footer;) {
    ASSERT_EQ(static_cast<uint8_t>(data[at]), static_cast<uint8_t>(Opcode::SummaryOffset));
    const uint64_t length = u64_at(data, at + 1);
    if (static_cast<uint8_t>(data[at + 9]) == static_cast<uint8_t>(Opcode::ChunkIndex)) {
      chunk_group_start = u64_at(data, at + 10);
      chunk_group_length = u64_at(data, at + 18);
    }
    at += 9 + length;
  }
  ASSERT_GT(chunk_group_length, 0u);
  int chunks = 0;
  for (size_t at = chunk_group_start; at < chunk_group_start + chunk_group_length; ++chunks) {
    ASSERT_EQ(static_cast<uint8_t>(data[at]), static_cast<uint8_t>(Opcode::ChunkIndex));
    const uint64_t length = u64_at(data, at + 1);
    const uint64_t chunk_start = u64_at(data, at + 9 + 16);
    const uint64_t chunk_length = u64_at(data, at + 9 + 24);
    EXPECT_EQ(static_cast<uint8_t>(data[chunk_start]), static_cast<uint8_t>(Opcode::Chunk));
    EXPECT_EQ(chunk_length, 9 + u64_at(data, chunk_start + 1)) << "chunk_length counts the opcode and length";
    // The first message index offset (map: u32 byte length, then u16 channel, u64 offset).
    const size_t map_at = at + 9 + 32;
    const uint64_t first_index = u64_at(data, map_at + 4 + 2);
    EXPECT_EQ(first_index, chunk_start + chunk_length) << "the message indexes follow their chunk";
    EXPECT_EQ(static_cast<uint8_t>(data[first_index]), static_cast<uint8_t>(Opcode::MessageIndex));
    at += 9 + length;
  }
  const auto contents = read_mcap(path);
  EXPECT_EQ(static_cast<uint64_t>(chunks), contents.chunks);
}

TEST(Mcap, AFileCutShortAnywhereIsReportedAndReadUpToTheCut) {
  testing::TempDir dir;
  const auto path = dir.path() / "a.mcap";
  write_sample(path, 60);
  const std::string data = file_bytes(path);
  const auto cut = dir.path() / "cut.mcap";
  uint64_t previous_messages = 0;
  for (size_t size = 0; size < data.size(); size += 7) {
    write_bytes(cut, std::string_view(data).substr(0, size));
    const auto contents = read_mcap(cut);
    ASSERT_FALSE(contents.intact()) << "cut at " << size;
    ASSERT_FALSE(contents.problems.empty()) << "cut at " << size;
    EXPECT_LE(contents.problems.front().offset, size) << contents.problems.front().to_string();
    EXPECT_GE(contents.messages, previous_messages) << "a longer piece never yields fewer messages";
    previous_messages = contents.messages;
  }
  EXPECT_EQ(previous_messages, 60u) << "a file cut inside its summary still gives every message";
}

TEST(Mcap, ADamagedChunkIsSkippedAndTheRestIsRead) {
  testing::TempDir dir;
  const auto path = dir.path() / "a.mcap";
  write_sample(path, 60);
  std::string data = file_bytes(path);
  // The first chunk's compressed records begin after its fixed fields; damage one byte there.
  const auto chunks = records_of(data, Opcode::Chunk);
  ASSERT_GT(chunks.size(), 3u);
  const size_t first_chunk = chunks.front();
  const size_t records_at = first_chunk + 9 + 8 + 8 + 8 + 4 + 4 + 4 + 8;
  data[records_at + 10] = static_cast<char>(data[records_at + 10] ^ 0x5A);
  write_bytes(path, data);
  const auto contents = read_mcap(path);
  ASSERT_FALSE(contents.problems.empty());
  const auto& problem = contents.problems.front();
  EXPECT_EQ(problem.offset, first_chunk);
  EXPECT_EQ(problem.record, "chunk");
  EXPECT_NE(problem.to_string().find("byte " + std::to_string(first_chunk) + " (chunk)"), std::string::npos);
  EXPECT_GT(contents.messages, 30u) << "the chunks after the damaged one are read";
  EXPECT_LT(contents.messages, 60u);
  EXPECT_TRUE(contents.footer);
}

TEST(Mcap, RandomDamageNeverCrashesTheReader) {
  testing::TempDir dir;
  const auto path = dir.path() / "a.mcap";
  write_sample(path, 40, 128);
  const std::string clean = file_bytes(path);
  std::mt19937 random(11);
  int reported = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string data = clean;
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int f = 0; f < flips; ++f) data[random() % data.size()] = static_cast<char>(random());
    write_bytes(path, data);
    const auto contents = read_mcap(path);
    if (data != clean && !contents.problems.empty()) ++reported;
    EXPECT_LE(contents.messages, 40u);
  }
  EXPECT_GT(reported, 250) << "nearly every damaged byte is noticed (CRCs cover the data and the summary)";
}

TEST(Mcap, NotAnMcapFileSaysSo) {
  testing::TempDir dir;
  write_bytes(dir.path() / "x.mcap", "hello, this is text");
  const auto contents = read_mcap(dir.path() / "x.mcap");
  ASSERT_EQ(contents.problems.size(), 1u);
  EXPECT_NE(contents.problems[0].what.find("not an MCAP file"), std::string::npos);
  EXPECT_THROW(read_mcap(dir.path() / "missing.mcap"), McapError);
  EXPECT_THROW(McapWriter(dir.path() / "no/such/folder/a.mcap"), McapError);
}

TEST(Mcap, AMessageOnAChannelThatWasNotAddedIsRefused) {
  testing::TempDir dir;
  McapWriter writer(dir.path() / "a.mcap");
  EXPECT_THROW(writer.write(3, 0, 0, 0, "x"), std::invalid_argument);
  EXPECT_THROW(writer.add_channel(9, "t", "cdr"), std::invalid_argument);
  EXPECT_TRUE(writer.close());
  const auto contents = read_mcap(dir.path() / "a.mcap");
  EXPECT_TRUE(contents.intact());
  EXPECT_EQ(contents.messages, 0u);
}

}  // namespace
}  // namespace fourlegs::record
