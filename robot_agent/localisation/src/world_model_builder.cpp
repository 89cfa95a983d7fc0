#include "fourlegs/localisation/world_model_builder.hpp"

#include <fourlegs/league/angles.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace fourlegs::localisation {

namespace {

// Hypotheses seeded at the return poses when a penalty ends: the referee puts the robot down
// by hand, within a few tens of centimetres of the spot and roughly facing the target goal.
constexpr double kReturnPositionSigmaCm = 25.0;
constexpr double kReturnHeadingSigmaDeg = 15.0;
// A gap of more frames than this (a stalled process) is treated as this many: past it the
// predictions mean nothing anyway.
constexpr int kMaxFrameGap = 30;

bool finite(double value) { return std::isfinite(value); }
bool finite(league::Point p) { return finite(p.x_cm) && finite(p.y_cm); }

perception::GoalColour goal_colour(league::Colour colour) {
  return colour == league::Colour::Blue ? perception::GoalColour::Blue : perception::GoalColour::Yellow;
}

// A local point after the robot moved by `step`: the robot frame is the team frame of a robot
// at the origin facing +y, so the league's transforms do the rest.
league::Point move_by_odometry(league::Point local, const OdometryStep& step) {
  const league::Pose before{0.0, 0.0, 90.0};
  return league::global_to_local(apply_odometry(before, step), local);
}

// A global direction (velocity) in the robot's axes.
league::Point rotate_into_robot(league::Point global_vector, double heading_deg) {
  return league::global_to_local(league::Pose{0.0, 0.0, heading_deg}, global_vector);
}

}  // namespace

WorldModelBuilder::WorldModelBuilder(league::Team team, int player) : team_(team), player_(player), self_(team) {
  model_.team = static_cast<int>(team);
  model_.player = player;
}

void WorldModelBuilder::reset_pose(const league::Pose& pose, double position_sigma_cm, double heading_sigma_deg) {
  self_.reset(pose, position_sigma_cm, heading_sigma_deg);
}

void WorldModelBuilder::reject(const std::string& what) {
  ++model_.rejected_inputs;
  model_.last_rejected_input = what;
}

bool WorldModelBuilder::percepts_finite(perception::Percepts& percepts) {
  const std::string frame = "frame " + std::to_string(percepts.frame) + ": ";
  const std::uint64_t before = model_.rejected_inputs;
  std::erase_if(percepts.beacons, [&](const perception::BeaconPercept& beacon) {
    if (beacon.beacon_index < 0 || beacon.beacon_index >= static_cast<int>(league::kBeaconsWorld.size())) {
      reject(frame + "beacon_index " + std::to_string(beacon.beacon_index) +
             " is not 0..3; perception must index league::kBeaconsWorld");
      return true;
    }
    if (!finite(beacon.distance_cm) || !finite(beacon.heading_deg) || beacon.distance_cm <= 0.0) {
      reject(frame + "beacon " + std::to_string(beacon.beacon_index) +
             " has a distance or heading that is not a finite positive number; the percept was ignored");
      return true;
    }
    return false;
  });
  for (perception::GoalPercept* goal : {&percepts.blue_goal, &percepts.yellow_goal}) {
    if (goal->seen && !(finite(goal->distance_cm) && finite(goal->centre_heading_deg) &&
                        finite(goal->left_edge_heading_deg) && finite(goal->right_edge_heading_deg))) {
      reject(frame + "goal percept has a distance or edge heading that is not finite; the goal was ignored");
      goal->seen = false;
    }
  }
  if (percepts.ball.seen &&
      !(finite(percepts.ball.local) && finite(percepts.ball.distance_cm) && finite(percepts.ball.heading_deg))) {
    reject(frame + "ball percept has a position, distance or heading that is not finite; the ball was ignored");
    percepts.ball.seen = false;
  }
  std::erase_if(percepts.obstacles, [&](const perception::ObstaclePoint& point) {
    if (finite(point.local)) return false;
    reject(frame + "obstacle point is not finite; it was ignored");
    return true;
  });
  std::erase_if(percepts.field_line_points, [&](const perception::FieldLinePoint& point) {
    if (finite(point.local)) return false;
    reject(frame + "field line point is not finite; it was ignored");
    return true;
  });
  if (percepts.green_feature_count < 0) {
    reject(frame + "green_feature_count " + std::to_string(percepts.green_feature_count) + " is negative; 0 was used");
    percepts.green_feature_count = 0;
  }
  return model_.rejected_inputs == before;
}

