// The game controller's journal: round trip, torn and corrupted lines, foreign files, repair on
// reopen, and the replay time of a long match.

#include <fourlegs/game_controller/journal.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fourlegs::game_controller {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return std::move(content).str();
}

void write_file(const fs::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
}

std::vector<std::string> lines_of(const std::string& content) {
  std::vector<std::string> lines;
  std::istringstream in(content);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Byte offset where line number (1-based) starts.
size_t line_offset(const std::string& content, size_t line_number) {
  size_t offset = 0;
  for (size_t i = 1; i < line_number; ++i) offset = content.find('\n', offset) + 1;
  return offset;
}

JournalState state_at(uint32_t step) {
  JournalState s;
  s.phase = step % 5;
  s.first_half = step % 2 == 0;
  s.kick_off_team = step % 2;
  s.secs_remaining = 600 - step % 600;
  s.game_time_ms = 1000ull * step + 17;
  s.drop_in_team = (step + 1) % 2;
  s.drop_in_time = step % 60;
  s.score = {step % 7, step % 3};
  for (uint32_t team = 0; team < 2; ++team) {
    for (uint32_t i = 0; i < 4; ++i) {
      auto& p = s.players[team][i];
      p.penalty = (step + team + i) % 10;
      p.secs_till_unpenalised = (step + i) % 31;
      p.penalty_remaining_ms = 1000ull * p.secs_till_unpenalised + team * 100 + i;
    }
  }
  s.formation = {step % 4, (step + 2) % 4};
  s.revision = step;
  return s;
}

// A line with a valid checksum, for lines a writer of this version would never write.
std::string forged_line(std::string_view body) {
  char crc[9];
  std::snprintf(crc, sizeof(crc), "%08x", crc32(body));
  return std::string(body) + "\t" + crc + "\n";
}

class JournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() /
           ("fourlegs-journal-test-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
    fs::create_directories(dir_);
    path_ = dir_ / "game.journal";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A journal with states 1..count, one event after the first state.
  void write_states(uint32_t count) {
    auto journal = Journal::open(path_);
    for (uint32_t step = 1; step <= count; ++step) {
      journal.append_state(state_at(step), state_at(step).game_time_ms);
      if (step == 1) journal.append_event("goal", "ball wholly inside the blue goal", state_at(step).game_time_ms);
    }
  }

  fs::path dir_;
  fs::path path_;
};

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(""), 0u);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
}

TEST_F(JournalTest, RoundTripReplaysTheLastSnapshot) {
  write_states(3);
  const auto result = replay_journal(path_);
  ASSERT_TRUE(result.state.has_value());
  EXPECT_EQ(*result.state, state_at(3));
  EXPECT_EQ(result.records_read, 5u);  // header, 3 states, 1 event
  EXPECT_FALSE(result.damage.has_value());
  EXPECT_EQ(result.damaged_lines, 0u);
  EXPECT_EQ(result.last_sequence, 4u);
}

TEST_F(JournalTest, LinesHaveTheDocumentedFormat) {
  write_states(1);
  const auto lines = lines_of(read_file(path_));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(lines[0].starts_with("0\t0\tjournal\t{\"format\":\"fourlegs-game-controller-journal\",\"version\":2}\t"))
      << lines[0];
  const std::regex record(R"(^(\d+)\t(\d+)\t(state|event)\t(\{.*\})\t([0-9a-f]{8})$)");
  std::smatch match;
  ASSERT_TRUE(std::regex_match(lines[1], match, record)) << lines[1];
  EXPECT_EQ(match[1], "1");
  EXPECT_EQ(match[2], std::to_string(state_at(1).game_time_ms));
  EXPECT_EQ(match[3], "state");
  ASSERT_TRUE(std::regex_match(lines[2], match, record)) << lines[2];
  EXPECT_EQ(match[3], "event");
  EXPECT_NE(lines[2].find("\"kind\":\"goal\""), std::string::npos);
  for (const auto& line : lines) {
    const size_t tab = line.rfind('\t');
    EXPECT_EQ(line.substr(tab + 1), forged_line(line.substr(0, tab)).substr(tab + 1, 8));
  }
}

