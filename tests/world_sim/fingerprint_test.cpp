// The world's fingerprint: the hash chain world_sim keeps per frame, its trace lines and the
// comparison of two runs behind `fourlegs compare` (docs/determinism.md).

#include <fourlegs/fingerprint/compare.hpp>
#include <fourlegs/fingerprint/fingerprint.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fourlegs::fingerprint {
namespace {

FrameDigest frame_with(std::uint32_t frame, std::uint64_t ball, std::uint64_t blue3 = 7) {
  FrameDigest digest;
  digest.frame = frame;
  digest.ball = ball;
  digest.holder = 1;
  digest.referee = 2;
  digest.game = 3;
  digest.delivery = 4;
  digest.robots[2] = blue3;
  return digest;
}

// A run of `frames` frames; `change` may alter any frame's parts before it is chained.
template <class Change>
std::vector<FrameDigest> run_of(std::uint32_t frames, Change change) {
  Fingerprint chain;
  std::vector<FrameDigest> run;
  for (std::uint32_t frame = 0; frame < frames; ++frame) {
    FrameDigest digest = frame_with(frame, 100 + frame);
    change(digest);
    run.push_back(chain.add(digest));
  }
  return run;
}
std::vector<FrameDigest> run_of(std::uint32_t frames) {
  return run_of(frames, [](FrameDigest&) {});
}

TEST(Hasher, EqualValuesHashAlikeAndAnyBitChangesTheHash) {
  EXPECT_EQ(Hasher().add(1.5).add(2).value(), Hasher().add(1.5).add(2).value());
  EXPECT_EQ(Hasher().add(0.0).value(), Hasher().add(-0.0).value());
  EXPECT_EQ(Hasher().add(std::nan("1")).value(), Hasher().add(std::nan("2")).value());
  EXPECT_NE(Hasher().add(1.5).value(), Hasher().add(std::nextafter(1.5, 2.0)).value());
  EXPECT_NE(Hasher().add(1).add(2).value(), Hasher().add(2).add(1).value()) << "order matters";
}

TEST(Fingerprint, AChangeInOneFrameChangesTheChainFromThatFrameOn) {
  const auto plain = run_of(50);
  const auto changed = run_of(50, [](FrameDigest& d) {
    if (d.frame == 20) d.robots[5] = 99;
  });
  for (std::uint32_t frame = 0; frame < 50; ++frame) {
    if (frame < 20) {
      EXPECT_EQ(plain[frame].chain, changed[frame].chain) << frame;
    } else {
      EXPECT_NE(plain[frame].chain, changed[frame].chain) << frame;
    }
  }
  EXPECT_EQ(run_of(50).back().chain, plain.back().chain) << "the same frames give the same chain";
}

TEST(Fingerprint, KeepsACheckpointEveryThirtySecondsOfFrames) {
  Fingerprint chain;
  for (std::uint32_t frame = 0; frame <= 2 * Fingerprint::kCheckpointFrames + 10; ++frame) {
    chain.add(frame_with(frame, frame));
  }
  ASSERT_EQ(chain.checkpoints().size(), 2u);
  EXPECT_EQ(chain.checkpoints()[0].frame, 900u);
  EXPECT_EQ(chain.checkpoints()[1].frame, 1800u);
  EXPECT_EQ(chain.last_frame(), 1810u);
}

TEST(Trace, ALineReadsBackAsTheDigestItWasWrittenFrom) {
  const FrameDigest digest = run_of(3).back();
  const ParsedLine parsed = parse_trace_line(trace_line(digest));
  ASSERT_TRUE(parsed.digest) << parsed.error;
  EXPECT_EQ(*parsed.digest, digest);
  EXPECT_FALSE(parse_trace_line(trace_header()).digest);
  EXPECT_TRUE(parse_trace_line(trace_header()).error.empty());
  EXPECT_EQ(parse_hash(hash_text(0x0123456789abcdefULL)), 0x0123456789abcdefULL);
}

TEST(Trace, AMalformedLineIsRefusedWithWhatIsWrong) {
  std::string line = trace_line(frame_with(4, 5));
  EXPECT_NE(parse_trace_line(line.substr(0, line.size() - 17)).error.find("expected 15 fields"), std::string::npos);
  std::string bad_hex = line;
  bad_hex[bad_hex.size() - 1] = 'g';
  EXPECT_NE(parse_trace_line(bad_hex).error.find("field 15"), std::string::npos);
  EXPECT_NE(parse_trace_line("x" + line).error.find("not a frame number"), std::string::npos);
  EXPECT_FALSE(parse_hash("123"));
  EXPECT_FALSE(parse_hash("0123456789ABCDEF")) << "upper case is not what trace_line writes";
}

TEST(CompareTraces, IdenticalRunsHaveNoDifference) {
  const auto result = compare_traces(run_of(40), run_of(40));
  EXPECT_TRUE(result.identical());
  EXPECT_EQ(result.frames_compared, 40u);
}

TEST(CompareTraces, NamesTheFirstFrameThePartsThatDifferThereAndWhatFollows) {
  const auto b = run_of(40, [](FrameDigest& d) {
    if (d.frame >= 12) d.robots[2] = 1000 + d.frame;  // blue 3 goes another way
    if (d.frame >= 15) d.ball = 5;                    // and the ball follows
    if (d.frame == 30) d.robots[6] = 1;               // red 3, once
  });
  const auto result = compare_traces(run_of(40), b);
  EXPECT_FALSE(result.identical());
  ASSERT_EQ(result.first_difference, 12u);
  EXPECT_EQ(result.frames_compared, 12u);
  EXPECT_EQ(result.parts_at_first, (std::vector<std::string>{"blue 3"}));
  ASSERT_EQ(result.later.size(), 2u);
  EXPECT_EQ(result.later[0].part, "ball");
  EXPECT_EQ(result.later[0].frame, 15u);
  EXPECT_EQ(result.later[1].part, "red 3");
  EXPECT_EQ(result.later[1].frame, 30u);
}

// Lock-step: a robot missing from a frame's exchange shows as "delivery" in the frame after it,
// and what the controller then decided otherwise as "game state".
TEST(CompareTraces, NamesTheDeliveryAndTheGameStateParts) {
  const auto b = run_of(30, [](FrameDigest& d) {
    if (d.frame >= 8) d.delivery = 77;
    if (d.frame >= 9) d.game = 88;
  });
  const auto result = compare_traces(run_of(30), b);
  ASSERT_EQ(result.first_difference, 8u);
  EXPECT_EQ(result.parts_at_first, (std::vector<std::string>{"delivery"}));
  ASSERT_EQ(result.later.size(), 1u);
  EXPECT_EQ(result.later[0].part, "game state");
  EXPECT_EQ(result.later[0].frame, 9u);
}

TEST(CompareTraces, RunsThatStepDifferentlyOrStopEarlierAreNotIdentical) {
  auto skipped = run_of(20);
  skipped.erase(skipped.begin() + 5);
  const auto stepped = compare_traces(run_of(20), skipped);
  ASSERT_EQ(stepped.first_difference, 5u);
  EXPECT_EQ(stepped.other_frame, 6u);

  const auto shorter = compare_traces(run_of(20), run_of(15));
  EXPECT_FALSE(shorter.first_difference);
  EXPECT_FALSE(shorter.identical());
  EXPECT_EQ(shorter.frames_compared, 15u);
}

}  // namespace
}  // namespace fourlegs::fingerprint

