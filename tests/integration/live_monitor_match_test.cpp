// The live monitor of a running match in a real browser: `fourlegs match --monitor 0` in real
// time, Debian's headless Chromium driven by playwright-core (tests/js/monitor_check.mjs)
// checks the page, a robot's mark moving, a console goal changing the score on the page and a
// bad line's error shown there, and keeps a screenshot (the build's tests/integration/live_monitor.png); meanwhile a
// client that opens the stream and never reads costs frames, counted in results.json, and nothing else.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;
using fourlegs::testing::exit_code;
using fourlegs::testing::kBin;
using fourlegs::testing::read_json;
using fourlegs::testing::read_text;
using fourlegs::testing::spawn;
using fourlegs::testing::TempDir;
using fourlegs::testing::write_file;

// The port of the monitor's URL once the launcher has printed it, or 0.
int wait_for_monitor_port(const fs::path& output, std::chrono::seconds timeout) {
  const std::regex url(R"(monitor: http://127\.0\.0\.1:(\d+)/)");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    std::smatch found;
    const std::string text = read_text(output);
    if (std::regex_search(text, found, url)) return std::stoi(found[1]);
    std::this_thread::sleep_for(50ms);
  }
  return 0;
}

// Opens the event stream and never reads: a stalled browser tab.
int stalled_client(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) return -1;
  const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  if (::write(fd, request.data(), request.size()) < 0) return -1;
  return fd;
}

TEST(LiveMonitor, APageInChromiumFollowsTheMatchAndItsConsoleActs) {
  ASSERT_TRUE(fs::exists(fs::path(FOURLEGS_JS_DIR) / "node_modules" / "playwright-core"))
      << "the npm packages of " << FOURLEGS_JS_DIR << " are missing: run deploy/setup.sh (npm ci there)";
  ASSERT_TRUE(fs::exists(FOURLEGS_CHROMIUM)) << FOURLEGS_CHROMIUM << " is missing: run deploy/setup.sh";
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "match: {clock: realtime}\n"
                                 "teams: {blue: {robots: 2}, red: {robots: 2}}\n"
                                 "game: {half_duration_s: 120, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}\n");
  const fs::path run = temp.path() / "run";
  auto launcher = spawn({(kBin / "fourlegs").string(), "match", config.string(), "--run-dir", run.string(), "--monitor",
                         "0", "--no-video"},
                        temp.path() / "launcher.txt");
  const int port = wait_for_monitor_port(temp.path() / "launcher.txt", 30s);
  ASSERT_GT(port, 0) << read_text(temp.path() / "launcher.txt");
  const int stalled = stalled_client(port);
  ASSERT_GE(stalled, 0);

  const fs::path screenshot = run / "monitor.png";
  auto browser = spawn({FOURLEGS_NODE, (fs::path(FOURLEGS_JS_DIR) / "monitor_check.mjs").string(),
                        "http://127.0.0.1:" + std::to_string(port) + "/", screenshot.string(), FOURLEGS_CHROMIUM},
                       temp.path() / "browser.txt");
  const int browser_exit = exit_code(browser.wait(120s));
  ::kill(launcher.pid, SIGINT);
  const int launcher_exit = exit_code(launcher.wait(60s));
  ::close(stalled);
  ASSERT_EQ(browser_exit, 0) << read_text(temp.path() / "browser.txt");
  EXPECT_EQ(launcher_exit, 130) << read_text(temp.path() / "launcher.txt");

  const std::string browser_output = read_text(temp.path() / "browser.txt");
  const json checked = json::parse(browser_output.substr(0, browser_output.find('\n')), nullptr, false);
  ASSERT_TRUE(checked.is_object()) << browser_output;
  EXPECT_EQ(checked["loads"]["mode"], "live");
  EXPECT_NE(checked["a bad console line shows its error"].get<std::string>().find("gaol"), std::string::npos);
  const cv::Mat picture = cv::imread(screenshot.string());
  ASSERT_FALSE(picture.empty()) << "the screenshot is in the run folder";
  EXPECT_EQ(picture.cols, 1280);
  // The run folder goes with the test's temp folder; the screenshot is kept beside the test
  // program, for whoever wants to see what the browser saw.
  std::error_code kept;
  fs::copy_file(screenshot, fs::path(FOURLEGS_TEST_OUTPUT_DIR) / "live_monitor.png",
                fs::copy_options::overwrite_existing, kept);
  EXPECT_FALSE(kept) << kept.message();

  const json results = read_json(run / "results.json");
  ASSERT_TRUE(results.is_object());
  const json& monitor = results["monitor"];
  ASSERT_TRUE(monitor.is_object()) << results.dump();
  EXPECT_GE(monitor["streams_opened"].get<int>(), 2) << "the browser's and the stalled client's";
  EXPECT_GT(monitor["frames_sent"].get<int>(), 20);
  EXPECT_GT(monitor["frames_dropped"].get<int>(), 0) << "the stalled client's frames are dropped and counted";
  EXPECT_EQ(monitor["console_lines"], 2);
  EXPECT_EQ(monitor["console_refused"], 1) << "'gaol blue'";
  EXPECT_GE(results["final_state"]["score"]["blue"].get<int>(), 1) << "the page's goal";
  EXPECT_GE(results["controller"]["console"]["commands"].get<int>(), 1) << results["controller"].dump();
}

}  // namespace