TEST_F(JournalTest, ReopeningContinuesTheSequence) {
  write_states(2);
  {
    auto journal = Journal::open(path_);
    EXPECT_FALSE(journal.moved_aside().has_value());
    ASSERT_TRUE(journal.replayed().state.has_value());
    EXPECT_EQ(*journal.replayed().state, state_at(2));
    EXPECT_EQ(journal.next_sequence(), 4u);
    journal.append_state(state_at(9), 9000);
  }
  const auto result = replay_journal(path_);
  EXPECT_EQ(*result.state, state_at(9));
  EXPECT_EQ(result.records_read, 5u);
  EXPECT_FALSE(result.damage.has_value());
  EXPECT_EQ(result.last_sequence, 4u);
}

TEST_F(JournalTest, EventsWithAwkwardTextStayOnOneLine) {
  {
    auto journal = Journal::open(path_);
    journal.append_event("note", "tab\there, newline\nthere, \"quotes\", invalid utf-8 \xff\xfe", 5);
    journal.append_state(state_at(4), 6);
  }
  EXPECT_EQ(lines_of(read_file(path_)).size(), 3u);
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value()) << *result.damage;
  EXPECT_EQ(*result.state, state_at(4));
}

TEST_F(JournalTest, ExtremeValuesRoundTrip) {
  JournalState s = state_at(3);
  s.game_time_ms = UINT64_MAX;
  s.revision = UINT64_MAX;
  s.secs_remaining = UINT32_MAX;
  s.players[1][3].penalty_remaining_ms = UINT64_MAX;
  Journal::open(path_).append_state(s, UINT64_MAX);
  EXPECT_EQ(*replay_journal(path_).state, s);
}

TEST_F(JournalTest, TruncationAtEveryByteOfTheLastLineReplaysThePreviousState) {
  write_states(3);
  const std::string full = read_file(path_);
  const size_t line_count = lines_of(full).size();  // header, state 1, event, states 2 and 3
  ASSERT_EQ(line_count, 5u);
  const size_t last_line_start = line_offset(full, line_count);
  const fs::path cut_path = dir_ / "cut.journal";
  for (size_t cut = last_line_start; cut < full.size(); ++cut) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    write_file(cut_path, std::string_view(full).substr(0, cut));
    const auto result = replay_journal(cut_path);
    ASSERT_TRUE(result.state.has_value());
    EXPECT_EQ(*result.state, state_at(2));
    EXPECT_EQ(result.records_read, line_count - 1);
    if (cut == last_line_start) {
      EXPECT_FALSE(result.damage.has_value());  // a clean end between two records
    } else {
      ASSERT_TRUE(result.damage.has_value());
      EXPECT_EQ(*result.damage, "line 5: incomplete last line");
      EXPECT_EQ(result.damaged_lines, 1u);
    }
  }
}

TEST_F(JournalTest, TruncationAnywhereNeverCrashes) {
  write_states(3);
  const std::string full = read_file(path_);
  const fs::path cut_path = dir_ / "cut.journal";
  for (size_t cut = 0; cut < full.size(); ++cut) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    write_file(cut_path, std::string_view(full).substr(0, cut));
    const auto result = replay_journal(cut_path);
    const bool at_line_end = cut == 0 || full[cut - 1] == '\n';
    EXPECT_EQ(result.damage.has_value(), !at_line_end);
  }
}

TEST_F(JournalTest, AFlippedByteInTheMiddleIsReportedAndLaterSnapshotsAreUsed) {
  write_states(5);  // lines: header, state 1, event, states 2..5
  std::string content = read_file(path_);
  const size_t line4 = line_offset(content, 4);  // state 2
  content[line4 + 40] ^= 0x01;
  write_file(path_, content);
  const auto result = replay_journal(path_);
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_EQ(*result.damage, "line 4: checksum mismatch");
  EXPECT_EQ(result.damaged_lines, 1u);
  EXPECT_EQ(result.records_read, 6u);
  ASSERT_TRUE(result.state.has_value());
  EXPECT_EQ(*result.state, state_at(5));
}

