// A restarted controller resumes exactly from its journal (journal.hpp, script_runner.hpp): for
// every kind of damage a killed controller's journal can suffer, no script line runs twice, no
// goal is counted twice, a lost outcome is a FAIL, and a journal with no game in it is an error
// when the controller was restarted (--resume), never a new game.

#include <fourlegs/game_controller/controller.hpp>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace fourlegs::game_controller {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Each line is done in a step of its own (one second apart), so each has a record of its own.
constexpr const char* kScript =
    "play\n"
    "after 1s goal blue\n"
    "after 1s expect \"one\" score is 1-0 within 1s\n"
    "after 1s goal red\n"
    "after 1s expect \"even\" score is 1-1 within 1s\n";

ControllerOptions options_for(const std::string& journal, bool resume) {
  ControllerOptions options;
  options.rules.auto_advance = false;
  options.rules.ready_limit_s = 0;
  options.seed = 7;
  options.journal_path = journal;
  options.resume = resume;
  auto parsed = script::parse_script(kScript, "resume.gcs");
  options.script = LoadedScript{std::get<script::Script>(std::move(parsed)), "0badf00d"};
  return options;
}

ControllerInput frame(uint64_t sim_ms) {
  ControllerInput input;
  WorldView world;
  world.sim_time_ms = sim_ms;
  input.world = world;
  input.now = Clock::time_point{} + std::chrono::hours(1) + std::chrono::milliseconds(sim_ms);
  return input;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return std::move(content).str();
}

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
}

// Where the record of script line `line` starts and ends (newline included) in the journal.
std::pair<size_t, size_t> record_of_line(const std::string& content, int line) {
  const std::string key = "{\"line\":" + std::to_string(line) + ",";
  const size_t at = content.find(key);
  EXPECT_NE(at, std::string::npos) << "no record of line " << line;
  const size_t start = content.rfind('\n', at) + 1;
  return {start, content.find('\n', at) + 1};
}

class JournalResume : public ::testing::Test {
 protected:
  std::string journal() const { return (dir_.path() / "game.journal").string(); }

  // A controller runs lines 1-4 (blue scores, the expect passes, red scores) and is killed: no
  // finish(), the journal is what it wrote.
  void play_until_killed() {
    Controller first(options_for(journal(), /*resume=*/false));
    for (uint64_t t = 0; t <= 3000; t += 1000) first.step(frame(t));
    ASSERT_EQ(first.status().score, (std::array<uint16_t, 2>{1, 1}));
  }

  // The restart: runs until the script ends; counts the goals this controller decides.
  struct Restarted {
    std::array<int, 2> goals_after_restart = {0, 0};
    std::array<uint16_t, 2> score = {0, 0};
    nlohmann::json status;
  };
  Restarted restart() {
    Restarted out;
    Controller restarted(options_for(journal(), /*resume=*/true));
    for (uint64_t t = 10000; t <= 20000; t += 500) {
      for (const auto& event : restarted.step(frame(t)).events) {
        if (event.kind == EventKind::Goal && event.team) ++out.goals_after_restart[static_cast<size_t>(*event.team)];
      }
    }
    out.score = restarted.status().score;
    out.status = restarted.status_json();
    return out;
  }

  // The restart must refuse the journal with a message naming it and saying why.
  void expect_refused(const std::string& why, const std::string& said = "--resume") {
    try {
      Controller restarted(options_for(journal(), /*resume=*/true));
      ADD_FAILURE() << "a restarted controller started a new game on a journal that " << why;
    } catch (const JournalError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(journal()), std::string::npos) << message;
      EXPECT_NE(message.find(said), std::string::npos) << message;
    }
  }

  testing::TempDir dir_{"fourlegs-resume"};
};

std::vector<std::string> texts_of(const nlohmann::json& results) {
  std::vector<std::string> texts;
  for (const auto& result : results) texts.push_back(result["text"].get<std::string>());
  return texts;
}

TEST_F(JournalResume, AnIntactJournalGoesOnAfterTheLastLine) {
  play_until_killed();
  const auto restarted = restart();
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
  EXPECT_EQ(texts_of(restarted.status["script"]["results"]),
            (std::vector<std::string>{"PASS line 3 'one' after 0 s", "PASS line 5 'even' after 0 s"}));
  EXPECT_EQ(restarted.status["script"]["lines_lost_in_journal_damage"].size(), 0u);
}

TEST_F(JournalResume, ATornLastLineLosesOnlyThatRecord) {
  play_until_killed();
  std::string content = read_file(journal());
  content.resize(content.size() - 7);  // the last record without its checksum's tail and newline
  write_file(journal(), content);
  const auto restarted = restart();
  EXPECT_NE(restarted.status["journal_damage"].get<std::string>().find("incomplete last line"), std::string::npos);
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
  EXPECT_EQ(restarted.goals_after_restart[0], 0) << "blue's goal is not scored twice";
}

// The record of line 4 (red's goal and the state with it) and all after it are cut off: line 4
// never happened as far as the game knows, so it runs once more, and red scores once in all.
TEST_F(JournalResume, ATruncatedJournalRunsAgainOnlyWhatItLost) {
  play_until_killed();
  std::string content = read_file(journal());
  const auto [start, end] = record_of_line(content, 4);
  content.resize(start + (end - start) / 2);
  write_file(journal(), content);
  const auto restarted = restart();
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
  EXPECT_EQ(texts_of(restarted.status["script"]["results"]),
            (std::vector<std::string>{"PASS line 3 'one' after 0 s", "PASS line 5 'even' after 0 s"}));
}

