// The live monitor's model and server, and the summary pictures, without a match: frames built from hand-made samples
// (beliefs turned into the world frame, localisation error, penalties, console answers), the
// page and the event stream over real HTTP on 127.0.0.1, the console's checks, and a page that
// stops reading, which costs frames (counted) and never the publisher.
#include <fourlegs/monitor/live_server.hpp>
#include <fourlegs/monitor/live_state.hpp>
#include <fourlegs/monitor/summary.hpp>
#include <fourlegs/monitor/top_down.hpp>

#include <httplib.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace fourlegs::monitor {
namespace {

using namespace std::chrono_literals;

WorldState world_with_robots() {
  WorldState world;
  world.header().frame(90);
  world.sim_time_ms(3000);
  world.ball().x_cm(100);
  world.ball().y_cm(200);
  for (uint8_t slot = 0; slot < 8; ++slot) {
    auto& robot = world.robots()[slot];
    robot.team(slot / 4);
    robot.player(static_cast<uint8_t>(slot % 4 + 1));
    robot.active(slot == 1 || slot == 5);
    robot.pose().x_cm(50.0F + slot);
    robot.pose().y_cm(60.0F);
    robot.pose().heading_deg(90.0F);
  }
  return world;
}

TEST(LiveState, AFrameHoldsTruthBeliefInTheWorldFrameAndTheGame) {
  LiveState live;
  live.on_world(world_with_robots());
  // Red 2 believes it is at (10, 20) in red's frame: the world point mirrored about the centre.
  TeamMessage red;
  red.team(1);
  red.player(2);
  red.header().frame(89);
  red.self().pose().x_cm(10);
  red.self().pose().y_cm(20);
  red.self().pose().heading_deg(0);
  red.role(1);
  red.time_to_reach_ball_ms(1500);
  red.has_lost_ball(true);
  red.ball().valid(true);
  red.ball().x_cm(0);
  red.ball().y_cm(0);
  red.activity("attacker: grab dribble");
  live.on_team(red);
  GameState game;
  game.state(STATE_PLAYING);
  game.first_half(false);
  game.secs_remaining(125);
  game.teams()[0].score(2);
  game.teams()[1].players()[1].penalty(2);
  game.teams()[1].players()[1].secs_till_unpenalised(17);
  live.on_game(game);
  GameEvent answer;
  answer.kind(EVENT_CONSOLE);
  answer.verdict(VERDICT_FAIL);
  answer.line(3);
  answer.reason("console:3:1: unknown command");
  live.on_event(answer);

  const auto frame = live.frame({{"replay", {{"playing", true}}}});
  EXPECT_EQ(frame["frame"], 90);
  EXPECT_EQ(frame["game"]["state"], "PLAYING");
  EXPECT_EQ(frame["game"]["score"]["blue"], 2);
  EXPECT_EQ(frame["game"]["secs_remaining"], 125);
  ASSERT_EQ(frame["game"]["penalties"].size(), 1u);
  EXPECT_EQ(frame["game"]["penalties"][0]["team"], "red");
  EXPECT_EQ(frame["game"]["penalties"][0]["player"], 2);
  EXPECT_EQ(frame["game"]["penalties"][0]["secs_left"], 17);
  ASSERT_EQ(frame["robots"].size(), 2u) << frame.dump() << " (the active robots, and those that spoke)";
  const auto& robot = frame["robots"][1];
  EXPECT_EQ(robot["team"], "red");
  EXPECT_EQ(robot["player"], 2);
  EXPECT_DOUBLE_EQ(robot["x"].get<double>(), 55.0);
  const auto& belief = robot["belief"];
  EXPECT_NEAR(belief["x"].get<double>(), 363.0 - 10.0, 1e-3);
  EXPECT_NEAR(belief["y"].get<double>(), 542.0 - 20.0, 1e-3);
  EXPECT_NEAR(belief["h"].get<double>(), 180.0, 1e-3);
  EXPECT_NEAR(belief["ball"]["x"].get<double>(), 363.0, 1e-3);
  EXPECT_NEAR(belief["error_cm"].get<double>(), std::hypot(353.0 - 55.0, 522.0 - 60.0), 1e-2);
  EXPECT_EQ(belief["role"], "attacker");
  EXPECT_EQ(belief["time_to_reach_ball_ms"], 1500);
  EXPECT_TRUE(belief["lost_ball"].get<bool>());
  EXPECT_EQ(belief["activity"], "attacker: grab dribble");
  ASSERT_EQ(frame["console"].size(), 1u);
  EXPECT_EQ(frame["console"][0]["verdict"], "FAIL");
  EXPECT_TRUE(frame["replay"]["playing"].get<bool>());

  live.clear();
  EXPECT_TRUE(live.frame()["robots"].empty());
  EXPECT_TRUE(live.frame()["game"].is_null());
}

TEST(LiveState, ATeamMessageOfNoRobotIsIgnored) {
  LiveState live;
  TeamMessage bad;
  bad.team(7);
  bad.player(9);
  live.on_team(bad);
  EXPECT_TRUE(live.frame()["robots"].empty());
}

// The event stream's first lines: "event: field" with its data, then frames as they are published.
std::string read_stream(int port, std::chrono::milliseconds for_how_long) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(for_how_long);
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + for_how_long;
  client.Get("/events", [&](const char* data, size_t size) {
    text.append(data, size);
    return std::chrono::steady_clock::now() < deadline;
  });
  return text;
}