TEST_F(JournalTest, AFlippedByteInTheLastLineFallsBackToThePreviousState) {
  write_states(3);
  std::string content = read_file(path_);
  content[content.size() - 5] ^= 0x01;  // inside the checksum field
  write_file(path_, content);
  const auto result = replay_journal(path_);
  EXPECT_EQ(*result.state, state_at(2));
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_TRUE(result.damage->starts_with("line 5: ")) << *result.damage;
}

TEST_F(JournalTest, EveryDamagedLineIsCounted) {
  write_states(8);  // lines: header, state 1, event, states 2..8 = 10 lines
  std::string content = read_file(path_);
  for (const size_t line : {3u, 5u, 6u, 7u, 8u, 9u}) content[line_offset(content, line) + 2] = '#';
  write_file(path_, content);
  const auto result = replay_journal(path_);
  EXPECT_EQ(result.damaged_lines, 6u);
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_TRUE(result.damage->starts_with("line 3: checksum mismatch; line 5: checksum mismatch")) << *result.damage;
  EXPECT_TRUE(result.damage->ends_with("; and 1 more damaged lines")) << *result.damage;
  EXPECT_EQ(*result.state, state_at(8));
}

TEST_F(JournalTest, ARepeatedOrOutOfOrderRecordIsDamage) {
  write_states(3);
  std::string content = read_file(path_);
  const auto lines = lines_of(content);
  content += lines[1] + "\n";  // state 1 again, with a valid checksum but an old sequence number
  write_file(path_, content);
  const auto result = replay_journal(path_);
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_EQ(*result.damage, "line 6: sequence number 1 does not follow 4");
  EXPECT_EQ(*result.state, state_at(3));
}

TEST_F(JournalTest, ASnapshotThatDoesNotDecodeIsDamage) {
  write_states(1);
  std::string content = read_file(path_);
  content += forged_line("9\t100\tstate\t{\"phase\":7}");
  content += forged_line("10\t100\tstate\tnot json");
  content += forged_line("11\t100\tpenalty\t{}");
  write_file(path_, content);
  const auto result = replay_journal(path_);
  EXPECT_EQ(result.damaged_lines, 3u);
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_EQ(*result.damage,
            "line 4: invalid snapshot: phase 7 is not 0..4; line 5: payload is not JSON; "
            "line 6: unknown record type 'penalty'");
  EXPECT_EQ(*result.state, state_at(1));
}

// The script lines done in one step are one record with the state they left; replay hands every
// line back in order, and a reopened journal goes on after them.
TEST_F(JournalTest, ScriptLinesReplayInOrderWithTheirResults) {
  const std::vector<JournalScriptLine> first = {
      {"0badf00d", 1, {}}, {"0badf00d", 3, {ScriptResult{Verdict::Pass, 3, "PASS line 3 'x' after 0 s"}}}};
  const std::vector<JournalScriptLine> second = {
      {"0badf00d", 4, {ScriptResult{Verdict::Fail, 4, "FAIL line 4: \"q\"\ttab\nnewline"}}}};
  {
    auto journal = Journal::open(path_);
    journal.append_script_lines(state_at(1), first, 100);
    journal.append_state(state_at(2), 200);
  }
  {
    auto journal = Journal::open(path_);
    EXPECT_EQ(journal.replayed().script_lines, first);
    EXPECT_EQ(*journal.replayed().state, state_at(2));
    EXPECT_EQ(journal.next_sequence(), 3u);
    journal.append_script_lines(state_at(3), second, 300);
  }
  const std::string content = read_file(path_);
  const auto lines = lines_of(content);
  ASSERT_EQ(lines.size(), 4u) << content;
  EXPECT_EQ(lines[1].rfind("1\t100\tscript\t{\"lines\":[{\"line\":1,\"results\":[]},{\"line\":3,", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("\"script\":\"0badf00d\",\"state\":{"), std::string::npos) << lines[1];
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value()) << *result.damage;
  EXPECT_EQ(*result.state, state_at(3)) << "a script record's state is a snapshot like any other";
  ASSERT_EQ(result.script_lines.size(), 3u);
  EXPECT_EQ(result.script_lines[2], second[0]);
  EXPECT_EQ(result.records_read, 4u);
}