// The bug this replaces: a flipped byte in the record of line 2 (blue's goal) made the restart
// run line 2 again, and the game ended 2-1. Later records are intact, so the restart goes on
// after line 4; line 2 is reported lost, and nothing is scored again.
TEST_F(JournalResume, AFlippedByteInTheMiddleNeverRunsALineTwice) {
  play_until_killed();
  std::string content = read_file(journal());
  const auto [start, end] = record_of_line(content, 2);
  content[start + (end - start) / 2] ^= 0x01;
  write_file(journal(), content);
  const auto restarted = restart();
  EXPECT_NE(restarted.status["journal_damage"].get<std::string>().find("checksum mismatch"), std::string::npos);
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
  EXPECT_EQ(restarted.status["script"]["lines_lost_in_journal_damage"], nlohmann::json::array({2}));
  EXPECT_EQ(restarted.status["script"]["failed"], false) << "a lost goal line judged nothing";
}

// A lost expect cannot be said to have passed: it is a FAIL naming the line, and is not run
// again (its condition would be judged on a later game).
TEST_F(JournalResume, ALostOutcomeIsAFailNotAPass) {
  play_until_killed();
  std::string content = read_file(journal());
  const auto [start, end] = record_of_line(content, 3);
  content[start + (end - start) / 2] ^= 0x01;
  write_file(journal(), content);
  const auto restarted = restart();
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 0}));
  const auto texts = texts_of(restarted.status["script"]["results"]);
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(texts[0].rfind("FAIL line 3: its outcome was lost with a damaged journal record", 0), 0u) << texts[0];
  EXPECT_EQ(texts[1], "PASS line 5 'even' after 0 s");
  EXPECT_EQ(restarted.status["script"]["failed"], true);
}

// The whole journal appended to itself: the second copy's records do not follow the first's
// sequence numbers, so they are damage, and the game is the first copy's.
TEST_F(JournalResume, ADoubledJournalIsDamageAndTheGameGoesOn) {
  play_until_killed();
  const std::string content = read_file(journal());
  write_file(journal(), content + content);
  const auto restarted = restart();
  const auto damage = restarted.status["journal_damage"].get<std::string>();
  EXPECT_NE(damage.find(": sequence number 0 does not follow"), std::string::npos) << damage;
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
}

TEST_F(JournalResume, GarbageAfterTheRecordsIsDamageAndTheGameGoesOn) {
  play_until_killed();
  write_file(journal(), read_file(journal()) + std::string("\x13\x37 garbage\t\tno record\n\xff\xfe", 25));
  const auto restarted = restart();
  EXPECT_EQ(restarted.status["journal_damage"].get<std::string>().substr(0, 5), "line ");
  EXPECT_EQ(restarted.goals_after_restart, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(restarted.score, (std::array<uint16_t, 2>{1, 1}));
}

TEST_F(JournalResume, AnEmptyJournalIsAnErrorNotANewGame) {
  play_until_killed();
  write_file(journal(), "");
  expect_refused("is empty");
}

TEST_F(JournalResume, AHeaderOnlyJournalIsAnErrorNotANewGame) {
  play_until_killed();
  const std::string content = read_file(journal());
  write_file(journal(), content.substr(0, content.find('\n') + 1));
  expect_refused("holds only its header");
}

TEST_F(JournalResume, AJournalOfOnlyDamagedRecordsIsAnErrorNotANewGame) {
  play_until_killed();
  std::string content = read_file(journal());
  for (size_t i = content.find('\n') + 1; i < content.size(); ++i) {
    if (content[i] == '{') content[i] = '[';  // every record after the header
  }
  write_file(journal(), content);
  expect_refused("holds only damaged records");
}

TEST_F(JournalResume, ADeletedJournalIsAnErrorNotANewGame) {
  play_until_killed();
  fs::remove(journal());
  expect_refused("was deleted");
  EXPECT_FALSE(fs::exists(journal())) << "the refusal creates no journal";
}

TEST_F(JournalResume, AJournalOfGarbageIsAnError) {
  play_until_killed();
  write_file(journal(), std::string("\x7f"
                                    "ELF garbage\n\x01\x02",
                                    15));
  expect_refused("is garbage", "is not a game controller journal");
}

TEST_F(JournalResume, AJournalThatIsADirectoryIsAnError) {
  fs::create_directories(journal());
  EXPECT_THROW(Controller(options_for(journal(), /*resume=*/false)), JournalError);
  EXPECT_THROW(Controller(options_for(journal(), /*resume=*/true)), JournalError);
}

// A new game writes its first state at once, so a controller killed before anything happened
// still leaves a journal a restart can go on with.
TEST_F(JournalResume, ANewGameJournalsItsFirstStateAtOnce) {
  { Controller first(options_for(journal(), /*resume=*/false)); }
  Controller restarted(options_for(journal(), /*resume=*/true));
  EXPECT_EQ(restarted.status().phase, Phase::Initial);
  EXPECT_EQ(restarted.status_json()["resumed_from_journal"], true);
}

}  // namespace
}  // namespace fourlegs::game_controller