const WorldModel& WorldModelBuilder::update(const perception::Percepts& input, const BodySensors& body,
                                            const std::vector<TeammateReport>& new_reports, const GameInfo& game) {
  int frames = 1;
  if (!first_frame_ && input.frame > last_frame_) {
    frames = static_cast<int>(std::min<std::uint64_t>(input.frame - last_frame_, kMaxFrameGap));
  }
  first_frame_ = false;
  last_frame_ = std::max(last_frame_, input.frame);
  model_.frame = input.frame;

  model_.body = body;
  OdometryStep step{body.odometry_forward_cm, body.odometry_left_cm, body.odometry_turn_ccw_deg};
  if (!(finite(step.forward_cm) && finite(step.left_cm) && finite(step.turn_ccw_deg))) {
    reject("frame " + std::to_string(input.frame) + ": odometry is not finite; this frame's motion was taken as none");
    step = {};
    model_.body.odometry_forward_cm = model_.body.odometry_left_cm = model_.body.odometry_turn_ccw_deg = 0.0;
  }

  model_.game = game;
  if (was_penalised_ && !game.penalised) {
    // The penalty is over: the referee has put the robot down at a return pose (reference:
    // game_controller's kReturnPoseTeamFrame), whatever odometry said while it was carried.
    self_.seed_at({kPenaltyReturnPoses.begin(), kPenaltyReturnPoses.end()}, kReturnPositionSigmaCm,
                  kReturnHeadingSigmaDeg);
    gps_obstacles_.clear();
  }
  was_penalised_ = game.penalised;

  perception::Percepts percepts = input;
  if (percepts.image_valid) percepts_finite(percepts);

  self_.predict(discount_blocked_motion(step, body.rear_leg_effort, body.turn_effort, body.paw_left || body.paw_right));
  if (percepts.image_valid) self_.update(percepts, percepts.frame);
  SelfEstimate& self = model_.self;
  self.pose = self_.best_pose();
  self.position_variance_cm2 = self_.position_variance_cm2();
  self.heading_variance_deg2 = self_.heading_variance_deg2();
  self.hypotheses = static_cast<int>(self_.hypotheses().size());
  self.best_weight = self_.best_weight();
  self.disagreement_frames = self_.disagreement_frames();
  self.reseeds = self_.reseeds();
  self.field_line_points_accepted = self_.field_line_points_accepted();

  update_ball(percepts, step, frames);

  gps_obstacles_.decay(frames);
  model_.visual_obstacles.clear();
  if (percepts.image_valid) {
    gps_obstacles_.add(percepts.obstacles, self.pose);
    model_.visual_obstacles = percepts.obstacles;
  }
  model_.gps_obstacles = gps_obstacles_.obstacles();

  const perception::GoalColour own_colour = goal_colour(league::own_goal_colour(team_));
  const perception::GoalPercept& own =
      own_colour == perception::GoalColour::Blue ? percepts.blue_goal : percepts.yellow_goal;
  const perception::GoalPercept& target =
      own_colour == perception::GoalColour::Blue ? percepts.yellow_goal : percepts.blue_goal;
  model_.own_goal = GoalView{percepts.image_valid && own.seen, own};
  model_.target_goal = GoalView{percepts.image_valid && target.seen, target};
  model_.beacons = percepts.image_valid ? percepts.beacons : std::vector<perception::BeaconPercept>{};
  model_.horizon = percepts.image_valid ? percepts.horizon : perception::Horizon{};

  if (percepts.image_valid) {
    // 6.3.2: a ring of the last kGreenAverageFrames vision frames' counts.
    const std::size_t slot = static_cast<std::size_t>(green_frames_ % kGreenAverageFrames);
    if (green_frames_ >= kGreenAverageFrames) green_sum_ -= green_history_[slot];
    green_history_[slot] = percepts.green_feature_count;
    green_sum_ += percepts.green_feature_count;
    ++green_frames_;
    model_.green_feature_count = percepts.green_feature_count;
  }
  const int green_window = std::min(green_frames_, kGreenAverageFrames);
  model_.green_feature_average = green_window > 0 ? static_cast<double>(green_sum_) / green_window : 0.0;

  update_teammates(new_reports);
  update_wireless_ball();
  return model_;
}

