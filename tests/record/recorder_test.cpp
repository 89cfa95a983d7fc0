// The recorder as a subscriber over real Fast DDS: what other participants publish on the
// match's topics lands in the MCAP file, one channel per topic with its IDL, and every message
// decodes back (with the generated type support) into the sample that was sent.
#include <fourlegs/record/cdr.hpp>
#include <fourlegs/record/mcap_reader.hpp>
#include <fourlegs/record/recorder.hpp>

#include "support/temp_dir.hpp"
#include "team_comms/dds_fixture.hpp"

#include <gtest/gtest.h>

namespace fourlegs::record {
namespace {

using namespace std::chrono_literals;
using comms::testing::eventually;

WorldState world_at(uint32_t frame) {
  WorldState world;
  world.header().frame(frame);
  world.header().sender().kind(PROCESS_WORLD_SIM);
  world.sim_time_ms(frame * 33);
  world.ball().x_cm(static_cast<float>(frame));
  world.last_touch_team(255);
  world.holder_team(255);
  for (uint8_t slot = 0; slot < 8; ++slot) {
    world.robots()[slot].team(slot / 4);
    world.robots()[slot].player(static_cast<uint8_t>(slot % 4 + 1));
  }
  return world;
}

TEST(Recorder, EveryTopicIsAChannelAndEverySampleDecodesBack) {
  comms::route_intraprocess_through_transport();
  testing::TempDir dir;
  const auto path = dir.path() / "match.mcap";
  comms::Participant sim({.domain_id = comms::testing::test_domain(), .name = "world_sim"});
  comms::Writer<WorldState> world(sim, {.clock = comms::ClockMode::Lockstep});
  comms::Writer<TeamMessage> team(sim);
  comms::Participant recording({.domain_id = comms::testing::test_domain(), .name = "launcher"});
  Recorder recorder(
      recording,
      {.path = path, .clock = comms::ClockMode::Lockstep, .match_metadata = {{"match_id", "m1"}, {"seed", "3"}}});
  ASSERT_TRUE(eventually([&] { return world.matched_readers() > 0 && team.matched_readers() > 0; }));

  uint32_t frame = 0;
  auto publish = [&] {
    ++frame;
    EXPECT_TRUE(world.write(world_at(frame)));
    auto message = comms::testing::team_message(static_cast<uint8_t>(frame % 2), 2);
    message.header().frame(frame);
    EXPECT_TRUE(team.write(message));
  };
  // Until the recorder's readers have matched too (the writers matching them is half of it):
  // a best-effort sample sent before that is lost, as it would be to any late subscriber.
  auto recorded = [&](const char* topic) { return recorder.stats().messages.at(topic); };
  ASSERT_TRUE(eventually(
      [&] {
        publish();
        return recorded("sim/world") > 0 && recorded("team/message") > 0;
      },
      10s));
  // Then 40 more frames, each recorded before the next is sent.
  for (int i = 0; i < 40; ++i) {
    const uint64_t before = recorded("sim/world");
    publish();
    ASSERT_TRUE(eventually([&] { return recorded("sim/world") > before; })) << "frame " << frame;
  }
  ASSERT_TRUE(eventually([&] { return recorded("team/message") >= 2; }));
  // Whatever of the warm-up was still on its way has arrived once the count stands still.
  ASSERT_TRUE(eventually([&] {
    const uint64_t now = recorded("sim/world");
    std::this_thread::sleep_for(100ms);
    return recorded("sim/world") == now;
  }));
  const uint64_t world_samples = recorded("sim/world");
  ASSERT_TRUE(recorder.stop()) << recorder.stats().error;
  EXPECT_TRUE(recorder.stop()) << "a second stop says the same";

  std::vector<WorldState> worlds;
  std::set<int> team_colours;
  const auto contents = read_mcap(path, [&](const Channel& channel, const Message& message) {
    if (channel.topic == "sim/world") {
      worlds.push_back(fourlegs::record::decode_cdr<WorldState>(message.data).value());
      EXPECT_EQ(message.log_time_ns, Recorder::log_time_ns(worlds.back().header().frame()));
    }
    if (channel.topic == "team/message")
      team_colours.insert(fourlegs::record::decode_cdr<TeamMessage>(message.data).value().team());
    return true;
  });
  EXPECT_TRUE(contents.intact()) << (contents.problems.empty() ? "" : contents.problems.front().to_string());
  ASSERT_EQ(worlds.size(), world_samples);
  ASSERT_GE(worlds.size(), 41u);
  for (size_t i = 0; i < worlds.size(); ++i) {
    const uint32_t sent = worlds.back().header().frame() - static_cast<uint32_t>(worlds.size() - 1 - i);
    EXPECT_EQ(worlds[i].header().frame(), sent) << "sent one at a time and each waited for: none is missing";
    EXPECT_FLOAT_EQ(worlds[i].ball().x_cm(), static_cast<float>(sent));
    EXPECT_EQ(worlds[i].robots()[5].player(), 2);
  }
  EXPECT_EQ(worlds.back().header().frame(), frame);
  EXPECT_EQ(team_colours, (std::set<int>{0, 1})) << "both teams' partitions are recorded";
  // One channel per topic of DESIGN.md, without the camera unless asked for.
  std::set<std::string> topics;
  for (const auto& [id, channel] : contents.channels) {
    topics.insert(channel.topic);
    EXPECT_EQ(channel.message_encoding, "cdr");
    const auto& schema = contents.schemas.at(channel.schema_id);
    EXPECT_EQ(schema.encoding, "omgidl");
    EXPECT_EQ(schema.data.find("#include"), std::string::npos) << "the schema stands alone";
    EXPECT_NE(schema.data.find("struct Header"), std::string::npos) << "common.idl is inlined";
    EXPECT_NE(schema.data.find("struct " + schema.name.substr(schema.name.rfind(':') + 1)), std::string::npos);
  }
  EXPECT_EQ(topics, (std::set<std::string>{"sim/world", "gc/state", "gc/event", "team/message", "robot/command",
                                           "sim/control", "net/faults"}));
  ASSERT_EQ(contents.metadata.size(), 1u);
  EXPECT_EQ(contents.metadata[0].values.at("match_id"), "m1");
}

TEST(Recorder, CameraImagesAreRecordedOnlyEveryNthFrameWhenAskedFor) {
  comms::route_intraprocess_through_transport();
  testing::TempDir dir;
  comms::Participant sim({.domain_id = comms::testing::test_domain(), .name = "world_sim"});
  comms::Writer<SensorFrame> sensors(sim, {.clock = comms::ClockMode::Lockstep, .team = 0, .player = 1});
  comms::Participant recording({.domain_id = comms::testing::test_domain(), .name = "launcher"});
  Recorder recorder(recording,
                    {.path = dir.path() / "m.mcap", .clock = comms::ClockMode::Lockstep, .images_every_frames = 5});
  ASSERT_TRUE(eventually([&] { return sensors.matched_readers() > 0; }));
  for (uint32_t frame = 1; frame <= 20; ++frame) {
    auto sample = comms::testing::sensor_frame(0, 1);
    sample.header().frame(frame);
    ASSERT_TRUE(sensors.write(sample));
    // Keep-last 1, as in a match, where the simulator waits a frame for every robot's answer.
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(eventually([&] { return recorder.stats().messages.at("sim/sensors") == 4; }))
      << recorder.stats().messages.at("sim/sensors");
  ASSERT_TRUE(recorder.stop());
  std::vector<uint32_t> frames;
  read_mcap(dir.path() / "m.mcap", [&](const Channel& channel, const Message& message) {
    if (channel.topic == "sim/sensors") {
      const auto frame = fourlegs::record::decode_cdr<SensorFrame>(message.data).value();
      frames.push_back(frame.header().frame());
      EXPECT_EQ(frame.image_yuv422().size(), CAMERA_IMAGE_BYTES);
    }
    return true;
  });
  EXPECT_EQ(frames, (std::vector<uint32_t>{5, 10, 15, 20}));
}

TEST(Recorder, AFileThatCannotBeMadeIsAnErrorNamingIt) {
  comms::Participant recording({.domain_id = comms::testing::test_domain(), .name = "launcher"});
  try {
    Recorder recorder(recording, {.path = "/nonexistent-folder/match.mcap"});
    FAIL() << "no error";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/match.mcap"), std::string::npos);
  }
}

}  // namespace
}  // namespace fourlegs::record
