// The top-down picture and the match video: shapes where the poses are, in the right colours,
// an overlay that follows the game, the same picture for the same input, and a video in game
// time that OpenCV reads back.

#include "support/temp_dir.hpp"

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/monitor/match_video.hpp>
#include <fourlegs/monitor/top_down.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using namespace fourlegs;
using monitor::TopDownRenderer;

using fourlegs::testing::TempDir;

// An empty world: every robot absent, the ball in a corner of the carpet, nobody holds it.
WorldState empty_world() {
  WorldState world;
  world.sim_time_ms(0);
  world.ball().x_cm(-15.0f);
  world.ball().y_cm(-25.0f);
  world.holder_team(255);
  world.last_touch_team(255);
  for (size_t slot = 0; slot < world.robots().size(); ++slot) {
    world.robots()[slot].team(static_cast<uint8_t>(slot / 4));
    world.robots()[slot].player(static_cast<uint8_t>(slot % 4 + 1));
    world.robots()[slot].active(false);
  }
  return world;
}

void place(WorldState& world, int team, int player, float x_cm, float y_cm, float heading_deg) {
  auto& robot = world.robots()[static_cast<size_t>(league::slot_of(team, player))];
  robot.active(true);
  robot.pose().x_cm(x_cm);
  robot.pose().y_cm(y_cm);
  robot.pose().heading_deg(heading_deg);
}

GameState game(GamePhase phase, int blue_score, int red_score, unsigned secs_remaining = 600) {
  GameState state;
  state.state(phase);
  state.first_half(true);
  state.secs_remaining(secs_remaining);
  state.teams()[0].score(static_cast<uint16_t>(blue_score));
  state.teams()[1].score(static_cast<uint16_t>(red_score));
  return state;
}

cv::Vec3b bgr(const cv::Scalar& colour) {
  return {static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]), static_cast<uchar>(colour[2])};
}

// Pixels of exactly `colour` within `radius` px of `centre`.
int count_colour(const cv::Mat& image, cv::Point centre, int radius, const cv::Scalar& colour) {
  const cv::Vec3b wanted = bgr(colour);
  int count = 0;
  for (int row = centre.y - radius; row <= centre.y + radius; ++row) {
    for (int col = centre.x - radius; col <= centre.x + radius; ++col) {
      if (row < 0 || col < 0 || row >= image.rows || col >= image.cols) continue;
      if (image.at<cv::Vec3b>(row, col) == wanted) ++count;
    }
  }
  return count;
}

// The centroid of the pixels of exactly `colour` within `radius` px of `centre`.
cv::Point2d centroid_of(const cv::Mat& image, cv::Point centre, int radius, const cv::Scalar& colour) {
  const cv::Vec3b wanted = bgr(colour);
  cv::Point2d sum{0, 0};
  int count = 0;
  for (int row = centre.y - radius; row <= centre.y + radius; ++row) {
    for (int col = centre.x - radius; col <= centre.x + radius; ++col) {
      if (image.at<cv::Vec3b>(row, col) != wanted) continue;
      sum += cv::Point2d(col, row);
      ++count;
    }
  }
  return count ? sum / count : cv::Point2d(-1, -1);
}

cv::Point pixel_ahead(const TopDownRenderer& renderer, float x_cm, float y_cm, double heading_deg, double cm) {
  const double rad = heading_deg * std::numbers::pi / 180.0;
  return renderer.to_pixel(x_cm + cm * std::cos(rad), y_cm + cm * std::sin(rad));
}

