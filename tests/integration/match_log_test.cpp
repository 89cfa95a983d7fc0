// The match log (docs/match-log.md): a short match recorded by the launcher's recorder, read by
// fourlegs' own reader and by an independent one (@mcap/core and Foxglove's omgidl decoder, run
// by node), which must agree message for message; and a damaged copy, reported with its offset.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"
#include "support/terminal.hpp"

#include <fourlegs/comms/topics.hpp>
#include <fourlegs/record/cdr.hpp>
#include <fourlegs/record/mcap_reader.hpp>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;
using fourlegs::testing::exit_code;
using fourlegs::testing::kBin;
using fourlegs::testing::read_text;
using fourlegs::testing::run_on_terminal;
using fourlegs::testing::spawn;
using fourlegs::testing::TempDir;
using fourlegs::testing::write_file;

// Where the last top-level record with `opcode` begins, walking the file's records from its header.
size_t last_record_of(std::string_view data, fourlegs::record::Opcode opcode) {
  size_t found = 0;
  for (size_t at = fourlegs::record::kMagic.size(); at + 9 <= data.size();) {
    if (static_cast<uint8_t>(data[at]) == static_cast<uint8_t>(opcode)) found = at;
    if (static_cast<uint8_t>(data[at]) == static_cast<uint8_t>(fourlegs::record::Opcode::Footer)) break;
    uint64_t length = 0;
    for (size_t i = 0; i < 8; ++i) length |= static_cast<uint64_t>(static_cast<uint8_t>(data[at + 1 + i])) << (8 * i);
    at += 9 + length;
  }
  return found;
}

// The independent reader needs its npm packages, which deploy/setup.sh installs.
void require_node_packages() {
  ASSERT_TRUE(fs::exists(fs::path(FOURLEGS_JS_DIR) / "node_modules" / "@mcap" / "core"))
      << "the npm packages of " << FOURLEGS_JS_DIR << " are missing: run deploy/setup.sh (npm ci there)";
}