namespace fourlegs::world_sim {
namespace {

RobotCommand forward_and_turn() {
  RobotCommand command;
  command.walk.forward = 20;
  command.walk.turn_ccw = 15;
  return command;
}

std::vector<fingerprint::FrameDigest> play(std::uint32_t seed, int frames, bool place_ball_at_10) {
  Simulation sim(seed, {0, 1, 4, 5});
  std::vector<fingerprint::FrameDigest> digests;
  for (int frame = 0; frame < frames; ++frame) {
    if (place_ball_at_10 && frame == 10) {
      ControlRequest place;
      place.kind = ControlRequest::Kind::PlaceBall;
      place.place = {100.0, 200.0, 0.0};
      EXPECT_FALSE(sim.control(place));
    }
    for (int slot : sim.slots()) sim.command(slot, forward_and_turn());
    sim.step();
    digests.push_back(sim.digest(static_cast<std::uint32_t>(frame)));
  }
  return digests;
}

TEST(SimulationDigest, TheSameSeedAndCommandsGiveTheSameDigestsFrameForFrame) {
  EXPECT_EQ(play(3, 40, false), play(3, 40, false));
}

TEST(SimulationDigest, ARefereePlacementChangesTheBallAndRefereePartsFromItsFrame) {
  const auto plain = play(3, 20, false);
  const auto placed = play(3, 20, true);
  EXPECT_EQ(plain[9], placed[9]);
  EXPECT_NE(plain[10].ball, placed[10].ball);
  EXPECT_NE(plain[10].referee, placed[10].referee);
  EXPECT_EQ(plain[10].robots, placed[10].robots) << "the robots are where they were";
  EXPECT_EQ(plain[10].robots[2], 0u) << "a slot not in the match has no part";
  EXPECT_NE(plain[10].robots[0], 0u);
}

}  // namespace
}  // namespace fourlegs::world_sim