TEST(LiveServer, ServesThePageAndStreamsTheFieldThenFrames) {
  LiveServer server({.port = 0});
  ASSERT_GT(server.port(), 0);
  httplib::Client client("127.0.0.1", server.port());
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<svg id=\"field\""), std::string::npos);
  EXPECT_NE(page->body.find("/monitor.js"), std::string::npos);
  EXPECT_EQ(page->body.find("src=\"http"), std::string::npos) << "nothing from the internet";
  EXPECT_EQ(page->body.find("href=\"http"), std::string::npos) << "nothing from the internet";
  const auto script = client.Get("/monitor.js");
  ASSERT_TRUE(script);
  EXPECT_NE(script->get_header_value("Content-Type").find("javascript"), std::string::npos);
  EXPECT_EQ(client.Get("/nothing-here")->status, 404);

  std::atomic<bool> done{false};
  std::thread publisher([&] {
    for (int i = 0; !done; ++i) {
      server.publish({{"frame", i}});
      std::this_thread::sleep_for(20ms);
    }
  });
  const std::string stream = read_stream(server.port(), 600ms);
  done = true;
  publisher.join();
  ASSERT_EQ(stream.rfind("event: field\ndata: {", 0), 0u) << stream;
  EXPECT_NE(stream.find("\"width_cm\":363.0"), std::string::npos);
  EXPECT_NE(stream.find("\"replay\":false"), std::string::npos);
  EXPECT_NE(stream.find("data: {\"frame\":"), std::string::npos) << stream;
  EXPECT_GE(server.stats().frames_sent, 5u);
  EXPECT_GE(server.stats().pages_served, 2u);
}

TEST(LiveServer, ListensOnLoopbackOnly) {
  LiveServer server({.port = 0});
  // The kernel's table of TCP sockets: the one listening on our port is bound to 127.0.0.1.
  std::ifstream table("/proc/net/tcp");
  std::string line;
  char wanted[8];
  std::snprintf(wanted, sizeof wanted, ":%04X", server.port());
  int listening = 0;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state;
    fields >> slot >> local >> remote >> state;
    if (state != "0A" || local.size() < 5 || local.substr(local.size() - 5) != wanted) continue;
    ++listening;
    EXPECT_EQ(local.substr(0, 8), "0100007F") << "bound to " << local << ", not 127.0.0.1";
  }
  EXPECT_EQ(listening, 1);
  EXPECT_THROW(LiveServer({.port = server.port()}), std::runtime_error) << "a port in use is an error";
}