TEST(TopDown, TheWholeCarpetAndTheOverlayFitAtTheDefaultScale) {
  const TopDownRenderer renderer;
  EXPECT_EQ(renderer.size(), cv::Size(448, 704));
  const auto carpet_min = renderer.to_pixel(league::kCarpetRect.min_x_cm, league::kCarpetRect.min_y_cm);
  const auto carpet_max = renderer.to_pixel(league::kCarpetRect.max_x_cm, league::kCarpetRect.max_y_cm);
  EXPECT_GE(carpet_min.x, 0);
  EXPECT_LT(carpet_min.y, renderer.size().height);
  EXPECT_LT(carpet_max.x, renderer.size().width);
  EXPECT_GE(carpet_max.y, monitor::kOverlayHeightPx);
  // Blue defends the bottom edge: a larger y is higher up in the picture.
  EXPECT_GT(renderer.to_pixel(180, 0).y, renderer.to_pixel(180, 542).y);
  EXPECT_LT(renderer.to_pixel(0, 270).x, renderer.to_pixel(363, 270).x);
}

TEST(TopDown, TheStaticFieldShowsLinesGoalsAndBeacons) {
  const TopDownRenderer renderer;
  const cv::Mat& field = renderer.field();
  EXPECT_GT(count_colour(field, renderer.to_pixel(100, league::kFieldCentre.y_cm), 1, monitor::kLineColour), 0)
      << "halfway line";
  EXPECT_GT(count_colour(field, renderer.to_pixel(0, 100), 1, monitor::kLineColour), 0) << "left touch line";
  EXPECT_EQ(count_colour(field, renderer.to_pixel(100, 100), 3, monitor::kLineColour), 0) << "open field";
  EXPECT_GT(count_colour(field, renderer.to_pixel(181.5, -15), 3, monitor::kBlueGoalColour), 20) << "blue goal";
  EXPECT_GT(count_colour(field, renderer.to_pixel(181.5, 557), 3, monitor::kYellowGoalColour), 20) << "yellow goal";
  for (const auto& beacon : league::kBeaconsWorld) {
    const auto centre = renderer.to_pixel(beacon.position.x_cm, beacon.position.y_cm);
    EXPECT_GT(
        count_colour(field, centre, 1, monitor::kPinkColour) +
            count_colour(field, centre, 1,
                         beacon.top == league::Colour::Blue ? monitor::kBlueGoalColour : monitor::kYellowGoalColour),
        0);
    EXPECT_GT(count_colour(field, centre, 6, monitor::kPinkColour), 0) << "every beacon has a pink band";
  }
}

TEST(TopDown, ARobotIsDrawnAtItsPoseInItsTeamColour) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 2, 100, 150, 0);
  place(world, TEAM_RED, 3, 260, 400, 0);
  const cv::Mat image = renderer.render(world, nullptr);
  for (const auto& [x, y, colour, other] :
       {std::tuple{100.0, 150.0, monitor::kBlueTeamColour, monitor::kRedTeamColour},
        std::tuple{260.0, 400.0, monitor::kRedTeamColour, monitor::kBlueTeamColour}}) {
    const auto centre = renderer.to_pixel(x, y);
    EXPECT_GT(count_colour(image, centre, 6, colour), 60);
    EXPECT_EQ(count_colour(image, centre, 20, other), 0);
    // Body and marker are symmetric across the heading; the number shifts it slightly.
    const auto body_centre = centroid_of(image, centre, 20, colour);
    EXPECT_NEAR(body_centre.y, centre.y, 1.5);
    EXPECT_NEAR(body_centre.x, centre.x, 4.0);
  }
  EXPECT_EQ(count_colour(image, renderer.to_pixel(180, 270), 20, monitor::kBlueTeamColour), 0);
}

TEST(TopDown, AbsentRobotsAreNotDrawn) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  world.robots()[0].pose().x_cm(100);
  world.robots()[0].pose().y_cm(100);
  const cv::Mat image = renderer.render(world, nullptr);
  EXPECT_EQ(count_colour(image, renderer.to_pixel(100, 100), 15, monitor::kBlueTeamColour), 0);
}