// A torn, truncated or flipped script record loses its lines and its state together: the line
// and the goal it scored are either both in the journal or both gone.
TEST_F(JournalTest, AScriptLineAndTheStateItLeftAreNeverSplit) {
  {
    auto journal = Journal::open(path_);
    journal.append_state(state_at(1), 100);
    journal.append_script_lines(state_at(2), {{"0badf00d", 5, {}}}, 200);
  }
  const std::string whole = read_file(path_);
  const size_t last = line_offset(whole, 3);
  for (size_t cut = last; cut < whole.size(); ++cut) {
    std::string damaged = whole;
    if (cut + 1 < whole.size()) {
      damaged[cut] = static_cast<char>(damaged[cut] ^ 0x20);  // a flipped byte
    } else {
      damaged.resize(cut);  // torn before its newline
    }
    write_file(path_, damaged);
    const auto result = replay_journal(path_);
    ASSERT_TRUE(result.damage.has_value()) << "byte " << cut;
    EXPECT_TRUE(result.script_lines.empty()) << "byte " << cut;
    EXPECT_EQ(*result.state, state_at(1)) << "byte " << cut;
  }
}

TEST_F(JournalTest, AScriptRecordThatDoesNotDecodeIsDamage) {
  write_states(1);
  const std::string state = "{\"drop_in_team\":0}";  // replaced below by a real snapshot's payload
  std::string good_state;
  {
    auto other = Journal::open(dir_ / "other.journal");
    other.append_state(state_at(2), 200);
  }
  {
    const auto line = lines_of(read_file(dir_ / "other.journal"))[1];
    const size_t start = line.find('{');
    good_state = line.substr(start, line.rfind('\t') - start);
  }
  std::string content = read_file(path_);
  auto record = [&](int sequence, const std::string& lines, const std::string& with_state) {
    return forged_line(std::to_string(sequence) + "\t100\tscript\t{\"lines\":" + lines +
                       ",\"script\":\"x\",\"state\":" + with_state + "}");
  };
  content += record(9, "[{\"line\":\"two\",\"results\":[]}]", good_state);
  content += record(10, "[{\"line\":2,\"results\":[5]}]", good_state);
  content += record(11, "[{\"line\":2,\"results\":[{\"verdict\":\"maybe\",\"line\":2,\"text\":\"t\"}]}]", good_state);
  content += record(12, "[]", good_state);
  content += record(13, "[{\"line\":2,\"results\":[]}]", state);
  content += record(14, "[{\"line\":2,\"results\":[]}]", good_state);
  write_file(path_, content);
  const auto result = replay_journal(path_);
  ASSERT_TRUE(result.damage.has_value());
  EXPECT_EQ(*result.damage,
            "line 4: invalid script record; line 5: invalid script record; line 6: invalid script record; line 7: "
            "invalid script record; line 8: invalid script record");
  ASSERT_EQ(result.script_lines.size(), 1u);
  EXPECT_EQ(result.script_lines[0], (JournalScriptLine{"x", 2, {}}));
  EXPECT_EQ(*result.state, state_at(2));
}

TEST_F(JournalTest, OnlyTheSnapshotReplayNeedsIsDecoded) {
  // Documented: a superseded snapshot with a good checksum is checked for framing only.
  write_states(1);
  std::string content = read_file(path_);
  content += forged_line("9\t100\tstate\t{\"phase\":7}");
  {
    auto other = Journal::open(dir_ / "other.journal");  // a good snapshot with sequence 10
    for (int i = 0; i < 10; ++i) other.append_state(state_at(2), 200);
  }
  content += lines_of(read_file(dir_ / "other.journal")).back() + "\n";
  write_file(path_, content);
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value()) << *result.damage;
  EXPECT_EQ(*result.state, state_at(2));
  EXPECT_EQ(result.last_sequence, 10u);
}

TEST_F(JournalTest, AnEmptyFileIsAJournalWithoutState) {
  write_file(path_, "");
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.state.has_value());
  EXPECT_EQ(result.records_read, 0u);
  EXPECT_FALSE(result.damage.has_value());
  {
    auto journal = Journal::open(path_);
    EXPECT_FALSE(journal.moved_aside().has_value());
    journal.append_state(state_at(1), 1);
  }
  EXPECT_EQ(*replay_journal(path_).state, state_at(1));
}