TEST(LiveServer, TheConsoleRefusesMalformedLinesAndPassesTheRestOn) {
  std::vector<std::string> passed;
  LiveServer server({.port = 0, .on_console = [&](const std::string& line) -> std::optional<std::string> {
                       if (line == "refuse me") return "refused by the launcher";
                       passed.push_back(line);
                       return std::nullopt;
                     }});
  httplib::Client client("127.0.0.1", server.port());
  auto post = [&](const std::string& body) { return client.Post("/console", body, "text/plain"); };
  const auto good = post("goal blue\n");
  ASSERT_TRUE(good);
  EXPECT_EQ(good->status, 200);
  EXPECT_EQ(passed, (std::vector<std::string>{"goal blue"}));
  for (const std::string& bad : {std::string(""), std::string("goal\nblue"), std::string("a\x01b"),
                                 std::string(300, 'x'), std::string("refuse me")}) {
    const auto answer = post(bad);
    ASSERT_TRUE(answer);
    EXPECT_EQ(answer->status, 400) << bad;
    const auto body = nlohmann::json::parse(answer->body, nullptr, false);
    ASSERT_TRUE(body.is_object()) << answer->body;
    EXPECT_FALSE(body["ok"].get<bool>());
    EXPECT_FALSE(body["error"].get<std::string>().empty());
  }
  EXPECT_EQ(passed.size(), 1u);
  EXPECT_EQ(server.stats().console_lines, 6u);
  EXPECT_EQ(server.stats().console_refused, 5u);
  const auto control = client.Post("/control", R"({"action":"pause"})", "application/json");
  ASSERT_TRUE(control);
  EXPECT_EQ(control->status, 400) << "a live match has no replay controls";
}

// A page that stops reading: the publisher goes on at full speed, the frames it cannot take are
// dropped and counted, and once its socket has been full for the write timeout it is closed.
TEST(LiveServer, APageThatStopsReadingCostsFramesNeverThePublisher) {
  LiveServer server({.port = 0});
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  const int small = 4096;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(server.port()));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ASSERT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  const nlohmann::json big = {{"padding", std::string(20000, 'p')}};
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 400; ++i) {
    server.publish(big);
    std::this_thread::sleep_for(5ms);
  }
  const double publish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto stats = server.stats();
  EXPECT_LT(publish_s, 4.0) << "400 frames 5 ms apart: publishing never waited for the page";
  EXPECT_EQ(stats.frames_published, 400u);
  EXPECT_GT(stats.frames_dropped, 100u) << "the stalled page's frames are dropped and counted";
  EXPECT_LT(stats.frames_sent, 300u) << "what the sockets' buffers held, no more";
  ::close(fd);
}

}  // namespace
}  // namespace fourlegs::monitor