TEST(TopDown, TheHeadingMarkerPointsWhereTheRobotFaces) {
  const TopDownRenderer renderer;
  for (const double heading : {0.0, 45.0, 90.0, 180.0, 270.0, -30.0}) {
    SCOPED_TRACE(heading);
    WorldState world = empty_world();
    place(world, TEAM_RED, 1, 120, 200, static_cast<float>(heading));
    const cv::Mat image = renderer.render(world, nullptr);
    // Beyond the body's nose (15 cm) only the marker is there; behind the tail only carpet.
    EXPECT_GT(count_colour(image, pixel_ahead(renderer, 120, 200, heading, 21), 1, monitor::kHeadingColour), 0);
    EXPECT_EQ(count_colour(image, pixel_ahead(renderer, 120, 200, heading + 180, 21), 1, monitor::kHeadingColour), 0);
    EXPECT_EQ(count_colour(image, pixel_ahead(renderer, 120, 200, heading + 90, 21), 1, monitor::kHeadingColour), 0);
  }
}

TEST(TopDown, TheBallIsAnOrangeDiscAtItsPosition) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  world.ball().x_cm(90);
  world.ball().y_cm(320);
  const cv::Mat image = renderer.render(world, nullptr);
  const auto centre = renderer.to_pixel(90, 320);
  EXPECT_EQ(image.at<cv::Vec3b>(centre), bgr(monitor::kBallColour));
  EXPECT_GT(count_colour(image, centre, 2, monitor::kBallColour), 15);
  const auto ball_centre = centroid_of(image, centre, 8, monitor::kBallColour);
  EXPECT_NEAR(ball_centre.x, centre.x, 0.6);
  EXPECT_NEAR(ball_centre.y, centre.y, 0.6);
  EXPECT_EQ(count_colour(image, renderer.to_pixel(90, 300), 4, monitor::kBallColour), 0);
}

TEST(TopDown, TheBallHolderHasARing) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 4, 200, 250, 90);
  place(world, TEAM_RED, 2, 100, 350, 90);
  const cv::Mat nobody = renderer.render(world, nullptr);
  world.holder_team(TEAM_BLUE);
  world.holder_player(4);
  const cv::Mat held = renderer.render(world, nullptr);
  const double ring_cm = monitor::kHolderRingRadiusCm;
  for (const double angle : {0.0, 180.0, 270.0}) {
    const auto on_ring = pixel_ahead(renderer, 200, 250, angle, ring_cm);
    EXPECT_GT(count_colour(held, on_ring, 1, monitor::kHolderRingColour), 0) << angle;
    EXPECT_EQ(count_colour(nobody, on_ring, 1, monitor::kHolderRingColour), 0) << angle;
    EXPECT_EQ(count_colour(held, pixel_ahead(renderer, 100, 350, angle, ring_cm), 1, monitor::kHolderRingColour), 0);
  }
}

TEST(TopDown, TheOverlayFollowsScoreStateHalfAndTime) {
  const TopDownRenderer renderer;
  const WorldState world = empty_world();
  const cv::Rect overlay(0, 0, renderer.size().width, monitor::kOverlayHeightPx);
  const auto differs = [&](const GameState* a, const GameState* b) {
    return cv::norm(renderer.render(world, a)(overlay), renderer.render(world, b)(overlay), cv::NORM_L1) > 0;
  };
  const GameState base = game(STATE_PLAYING, 0, 0, 300);
  GameState scored = game(STATE_PLAYING, 1, 0, 300);
  GameState red_scored = game(STATE_PLAYING, 0, 1, 300);
  GameState finished = game(STATE_FINISHED, 0, 0, 300);
  GameState later = game(STATE_PLAYING, 0, 0, 299);
  GameState second_half = base;
  second_half.first_half(false);
  EXPECT_TRUE(differs(&base, &scored));
  EXPECT_TRUE(differs(&scored, &red_scored));
  EXPECT_TRUE(differs(&base, &finished));
  EXPECT_TRUE(differs(&base, &later));
  EXPECT_TRUE(differs(&base, &second_half));
  EXPECT_TRUE(differs(&base, nullptr));
  EXPECT_FALSE(differs(&base, &base));

  // Text is drawn on the band, not left blank; the field below is not touched by the overlay.
  const cv::Mat with_game = renderer.render(world, &base);
  EXPECT_GT(cv::norm(with_game(overlay), renderer.field()(overlay), cv::NORM_L1), 0);
  const cv::Rect below(0, monitor::kOverlayHeightPx, renderer.size().width,
                       renderer.size().height - monitor::kOverlayHeightPx);
  EXPECT_EQ(cv::norm(with_game(below), renderer.render(world, nullptr)(below), cv::NORM_L1), 0);

  WorldState later_world = world;
  later_world.sim_time_ms(12300);
  EXPECT_GT(cv::norm(renderer.render(world, &base)(overlay), renderer.render(later_world, &base)(overlay), cv::NORM_L1),
            0)
      << "the sim time is shown";
}