void WorldModelBuilder::update_ball(const perception::Percepts& percepts, const OdometryStep& step, int frames) {
  BallEstimate& ball = model_.ball;
  const league::Pose& self = model_.self.pose;
  ball_filter_.predict(frames);
  for (VisualBall& visual : visual_balls_) visual.local = move_by_odometry(visual.local, step);
  if (percepts.image_valid && percepts.ball.seen) {
    ball.visible = true;
    ball.lost_frames = 0;
    ball.ever_seen = true;
    ball.last_visual = percepts.ball;
    ball.last_visual_frame = percepts.frame;
    ball.last_visual_local = percepts.ball.local;
    ball.visual_global = league::local_to_global(self, percepts.ball.local);
    ball_filter_.update(percepts.ball.local, self);
    visual_balls_.push_back({percepts.frame, percepts.ball.local});
    while (visual_balls_.size() > static_cast<std::size_t>(kWeightedVisualBalls)) visual_balls_.pop_front();
  } else if (ball_held_) {
    ball.visible = false;
    ball.lost_frames = 0;
    ball.ever_seen = true;
    ball.last_visual_frame = percepts.frame;
    ball.last_visual_local = {0.0, kHeldBallAheadCm};
    ball.visual_global = league::local_to_global(self, ball.last_visual_local);
  } else {
    ball.visible = false;
    // A ball never seen counts as lost since the start, so the finding routine (2.2.4) moves on
    // from looking at where it was to scanning and spinning.
    ball.lost_frames += frames;
    if (ball.ever_seen) ball.last_visual_local = move_by_odometry(ball.last_visual_local, step);
  }
  ball.outliers_rejected = ball_filter_.outliers_in_a_row();

  // The weighted visual ball: weights 1..n from the oldest to the newest.
  while (!visual_balls_.empty() && visual_balls_.front().frame + kWeightedVisualMaxAgeFrames < percepts.frame) {
    visual_balls_.pop_front();
  }
  ball.weighted_valid = !visual_balls_.empty();
  if (ball.weighted_valid) {
    double sum_x = 0.0;
    double sum_y = 0.0;
    double sum_w = 0.0;
    double weight = 1.0;
    for (const VisualBall& visual : visual_balls_) {
      sum_x += weight * visual.local.x_cm;
      sum_y += weight * visual.local.y_cm;
      sum_w += weight;
      weight += 1.0;
    }
    ball.weighted_local = {sum_x / sum_w, sum_y / sum_w};
    ball.weighted_distance_cm = std::hypot(ball.weighted_local.x_cm, ball.weighted_local.y_cm);
    ball.weighted_heading_deg = league::local_heading_deg(ball.weighted_local);
  }

  ball.gps_valid = ball_filter_.valid();
  if (ball.gps_valid) {
    ball.global = ball_filter_.position();
    ball.local = league::global_to_local(self, ball.global);
    ball.distance_cm = std::hypot(ball.local.x_cm, ball.local.y_cm);
    ball.heading_deg = league::local_heading_deg(ball.local);
    ball.velocity_global_cm_s = ball_filter_.velocity_cm_s();
    ball.velocity_local_cm_s = rotate_into_robot(ball.velocity_global_cm_s, self.heading_deg);
    ball.variance_cm2 = ball_filter_.position_variance_cm2();
  }
}

void WorldModelBuilder::forget_teammate(int player, std::uint64_t frame) {
  if (player < 1 || player > kPlayersPerTeam || player == player_) {
    reject("lost teammate " + std::to_string(player) + ": not a teammate's player number (1 to 4, not this robot)");
    return;
  }
  teammate_table_[static_cast<std::size_t>(player - 1)].reset();
  teammate_lost_frame_[static_cast<std::size_t>(player - 1)] = frame;
  model_.teammates = teammate_table_;
}

void WorldModelBuilder::update_teammates(const std::vector<TeammateReport>& new_reports) {
  for (const TeammateReport& report : new_reports) {
    if (report.player < 1 || report.player > kPlayersPerTeam) {
      reject("team message from player " + std::to_string(report.player) + ": the player number must be 1..4");
      continue;
    }
    if (!(finite(report.pose.x_cm) && finite(report.pose.y_cm) && finite(report.pose.heading_deg) &&
          finite(report.position_variance_cm2) && finite(report.heading_variance_deg2) &&
          finite(report.time_to_reach_ball_ms) &&
          (!report.ball_valid || (finite(report.ball) && finite(report.ball_variance_cm2))))) {
      reject("team message from player " + std::to_string(report.player) +
             ": pose, variance, time or ball is not finite; the message was ignored");
      continue;
    }
    if (report.player == player_) continue;
    const auto& lost_frame = teammate_lost_frame_[static_cast<std::size_t>(report.player - 1)];
    if (lost_frame && report.received_frame <= *lost_frame) continue;  // sent before it was lost
    std::optional<TeammateReport>& slot = teammate_table_[static_cast<std::size_t>(report.player - 1)];
    if (!slot || report.received_frame >= slot->received_frame) slot = report;
  }
  // 7.5 and reference-facts: a teammate's data is valid for kTeammateValidFrames.
  for (std::optional<TeammateReport>& slot : teammate_table_) {
    if (slot && slot->received_frame + kTeammateValidFrames < model_.frame) slot.reset();
  }
  model_.teammates = teammate_table_;
}

void WorldModelBuilder::update_wireless_ball() {
  BallEstimate& ball = model_.ball;
  double sum_inverse = 0.0;
  double sum_x = 0.0;
  double sum_y = 0.0;
  int count = 0;
  for (const std::optional<TeammateReport>& teammate : model_.teammates) {
    if (!teammate || teammate->penalised || !teammate->ball_valid || !(teammate->ball_variance_cm2 > 0.0)) continue;
    const double inverse = 1.0 / teammate->ball_variance_cm2;
    sum_inverse += inverse;
    sum_x += inverse * teammate->ball.x_cm;
    sum_y += inverse * teammate->ball.y_cm;
    ++count;
  }
  ball.wireless_teammates = count;
  ball.wireless_valid = count > 0;
  if (ball.wireless_valid) {
    ball.wireless_global = {sum_x / sum_inverse, sum_y / sum_inverse};
    ball.wireless_variance_cm2 = 1.0 / sum_inverse;
  }
}

}  // namespace fourlegs::localisation