TEST(MatchLog, EveryTopicIsRecordedAndAnIndependentReaderAgrees) {
  require_node_packages();
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "teams: {blue: {robots: 2}, red: {robots: 2}}\n"
                                 "game: {half_duration_s: 40, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}\n");
  const fs::path run = temp.path() / "run";
  // On a terminal, so the progress line is drawn too (once a second: the match lasts a few).
  const auto [code, output] = run_on_terminal(
      {(kBin / "fourlegs").string(), "match", config.string(), "--run-dir", run.string(), "--no-video"}, 90s);
  ASSERT_EQ(code, 0) << output;
  EXPECT_NE(output.find("\033[Kgame 0:"), std::string::npos) << "the progress line, drawn over itself: " << output;
  EXPECT_NE(output.find("x real time"), std::string::npos) << output;
  EXPECT_NE(output.find("blue 0 - 0 red"), std::string::npos) << output;
  const json results = fourlegs::testing::read_json(run / "results.json");
  const json& recording = results["recording"];
  ASSERT_EQ(recording["path"], (run / "match.mcap").string()) << recording.dump();
  EXPECT_EQ(recording["dropped"], 0);
  EXPECT_EQ(recording["file_bytes"].get<uint64_t>(), fs::file_size(run / "match.mcap"));
  // The summary pictures, drawn from the log once the match is over.
  ASSERT_EQ(results["summary"]["path"], (run / "summary.png").string()) << results["summary"].dump();
  const cv::Mat summary_picture = cv::imread((run / "summary.png").string());
  ASSERT_FALSE(summary_picture.empty());
  EXPECT_EQ(summary_picture.cols, 1200);

  // fourlegs' reader: the file is whole, holds what the recorder says it wrote, and decodes.
  std::vector<uint32_t> world_frames;
  std::set<int> team_senders;
  int last_phase = -1;
  const auto contents = fourlegs::record::read_mcap(run / "match.mcap", [&](const fourlegs::record::Channel& channel,
                                                                            const fourlegs::record::Message& message) {
    if (channel.topic == "sim/world")
      world_frames.push_back(fourlegs::record::decode_cdr<fourlegs::WorldState>(message.data).value().header().frame());
    if (channel.topic == "team/message") {
      const auto team = fourlegs::record::decode_cdr<fourlegs::TeamMessage>(message.data).value();
      team_senders.insert(team.team() * 4 + team.player());
    }
    if (channel.topic == "gc/state")
      last_phase = static_cast<int>(fourlegs::record::decode_cdr<fourlegs::GameState>(message.data).value().state());
    return true;
  });
  ASSERT_TRUE(contents.intact()) << contents.problems.front().to_string();
  json counts = json::object();
  for (const auto& [id, channel] : contents.channels)
    counts[channel.topic] = contents.message_counts.count(id) ? contents.message_counts.at(id) : 0;
  EXPECT_EQ(counts, recording["messages"]);
  // The recorder watches best-effort (it must never load the match): frames come in order, and
  // over loopback hardly one goes missing, each counted in `lost`.
  const int sim_frames = results["processes"]["world_sim"]["status"]["frame"].get<int>();
  ASSERT_GT(world_frames.size(), 0u);
  EXPECT_GE(static_cast<int>(world_frames.size()), sim_frames * 9 / 10) << "frames " << sim_frames;
  size_t gaps = 0;
  for (size_t i = 1; i < world_frames.size(); ++i) {
    ASSERT_GT(world_frames[i], world_frames[i - 1]) << i;
    gaps += world_frames[i] - world_frames[i - 1] - 1;
  }
  EXPECT_LE(gaps, world_frames.size() / 20) << recording.dump();
  EXPECT_EQ(recording["lost"]["sim/world"].get<size_t>(), gaps) << "every missing frame is counted";
  EXPECT_EQ(team_senders, (std::set<int>{1, 2, 5, 6})) << "every robot's team messages";
  EXPECT_EQ(last_phase, static_cast<int>(fourlegs::STATE_FINISHED));
  EXPECT_GT(counts["robot/command"].get<int>(), sim_frames) << "four robots answer every frame";
  EXPECT_GT(counts["gc/event"].get<int>(), 0);
  ASSERT_EQ(contents.metadata.size(), 1u);
  EXPECT_EQ(contents.metadata[0].values.at("match_id"), results["match_id"]);

  // `fourlegs replay --info --json` reports the same.
  auto info = spawn({(kBin / "fourlegs").string(), "replay", (run / "match.mcap").string(), "--info", "--json"},
                    temp.path() / "info.json");
  ASSERT_EQ(exit_code(info.wait(30s)), 0) << read_text(temp.path() / "info.json");
  const json summary = json::parse(read_text(temp.path() / "info.json"), nullptr, false);
  ASSERT_TRUE(summary.is_object()) << read_text(temp.path() / "info.json");
  EXPECT_EQ(summary["topics"], counts);
  EXPECT_TRUE(summary["intact"].get<bool>());

  // The independent reader: CRCs, summary, indexes, and one decoded message of every channel.
  const auto expected = write_file(temp.path(), "expected.json", counts.dump());
  auto node = spawn({FOURLEGS_NODE, (fs::path(FOURLEGS_JS_DIR) / "mcap_check.mjs").string(),
                     (run / "match.mcap").string(), expected.string()},
                    temp.path() / "node.txt");
  ASSERT_EQ(exit_code(node.wait(60s)), 0) << read_text(temp.path() / "node.txt");
  const std::string node_output = read_text(temp.path() / "node.txt");
  const json checked = json::parse(node_output.substr(node_output.find('{')), nullptr, false);
  ASSERT_TRUE(checked.is_object()) << node_output;
  EXPECT_EQ(checked["topics"], counts);
  EXPECT_EQ(checked["decoded"].size(),
            counts.size() - (counts.value("sim/control", 0) == 0) - (counts.value("net/faults", 0) == 0));

  // A copy cut in the middle of its last chunk: reported with the byte offset and the record,
  // and every message before that chunk is still read.
  const std::string bytes = read_text(run / "match.mcap");
  const size_t last_chunk = last_record_of(bytes, fourlegs::record::Opcode::Chunk);
  ASSERT_GT(last_chunk, 0u);
  ASSERT_GE(contents.chunks, 2u) << "5 s of game time to a chunk";
  const auto cut = write_file(temp.path(), "cut.mcap", bytes.substr(0, last_chunk + 100));
  auto damaged =
      spawn({(kBin / "fourlegs").string(), "replay", cut.string(), "--info", "--json"}, temp.path() / "cut.txt");
  EXPECT_EQ(exit_code(damaged.wait(30s)), 1);
  const std::string cut_output = read_text(temp.path() / "cut.txt");
  EXPECT_NE(cut_output.find("byte " + std::to_string(last_chunk) + " (chunk)"), std::string::npos) << cut_output;
  EXPECT_NE(cut_output.find("truncated"), std::string::npos) << cut_output;
  const json cut_summary = json::parse(cut_output.substr(0, cut_output.find('\n')), nullptr, false);
  ASSERT_TRUE(cut_summary.is_object()) << cut_output;
  EXPECT_GT(cut_summary["messages"].get<uint64_t>(), 0u);
  EXPECT_LT(cut_summary["messages"].get<uint64_t>(), contents.messages);

  // The video again, from the log: one frame per 0.1 s of game time, as the launcher's.
  auto video = spawn({(kBin / "fourlegs").string(), "replay", (run / "match.mcap").string(), "--video",
                      (temp.path() / "again.avi").string()},
                     temp.path() / "video.txt");
  ASSERT_EQ(exit_code(video.wait(60s)), 0) << read_text(temp.path() / "video.txt");
  cv::VideoCapture capture((temp.path() / "again.avi").string());
  ASSERT_TRUE(capture.isOpened());
  const double game_s = static_cast<double>(contents.message_end_time_ns) / 1e9;
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FRAME_COUNT), game_s * 10, 3) << read_text(temp.path() / "video.txt");
  cv::Mat picture;
  ASSERT_TRUE(capture.read(picture));
  EXPECT_EQ(picture.size(), cv::Size(448, 704));
  // A damaged log still gives its video, and says it is damaged.
  auto damaged_video =
      spawn({(kBin / "fourlegs").string(), "replay", cut.string(), "--video", (temp.path() / "cut.avi").string()},
            temp.path() / "cut_video.txt");
  EXPECT_EQ(exit_code(damaged_video.wait(60s)), 1);
  EXPECT_TRUE(cv::VideoCapture((temp.path() / "cut.avi").string()).isOpened());
}