TEST_F(JournalTest, ANewJournalHoldsOnlyItsHeader) {
  { auto journal = Journal::open(path_); }
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.state.has_value());
  EXPECT_EQ(result.records_read, 1u);
  EXPECT_FALSE(result.damage.has_value());
}

TEST_F(JournalTest, ATornHeaderIsDamageNotAForeignFile) {
  { auto journal = Journal::open(path_); }
  const std::string header = read_file(path_);
  for (size_t cut = 1; cut < header.size(); ++cut) {
    write_file(path_, header.substr(0, cut));
    const auto result = replay_journal(path_);
    EXPECT_EQ(result.damage, "line 1: incomplete last line") << "cut at byte " << cut;
    EXPECT_FALSE(result.state.has_value());
  }
  auto journal = Journal::open(path_);
  EXPECT_TRUE(journal.moved_aside().has_value());
  journal.append_state(state_at(2), 2);
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value());
  EXPECT_EQ(*result.state, state_at(2));
}

TEST_F(JournalTest, AForeignFileIsAnErrorNamingThePathAndTheFix) {
  for (const std::string& foreign : {std::string("hello world\nsecond line\n"), std::string("{\"phase\": 3}"),
                                     std::string("\x7f"
                                                 "ELF\x02\x01\x01\0\0\0",
                                                 10)}) {
    write_file(path_, foreign);
    try {
      replay_journal(path_);
      ADD_FAILURE() << "a foreign file replayed";
    } catch (const JournalError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
      EXPECT_NE(message.find("not a game controller journal"), std::string::npos) << message;
      EXPECT_NE(message.find("move this file away"), std::string::npos) << message;
    }
    EXPECT_THROW(Journal::open(path_), JournalError);
    EXPECT_EQ(read_file(path_), foreign);  // left alone
    EXPECT_FALSE(fs::exists(path_.string() + ".damaged-1"));
  }
}

TEST_F(JournalTest, AJournalOfAnotherFormatVersionIsAnError) {
  // Version 1 journaled a script line apart from the state it left (two records, one write).
  write_file(path_, forged_line("0\t0\tjournal\t{\"format\":\"fourlegs-game-controller-journal\",\"version\":1}"));
  try {
    replay_journal(path_);
    ADD_FAILURE() << "a journal of version 1 replayed";
  } catch (const JournalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
    EXPECT_NE(message.find("another format"), std::string::npos) << message;
  }
}

TEST_F(JournalTest, AMissingFileIsAnErrorNamingThePath) {
  try {
    replay_journal(path_);
    ADD_FAILURE() << "a missing journal replayed";
  } catch (const JournalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  }
  EXPECT_THROW(replay_journal(dir_), JournalError);  // a directory
  EXPECT_THROW(Journal::open(dir_ / "no-such-dir" / "game.journal"), JournalError);
}

TEST_F(JournalTest, ReopeningMovesADamagedTailAsideAndAppendsCleanly) {
  write_states(3);
  const std::string intact = read_file(path_);
  const std::string damaged = intact + "6\t4017\tstate\t{\"phase\":3,\"first_h";
  write_file(path_, damaged);
  const fs::path aside = path_.string() + ".damaged-1";
  {
    auto journal = Journal::open(path_);
    ASSERT_TRUE(journal.moved_aside().has_value());
    EXPECT_EQ(*journal.moved_aside(), aside);
    EXPECT_EQ(journal.replayed().damage, "line 6: incomplete last line");
    EXPECT_EQ(*journal.replayed().state, state_at(3));
    journal.append_state(state_at(4), state_at(4).game_time_ms);
  }
  EXPECT_EQ(read_file(aside), damaged);  // the damaged journal is kept, byte for byte
  const std::string repaired = read_file(path_);
  EXPECT_TRUE(repaired.starts_with(intact));
  const auto lines = lines_of(repaired);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_NE(lines[5].find("journal_damage"), std::string::npos) << lines[5];
  EXPECT_NE(lines[5].find("line 6: incomplete last line"), std::string::npos) << lines[5];
  EXPECT_NE(lines[5].find(aside.string()), std::string::npos) << lines[5];
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value()) << *result.damage;
  EXPECT_EQ(*result.state, state_at(4));
  EXPECT_EQ(result.records_read, 7u);
  EXPECT_FALSE(fs::exists(path_.string() + ".repairing"));

  // A second damage goes to the next free name.
  write_file(path_, repaired + "garbage");
  {
    auto journal = Journal::open(path_);
    ASSERT_TRUE(journal.moved_aside().has_value());
    EXPECT_EQ(*journal.moved_aside(), path_.string() + ".damaged-2");
  }
  EXPECT_EQ(read_file(aside), damaged);
  EXPECT_FALSE(replay_journal(path_).damage.has_value());
}