namespace fourlegs::monitor {
namespace {

GameState game_at(uint32_t frame, int blue, int red, int red_2_penalty) {
  GameState game;
  game.header().frame(frame);
  game.teams()[0].score(static_cast<uint16_t>(blue));
  game.teams()[1].score(static_cast<uint16_t>(red));
  game.teams()[1].players()[1].penalty(static_cast<uint16_t>(red_2_penalty));
  return game;
}

TeamMessage said(uint8_t team, uint8_t player, uint32_t frame, uint8_t role, float x_cm, float y_cm) {
  TeamMessage message;
  message.team(team);
  message.player(player);
  message.header().frame(frame);
  message.role(role);
  message.self().pose().x_cm(x_cm);
  message.self().pose().y_cm(y_cm);
  return message;
}

// Ten seconds of a made-up match: a goal for blue at 4 s, blue with two attackers from 6 s, red 2
// penalised from 3 s to 7 s, and blue 1 believing itself 30 cm from where it is.
TEST(MatchSummary, KeepsTheScoreAttackersErrorsAndPenaltiesOverTime) {
  MatchSummary summary;
  for (uint32_t frame = 0; frame <= 300; frame += 3) {
    WorldState world = world_with_robots();
    world.header().frame(frame);
    for (uint8_t slot = 0; slot < 8; ++slot) world.robots()[slot].active(true);
    summary.on_world(world);
    const double t = frame / 30.0;
    summary.on_game(game_at(frame, t >= 4 ? 1 : 0, 0, t >= 3 && t < 7 ? 2 : 0));
    // Blue 1 (slot 0, truly at (50, 60)) says it is at (80, 60); blue 2 and red 1 attack, blue 3
    // joins them at 6 s.
    summary.on_team(said(0, 1, frame, 5, 80, 60));
    summary.on_team(said(0, 2, frame, 1, 51, 60));
    summary.on_team(said(0, 3, frame, t >= 6 ? 1 : 2, 52, 60));
    summary.on_team(said(1, 1, frame, 1, 363 - 54, 542 - 60));
  }
  summary.finish();
  ASSERT_EQ(summary.score().size(), 2u);
  EXPECT_NEAR(summary.score()[1].time_s, 4.0, 0.11);
  EXPECT_EQ(summary.score()[1].blue, 1);
  ASSERT_GE(summary.attackers().size(), 10u);
  EXPECT_EQ(summary.attackers()[3].attackers, (std::array<int, 2>{1, 1}));
  EXPECT_EQ(summary.attackers()[8].attackers, (std::array<int, 2>{2, 1}));
  ASSERT_FALSE(summary.errors(0).empty());
  EXPECT_NEAR(summary.errors(0)[5].error_cm, 30.0, 1e-3);
  EXPECT_NEAR(summary.errors(4)[5].error_cm, 0.0, 1e-3) << "red's belief turned into the world frame";
  ASSERT_EQ(summary.penalties().size(), 1u);
  EXPECT_EQ(summary.penalties()[0].slot, 5);
  EXPECT_NEAR(summary.penalties()[0].start_s, 3.0, 0.11);
  EXPECT_NEAR(summary.penalties()[0].end_s, 7.0, 0.11);

  const cv::Mat picture = summary.render();
  EXPECT_EQ(picture.cols, 1200);
  EXPECT_GT(picture.rows, 800);
  // The blue team's colour is drawn (score, attackers and the errors).
  cv::Mat blue;
  cv::inRange(picture, kBlueTeamColour, kBlueTeamColour, blue);
  EXPECT_GT(cv::countNonZero(blue), 200);
}

// Blue 1 is 150 cm off from 2 s to 6 s (one long run), blue 2 is 150 cm off from 7 s until
// its penalty at 8 s ends the run (a short one); blue 3 is always right; red 1 always 20 cm off.
TEST(MatchSummary, MeasuresLocalisationAgainstTheTruthAndTheRunsOfALostRobot) {
  MatchSummary summary;
  for (uint32_t frame = 0; frame <= 300; frame += 5) {
    WorldState world = world_with_robots();
    world.header().frame(frame);
    for (uint8_t slot = 0; slot < 8; ++slot) world.robots()[slot].active(true);
    summary.on_world(world);
    const double t = frame / 30.0;
    summary.on_team(said(0, 1, frame, 5, t >= 2 && t < 6 ? 200 : 50, 60));  // truly at (50, 60)
    TeamMessage second = said(0, 2, frame, 1, t >= 7 ? 201 : 51, 60);
    second.penalised(t >= 8);
    summary.on_team(second);
    summary.on_team(said(0, 3, frame, 2, 52, 60));
    summary.on_team(said(1, 1, frame, 1, 363 - 54, 542 - 80));
  }
  summary.finish();
  const auto blue = summary.localisation(0);
  EXPECT_EQ(blue.samples, 61u + 48u + 61u) << "a penalised robot's messages are left out";
  EXPECT_NEAR(blue.median_cm, 0.0, 1e-3);
  EXPECT_NEAR(blue.p95_cm, 150.0, 1e-3);
  EXPECT_NEAR(blue.max_cm, 150.0, 1e-3);
  EXPECT_NEAR(blue.longest_lost_s, 4.0, 0.2) << "from the first message off to the first one back";
  EXPECT_EQ(blue.long_lost_runs, 1) << "blue 2's run ended with its penalty, at 1 s";
  const auto red = summary.localisation(1);
  EXPECT_NEAR(red.median_cm, 20.0, 1e-3);
  EXPECT_EQ(red.long_lost_runs, 0);
  EXPECT_EQ(summary.localisation(2).samples, 0u);
}

TEST(MatchSummary, AMatchWithNothingHeardStillDraws) {
  MatchSummary summary;
  summary.finish();
  EXPECT_FALSE(summary.render().empty());
}

}  // namespace
}  // namespace fourlegs::monitor