TEST(TopDown, TheSameInputGivesTheSamePicture) {
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 1, 181, 20, 90);
  place(world, TEAM_RED, 4, 50.5f, 500.25f, 123.4f);
  world.ball().x_cm(181.5f);
  world.ball().y_cm(271.0f);
  world.holder_team(TEAM_RED);
  world.holder_player(4);
  const GameState state = game(STATE_READY, 2, 3, 125);
  const cv::Mat first = TopDownRenderer().render(world, &state);
  const cv::Mat second = monitor::render_top_down(world, &state);
  cv::Mat reused(10, 10, CV_8UC1);
  TopDownRenderer().render_into(world, &state, reused);
  EXPECT_EQ(cv::norm(first, second, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(first, reused, cv::NORM_L1), 0);
}

TEST(TopDown, BadPosesFromTheNetworkAreDrawnOrSkippedWithoutHarm) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 1, std::nanf(""), 100, 0);
  place(world, TEAM_BLUE, 2, 1e30f, -1e30f, 1e30f);
  place(world, TEAM_RED, 1, -5000, 9000, 0);
  world.ball().x_cm(std::numeric_limits<float>::infinity());
  world.holder_team(200);
  world.holder_player(9);
  const cv::Mat image = renderer.render(world, nullptr);
  EXPECT_EQ(image.size(), renderer.size());
}

TEST(TopDown, OtherScalesScaleThePicture) {
  const TopDownRenderer big(2.0);
  EXPECT_EQ(big.size(), cv::Size(808, monitor::kOverlayHeightPx + 1200));
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 3, 300, 60, 0);
  const cv::Mat image = big.render(world, nullptr);
  EXPECT_GT(count_colour(image, big.to_pixel(300, 60), 10, monitor::kBlueTeamColour), 250);
  EXPECT_THROW(TopDownRenderer(0.0), std::invalid_argument);
}

TEST(MatchVideo, KeepsOneFramePerPeriodOfGameTimeAndOpenCvReadsItBack) {
  TempDir temp;
  const fs::path path = temp.path() / "match.avi";
  monitor::MatchVideo video(path, {.frames_per_s = 10});
  ASSERT_TRUE(video.is_open()) << video.warning();
  WorldState world = empty_world();
  place(world, TEAM_BLUE, 1, 100, 100, 0);
  const GameState state = game(STATE_PLAYING, 0, 0);
  // 3 s of 30 Hz frames: 30 video frames at 10 fps.
  for (int frame = 0; frame < 90; ++frame) {
    world.sim_time_ms(static_cast<uint64_t>(frame * 1000 / 30));
    world.robots()[0].pose().x_cm(100.0f + static_cast<float>(frame));
    video.offer(world, frame < 45 ? nullptr : &state);
  }
  video.close();
  video.close();
  const auto stats = video.stats();
  EXPECT_EQ(stats.frames_written + stats.frames_dropped, 30u);
  EXPECT_EQ(stats.frames_dropped, 0u) << "256 queued frames are enough for 30";
  EXPECT_GT(stats.encode_ms_mean, 0.0);

  ASSERT_GT(fs::file_size(path), 0u);
  cv::VideoCapture capture(path.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 30.0);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FPS), 10.0);
  cv::Mat first;
  ASSERT_TRUE(capture.read(first));
  EXPECT_EQ(first.size(), monitor::TopDownRenderer().size());
}