TEST_F(JournalTest, ReopeningAfterEveryTornLastLineAppendsCleanly) {
  write_states(2);
  const std::string full = read_file(path_);
  const size_t last_line_start = line_offset(full, lines_of(full).size());
  for (size_t cut = last_line_start + 1; cut < full.size(); cut += 7) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    const fs::path cut_path = dir_ / ("cut-" + std::to_string(cut) + ".journal");
    write_file(cut_path, std::string_view(full).substr(0, cut));
    {
      auto journal = Journal::open(cut_path);
      EXPECT_TRUE(journal.moved_aside().has_value());
      journal.append_state(state_at(7), 7);
    }
    const auto result = replay_journal(cut_path);
    EXPECT_FALSE(result.damage.has_value());
    EXPECT_EQ(*result.state, state_at(7));
  }
}

TEST_F(JournalTest, ReopeningAfterDamageInTheMiddleKeepsTheLaterRecords) {
  write_states(5);
  std::string content = read_file(path_);
  content[line_offset(content, 4) + 30] ^= 0x04;
  write_file(path_, content);
  {
    auto journal = Journal::open(path_);
    ASSERT_TRUE(journal.moved_aside().has_value());
    EXPECT_EQ(*journal.replayed().state, state_at(5));
    journal.append_state(state_at(6), 6);
  }
  EXPECT_EQ(read_file(path_.string() + ".damaged-1"), content);
  const auto result = replay_journal(path_);
  EXPECT_FALSE(result.damage.has_value());
  EXPECT_EQ(*result.state, state_at(6));
  EXPECT_EQ(result.records_read, 8u);  // header, 4 good lines of 5 + event, damage event, state 6
}

TEST_F(JournalTest, OneWriterAtATime) {
  auto journal = Journal::open(path_);
  try {
    Journal::open(path_);
    ADD_FAILURE() << "a second writer opened the journal";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  journal.append_state(state_at(1), 1);
  EXPECT_EQ(*replay_journal(path_).state, state_at(1));  // reading needs no lock
}

TEST_F(JournalTest, SyncEveryRecordWritesTheSameJournal) {
  {
    auto journal = Journal::open(path_, JournalOptions{.sync_every_record = true});
    for (uint32_t step = 1; step <= 5; ++step) journal.append_state(state_at(step), step);
  }
  const auto result = replay_journal(path_);
  EXPECT_EQ(*result.state, state_at(5));
  EXPECT_FALSE(result.damage.has_value());
}

TEST_F(JournalTest, AMovedJournalKeepsWriting) {
  auto first = Journal::open(path_);
  first.append_state(state_at(1), 1);
  Journal second = std::move(first);
  second.append_state(state_at(2), 2);
  EXPECT_EQ(*replay_journal(path_).state, state_at(2));
}

TEST_F(JournalTest, ALongMatchReplaysQuickly) {
  constexpr uint32_t kRecords = 100'000;
  {
    auto journal = Journal::open(path_);
    for (uint32_t step = 1; step <= kRecords; ++step) journal.append_state(state_at(step), step);
  }
  const auto file_bytes = fs::file_size(path_);
  const auto start = std::chrono::steady_clock::now();
  const auto result = replay_journal(path_);
  const auto elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.records_read, kRecords + 1);
  EXPECT_FALSE(result.damage.has_value());
  EXPECT_EQ(*result.state, state_at(kRecords));
  std::cout << "[ replay ] " << kRecords << " records, " << file_bytes << " bytes, replayed in " << elapsed_ms
            << " ms\n";
  RecordProperty("replay_ms", std::to_string(elapsed_ms));
}

}  // namespace
}  // namespace fourlegs::game_controller