// `fourlegs replay LOG --monitor`: the match plays into the monitor's stream, and the replay's
// controls (pause, seek, speed; and their errors) act on it.
TEST(MatchLog, AReplayPlaysIntoTheMonitorWithPauseSeekAndSpeed) {
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "teams: {blue: {robots: 1}, red: {robots: 1}}\n"
                                 "game: {half_duration_s: 20, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}\n");
  const fs::path run = temp.path() / "run";
  const auto match = fourlegs::testing::play_match(kBin, config, run, {"--no-video"}, 90s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  auto player =
      spawn({(kBin / "fourlegs").string(), "replay", (run / "match.mcap").string(), "--monitor", "0", "--speed", "2"},
            temp.path() / "replay.txt");
  int port = 0;
  for (int i = 0; i < 200 && port == 0; ++i) {
    const std::string text = read_text(temp.path() / "replay.txt");
    if (const auto at = text.find("http://127.0.0.1:"); at != std::string::npos) port = std::stoi(text.substr(at + 17));
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GT(port, 0) << read_text(temp.path() / "replay.txt");
  httplib::Client client("127.0.0.1", port);
  // The newest frame of the stream.
  auto newest_frame = [&] {
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + 400ms;
    client.set_read_timeout(1s);
    client.Get("/events", [&](const char* data, size_t size) {
      text.append(data, size);
      return std::chrono::steady_clock::now() < deadline;
    });
    const auto at = text.rfind("data: {\"ball\"");
    if (at == std::string::npos) return json();
    return json::parse(text.substr(at + 6, text.find("\n", at) - at - 6), nullptr, false);
  };
  const json first = newest_frame();
  ASSERT_TRUE(first.is_object());
  EXPECT_TRUE(first["replay"]["playing"].get<bool>());
  EXPECT_DOUBLE_EQ(first["replay"]["speed"].get<double>(), 2.0);
  EXPECT_GT(first["replay"]["end_s"].get<double>(), 20.0);
  auto control = [&](const std::string& body) { return client.Post("/control", body, "application/json"); };
  ASSERT_EQ(control(R"({"action":"pause"})")->status, 200);
  ASSERT_EQ(control(R"({"action":"seek","value":12.5})")->status, 200);
  const json paused = newest_frame();
  EXPECT_FALSE(paused["replay"]["playing"].get<bool>());
  EXPECT_DOUBLE_EQ(paused["replay"]["position_s"].get<double>(), 12.5);
  EXPECT_FALSE(paused["robots"].empty()) << "the state at 12.5 s: everything before it";
  EXPECT_EQ(paused["game"]["state"], "PLAYING");
  const json still = newest_frame();
  EXPECT_DOUBLE_EQ(still["replay"]["position_s"].get<double>(), 12.5) << "paused";
  ASSERT_EQ(control(R"({"action":"speed","value":8})")->status, 200);
  ASSERT_EQ(control(R"({"action":"play"})")->status, 200);
  std::this_thread::sleep_for(500ms);
  const json later = newest_frame();
  EXPECT_GT(later["replay"]["position_s"].get<double>(), 12.5 + 2.0) << "8x for half a second and more";
  for (const std::string bad : {R"({"action":"speed","value":0})", R"({"action":"seek","value":99999})",
                                R"({"action":"rewind"})", "not json"}) {
    const auto answer = control(bad);
    ASSERT_TRUE(answer);
    EXPECT_EQ(answer->status, 400) << bad;
    EXPECT_NE(answer->body.find("error"), std::string::npos);
  }
  ::kill(player.pid, SIGINT);
  EXPECT_EQ(exit_code(player.wait(10s)), 0) << read_text(temp.path() / "replay.txt");
}

}  // namespace