TEST(MatchVideo, NeverBlocksTheCallerAndCountsWhatItDrops) {
  TempDir temp;
  monitor::MatchVideo video(temp.path() / "match.avi", {.frames_per_s = 10, .queue_limit = 2});
  ASSERT_TRUE(video.is_open()) << video.warning();
  WorldState world = empty_world();
  const auto start = std::chrono::steady_clock::now();
  for (int frame = 0; frame < 500; ++frame) {
    world.sim_time_ms(static_cast<uint64_t>(frame) * 100);
    video.offer(world, nullptr);
  }
  const double offer_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  video.close();
  const auto stats = video.stats();
  EXPECT_EQ(stats.frames_written + stats.frames_dropped, 500u);
  EXPECT_GT(stats.frames_dropped, 0u);
  EXPECT_LT(offer_ms, 200.0) << "offering 500 frames must not wait for the encoder";
}

TEST(MatchVideo, AWriterThatCannotOpenLeavesAWarningAndDoesNothing) {
  TempDir temp;
  monitor::MatchVideo video(temp.path() / "no" / "such" / "folder" / "match.avi");
  EXPECT_FALSE(video.is_open());
  EXPECT_NE(video.warning().find("match.avi"), std::string::npos) << video.warning();
  video.offer(empty_world(), nullptr);
  video.close();
  EXPECT_EQ(video.stats().frames_written, 0u);
}

TEST(MatchVideo, ARestartedSimulatorClockIsFollowed) {
  TempDir temp;
  monitor::MatchVideo video(temp.path() / "match.avi");
  ASSERT_TRUE(video.is_open()) << video.warning();
  WorldState world = empty_world();
  for (const uint64_t ms : {0u, 100u, 5000u, 0u, 100u, 150u}) {
    world.sim_time_ms(ms);
    video.offer(world, nullptr);
  }
  video.close();
  EXPECT_EQ(video.stats().frames_written, 5u);
}

// Not a check of speed (CI machines vary) but a record of it, in the test's output.
TEST(TopDown, RenderAndEncodeCost) {
  const TopDownRenderer renderer;
  WorldState world = empty_world();
  for (int slot = 0; slot < 8; ++slot) {
    place(world, slot / 4, slot % 4 + 1, 40.0f + 40.0f * static_cast<float>(slot), 100.0f + 40.0f * slot,
          45.0f * static_cast<float>(slot));
  }
  world.holder_team(TEAM_BLUE);
  world.holder_player(2);
  const GameState state = game(STATE_PLAYING, 1, 2, 432);
  constexpr int kFrames = 200;
  cv::Mat image;
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) {
    world.sim_time_ms(static_cast<uint64_t>(i) * 100);
    renderer.render_into(world, &state, image);
  }
  const double render_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / kFrames;

  TempDir temp;
  cv::VideoWriter writer((temp.path() / "cost.avi").string(), cv::CAP_OPENCV_MJPEG,
                         cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, renderer.size());
  ASSERT_TRUE(writer.isOpened());
  writer.set(cv::VIDEOWRITER_PROP_QUALITY, monitor::MatchVideoOptions{}.jpeg_quality);
  start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) writer.write(image);
  const double encode_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / kFrames;
  writer.release();
  std::cout << "top-down render " << render_us << " us, MJPG encode " << encode_us << " us per "
            << renderer.size().width << "x" << renderer.size().height << " frame\n";
  RecordProperty("render_us", std::to_string(render_us));
  RecordProperty("encode_us", std::to_string(encode_us));
  EXPECT_LT(render_us, 20000.0);
}

}  // namespace
