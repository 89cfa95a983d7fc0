#pragma once
// Builds the WorldModel once per vision frame (thesis 1.4.2, the localisation module): owns the
// self-localisation hypotheses, the ball filter, the GPS obstacle cache, the weighted visual
// ball, the teammate table and the green-feature history.

#include <fourlegs/localisation/ball_filter.hpp>
#include <fourlegs/localisation/gps_obstacles.hpp>
#include <fourlegs/localisation/self_localisation.hpp>
#include <fourlegs/localisation/world_model.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace fourlegs::localisation {

// 6.3.2: the "no green" back off reads the green feature count averaged over the last 30 frames.
inline constexpr int kGreenAverageFrames = 30;
// The weighted visual ball (2.2.4 step 2): the last few visual balls, moved by odometry, the
// newest weighing most; balls older than kWeightedVisualMaxAgeFrames no longer count.
inline constexpr int kWeightedVisualBalls = 5;
inline constexpr std::uint64_t kWeightedVisualMaxAgeFrames = 30;
// A ball held under the chin (grabbed, chapter 3) is where the chin is: this far ahead of the
// body centre, in the middle of the league's chin zone.
inline constexpr double kHeldBallAheadCm = 16.0;

class WorldModelBuilder {
 public:
  WorldModelBuilder(league::Team team, int player);

  // One vision frame. `new_reports` are the team messages that arrived since the last call;
  // the builder keeps the latest per player and drops them after kTeammateValidFrames.
  const WorldModel& update(const perception::Percepts& percepts, const BodySensors& body,
                           const std::vector<TeammateReport>& new_reports, const GameInfo& game);

  // DDS reported the teammate's process lost (its participant lease expired: killed, or cut
  // off by the network) at this robot's frame `frame`: its data is dropped now instead of
  // kTeammateValidFrames after its last message, and reports of it that arrived by `frame`
  // (already in flight) are ignored. A later message brings it back.
  void forget_teammate(int player, std::uint64_t frame);

  // The behaviour holds the ball under its chin (it has grabbed it) as of its last frame. A held
  // ball is not seen (it is under the camera) but it is not lost either: while held, the ball
  // counts as just seen at the chin, so the lost-ball flag of 7.6 stays down and the finding
  // routine of chapter 2 starts from the chin once the ball is released (a robot that
  // released the ball after a dribble had "lost" it for the whole dribble and walked away to
  // its ball-finding position with the ball at its feet).
  void set_ball_held(bool held) { ball_held_ = held; }

  const WorldModel& model() const { return model_; }
  // Starts the self estimate from a known pose (kick-off placement, a test's start).
  void reset_pose(const league::Pose& pose, double position_sigma_cm = 10.0, double heading_sigma_deg = 10.0);
  const SelfLocalisation& self_localisation() const { return self_; }

 private:
  struct VisualBall {
    std::uint64_t frame = 0;
    league::Point local;
  };

  void reject(const std::string& what);
  bool percepts_finite(perception::Percepts& percepts);
  void update_ball(const perception::Percepts& percepts, const OdometryStep& step, int frames);
  void update_teammates(const std::vector<TeammateReport>& new_reports);
  void update_wireless_ball();

  league::Team team_;
  int player_;
  bool ball_held_ = false;
  WorldModel model_;
  SelfLocalisation self_;
  BallFilter ball_filter_;
  GpsObstacleMap gps_obstacles_;
  std::deque<VisualBall> visual_balls_;
  std::array<int, kGreenAverageFrames> green_history_{};
  int green_frames_ = 0;
  int green_sum_ = 0;
  bool was_penalised_ = false;
  bool first_frame_ = true;
  std::uint64_t last_frame_ = 0;
  std::array<std::optional<TeammateReport>, kPlayersPerTeam> teammate_table_{};
  std::array<std::optional<std::uint64_t>, kPlayersPerTeam> teammate_lost_frame_{};
};

}  // namespace fourlegs::localisation
