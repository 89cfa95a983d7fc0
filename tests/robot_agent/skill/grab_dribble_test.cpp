// Thesis chapter 4, grab dribbling: Algorithms 4.1-4.9 branch by branch, the dodge directions of
// 4.2.4, the edge criteria of 4.2.5 and their 90-frame re-trigger, the time elapsed action and
// the ball release, and the 3 s rule: no sequence of frames keeps the ball held for 90 frames.
#include <fourlegs/skill/grab_dribble.hpp>

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

namespace fourlegs::skill {
namespace {

using actuation::Actuator;
using actuation::ActuatorOutput;
using actuation::Kick;
using localisation::WorldModel;

constexpr double kW = league::FIELD_WIDTH;
constexpr double kL = league::FIELD_LENGTH;

// A robot in mid-field with the ball under its chin (not visible), nothing else in view.
WorldModel dribble_world(std::uint64_t frame, league::Pose pose = {181.5, 300.0, 90.0}) {
  WorldModel world;
  world.frame = frame;
  world.self.pose = pose;
  world.green_feature_count = 40;
  world.ball.visible = false;
  world.ball.lost_frames = 5;
  world.ball.ever_seen = true;
  world.ball.last_visual_local = {0.0, 19.0};
  world.ball.local = {0.0, 19.0};
  world.ball.gps_valid = true;
  return world;
}

void see_target_goal(WorldModel& world, double gap_left_deg, double gap_right_deg) {
  world.target_goal.visible = true;
  world.target_goal.percept.seen = true;
  world.target_goal.percept.centre_heading_deg = (gap_left_deg + gap_right_deg) / 2.0;
  world.target_goal.percept.best_gap = perception::GoalGap{gap_left_deg, gap_right_deg};
}

void see_own_goal(WorldModel& world, double centre_heading_deg) {
  world.own_goal.visible = true;
  world.own_goal.percept.seen = true;
  world.own_goal.percept.centre_heading_deg = centre_heading_deg;
}

void add_obstacles(WorldModel& world, int count, league::Point at) {
  for (int i = 0; i < count; ++i) {
    perception::ObstaclePoint point;
    point.local = at;
    world.visual_obstacles.push_back(point);
  }
}

// Everything one robot's grab dribble needs.
struct Rig {
  Grabber grabber;
  BallTracker tracker;
  Actuator actuator;
  GrabDribbler dribbler;
  std::uint64_t frame = 1000;
  std::uint64_t grab_start = 0;
  ActuatorOutput out;

  // Algorithm 3.2 from the start to gIsGrabbed: the ball visible in phases 1 and 2, hidden under
  // the chin in phase 3.
  void grab() {
    grab_start = frame;
    for (int counter = 1; counter <= GRAB_COMPLETE_TIME; ++counter) {
      WorldModel world = dribble_world(frame++);
      world.ball.visible = counter < GRAB_CHECK_TIME;
      world.ball.lost_frames = world.ball.visible ? 0 : 1;
      grabber.grab_ball(world, actuator);
      actuator.end_frame();
    }
    ASSERT_TRUE(grabber.is_grabbed());
  }
  DribbleStatus to_goal(WorldModel world, const DribbleInput& input = {}) {
    world.frame = frame++;
    const DribbleStatus status = dribbler.dribble_to_target_goal(world, grabber, tracker, actuator, input);
    out = actuator.end_frame();
    return status;
  }
  DribbleStatus to_dad(WorldModel world, double dad_deg, const DribbleInput& input = {}) {
    world.frame = frame++;
    const DribbleStatus status = dribbler.dribble_to_dad(world, grabber, tracker, actuator, dad_deg, input);
    out = actuator.end_frame();
    return status;
  }
  // Frames since the grab motion started (the grabbing timer is this x 33.3 ms).
  std::uint64_t timer_frames() const { return frame - grab_start; }
};

TEST(Kicks, BallFreeFramesLieInsideTheMotions) {
  for (Kick kick : {Kick::UpennLeft, Kick::UpennRight, Kick::HeadTap, Kick::NubotForward, Kick::SoftTap, Kick::GapKick,
                    Kick::Release}) {
    EXPECT_GT(kick_ball_free_frame(kick), 0);
    EXPECT_LE(kick_ball_free_frame(kick), actuation::kick_duration_frames(kick));
  }
  EXPECT_EQ(kick_ball_free_frame(Kick::Release), 3);
}

// 4.2.5: the criteria edge by edge.
TEST(EdgeCriteria, EachEdgeAndWindow) {
  struct Case {
    league::Pose pose;
    bool goal_visible;
    std::optional<EdgeStep> expected;
  };
  const Case cases[] = {
      {{30, 300, 180}, false, EdgeStep::Back},           // L-edge, 130..230
      {{30, 300, 100}, false, EdgeStep::DiagonalRight},  // L-edge, 80..130, y < 0.8 L
      {{30, 450, 100}, false, EdgeStep::Right},          // ... above 0.8 L: the side step
      {{30, 300, 250}, false, EdgeStep::Left},           // L-edge, 220..280
      {{30, 300, 60}, false, std::nullopt},              // L-edge, facing away from it
      {{340, 300, 20}, false, EdgeStep::Back},           // R-edge, 0..50
      {{340, 300, 330}, false, EdgeStep::Back},          // R-edge, >= 310
      {{340, 300, 280}, false, EdgeStep::Right},         // R-edge, 260..310
      {{340, 300, 75}, false, EdgeStep::DiagonalLeft},   // R-edge, 50..100, y < 0.8 L
      {{340, 450, 75}, false, EdgeStep::Left},           // ... above 0.8 L
      {{181, 30, 270}, false, EdgeStep::Back},           // B-edge, 220..320
      {{181, 30, 190}, false, EdgeStep::Right},          // B-edge, 170..220
      {{181, 30, 340}, false, EdgeStep::Left},           // B-edge, 320..360
      {{181, 30, 5}, false, EdgeStep::Left},             // B-edge, <= 10
      {{181, 520, 90}, false, EdgeStep::Back},           // T-edge, 40..140
      {{181, 520, 90}, true, std::nullopt},              // ... not with the target goal in view
      {{181, 520, 20}, false, EdgeStep::Right},          // T-edge, 0..40
      {{181, 520, 355}, false, EdgeStep::Right},         // T-edge, >= 350
      {{181, 520, 20}, true, std::nullopt},
      {{181, 520, 160}, false, EdgeStep::Left},  // T-edge, 140..190
      {{181, 300, 180}, false, std::nullopt},    // mid-field
      {{60, 300, 180}, false, std::nullopt},     // 60 cm is not "within 60 cm"
  };
  for (const Case& c : cases) {
    EXPECT_EQ(edge_step_criteria(c.pose, c.goal_visible), c.expected)
        << c.pose.x_cm << "," << c.pose.y_cm << " heading " << c.pose.heading_deg;
  }
}

// The purpose of 4.2.5, "moves away from the field edge": every step the criteria choose, at
// every heading, leads away from the edge the robot is near.
TEST(EdgeCriteria, EveryStepMovesAwayFromTheEdge) {
  struct Edge {
    league::Point position;
    league::Point inward;
  };
  const Edge edges[] = {{{30, 250}, {1, 0}}, {{333, 250}, {-1, 0}}, {{181, 30}, {0, 1}}, {{181, 512}, {0, -1}}};
  int steps = 0;
  for (const Edge& edge : edges) {
    for (int heading = 0; heading < 360; ++heading) {
      const league::Pose pose{edge.position.x_cm, edge.position.y_cm, static_cast<double>(heading)};
      const auto step = edge_step_criteria(pose, false);
      if (!step) continue;
      ++steps;
      double forward = 0.0;
      double left = 0.0;
      switch (*step) {
        case EdgeStep::Back: forward = -kBackwardCmS; break;
        case EdgeStep::Left: left = kEdgeSideCmS; break;
        case EdgeStep::Right: left = -kEdgeSideCmS; break;
        case EdgeStep::DiagonalLeft:
          forward = kEdgeDiagonalForwardCmS;
          left = kEdgeSideCmS;
          break;
        case EdgeStep::DiagonalRight:
          forward = kEdgeDiagonalForwardCmS;
          left = -kEdgeSideCmS;
          break;
      }
      const double h = league::deg_to_rad(pose.heading_deg);
      const double gx = forward * std::cos(h) - left * std::sin(h);
      const double gy = forward * std::sin(h) + left * std::cos(h);
      EXPECT_GT(gx * edge.inward.x_cm + gy * edge.inward.y_cm, 0.0)
          << edge_step_name(*step) << " at " << pose.x_cm << "," << pose.y_cm << " heading " << heading;
    }
  }
  EXPECT_GT(steps, 4 * 150);
}

// Algorithm 4.7: 15 frames of stepping, then no new edge step until 90 frames after the last.
TEST(PerformEdge, FifteenFramesThenRetriggeredOnlyAfterNinetyFrames) {
  GrabDribbler dribbler;
  Actuator actuator;
  const league::Pose near_left{30.0, 300.0, 180.0};
  std::uint64_t frame = 100;
  ASSERT_TRUE(dribbler.perform_edge(dribble_world(frame, near_left), actuator));
  EXPECT_EQ(*dribbler.edge_step(), EdgeStep::Back);
  EXPECT_EQ(dribbler.edge_counter(), kEdgeFrames);
  const ActuatorOutput first = actuator.end_frame();
  EXPECT_LT(first.walk.forward, 0.0);
  EXPECT_EQ(first.walk.turn_ccw, 0.0);  // no turn near the edge
  for (int i = 1; i <= kEdgeFrames; ++i) {
    // It keeps stepping back even where the criteria no longer hold.
    EXPECT_TRUE(dribbler.perform_edge(dribble_world(++frame), actuator));
    EXPECT_LT(actuator.end_frame().walk.forward, 0.0);
  }
  EXPECT_EQ(dribbler.edge_counter(), 0);
  const std::uint64_t last = frame;
  EXPECT_EQ(*dribbler.last_edge_frame(), last);
  EXPECT_FALSE(dribbler.perform_edge(dribble_world(last + 1, near_left), actuator));
  EXPECT_FALSE(dribbler.perform_edge(dribble_world(last + kEdgeRetriggerFrames - 1, near_left), actuator));
  EXPECT_TRUE(dribbler.perform_edge(dribble_world(last + kEdgeRetriggerFrames, near_left), actuator));
  actuator.end_frame();
  // Away from every edge nothing triggers.
  GrabDribbler fresh;
  EXPECT_FALSE(fresh.perform_edge(dribble_world(5), actuator));
}

// Algorithm 4.5: the paw sensors.
TEST(PerformDodge, PawSensors) {
  struct Case {
    bool left;
    bool right;
    DodgeDirection expected;
  };
  for (const Case c : {Case{true, true, DodgeDirection::Backward}, Case{true, false, DodgeDirection::Right},
                       Case{false, true, DodgeDirection::Left}}) {
    GrabDribbler dribbler;
    Actuator actuator;
    WorldModel world = dribble_world(10);
    world.body.paw_left = c.left;
    world.body.paw_right = c.right;
    ASSERT_TRUE(dribbler.perform_dodge(world, actuator, false));  // paws need no line-up
    EXPECT_EQ(*dribbler.dodge_direction(), c.expected);
    EXPECT_EQ(dribbler.dodge_counter(), kDodgeFrames);
    const ActuatorOutput out = actuator.end_frame();
    switch (c.expected) {
      case DodgeDirection::Backward: EXPECT_LT(out.walk.forward, 0.0); break;
      case DodgeDirection::Right: EXPECT_LT(out.walk.left, 0.0); break;
      default: EXPECT_GT(out.walk.left, 0.0); break;
    }
  }
  GrabDribbler dribbler;
  Actuator actuator;
  EXPECT_FALSE(dribbler.perform_dodge(dribble_world(10), actuator, true));  // nothing to dodge
}

TEST(PerformDodge, ContinuesInTheSameDirectionForItsDuration) {
  GrabDribbler dribbler;
  Actuator actuator;
  WorldModel world = dribble_world(10);
  world.body.paw_left = true;
  ASSERT_TRUE(dribbler.perform_dodge(world, actuator, true));
  actuator.end_frame();
  for (int i = 1; i <= kDodgeFrames; ++i) {
    WorldModel other = dribble_world(10 + static_cast<std::uint64_t>(i));
    other.body.paw_right = true;  // would say "left" if it were re-evaluated
    ASSERT_TRUE(dribbler.perform_dodge(other, actuator, true));
    EXPECT_LT(actuator.end_frame().walk.left, 0.0) << i;
  }
  EXPECT_EQ(dribbler.dodge_counter(), 0);
  EXPECT_FALSE(dribbler.perform_dodge(dribble_world(30), actuator, true));
}

// Algorithm 4.6: the visual trigger and its directions (4.2.4).
TEST(PerformDodge, VisualObstaclesNeedTheThresholdAndTheLineUp) {
  WorldModel world = dribble_world(10);
  add_obstacles(world, kDodgeObstacleFeatureThreshold, {0.0, 50.0});
  add_obstacles(world, 10, {26.0, 50.0});  // outside the box
  add_obstacles(world, 10, {0.0, 101.0});  // outside the box
  EXPECT_EQ(dodge_box_obstacle_features(world), kDodgeObstacleFeatureThreshold);
  GrabDribbler dribbler;
  Actuator actuator;
  EXPECT_FALSE(dribbler.perform_dodge(world, actuator, true));
  add_obstacles(world, 1, {25.0, 20.0});  // on the box's corner: inside
  EXPECT_FALSE(dribbler.perform_dodge(world, actuator, false));
  EXPECT_TRUE(dribbler.perform_dodge(world, actuator, true));
  EXPECT_EQ(dribbler.dodge_counter(), kDodgeFrames);
}

TEST(PerformDodge, VisualDirections) {
  WorldModel gap_left = dribble_world(1);
  see_target_goal(gap_left, 30.0, 5.0);
  EXPECT_EQ(visual_dodge_direction(gap_left), DodgeDirection::ForwardLeft);
  WorldModel gap_right = dribble_world(1);
  see_target_goal(gap_right, 10.0, -25.0);
  EXPECT_EQ(visual_dodge_direction(gap_right), DodgeDirection::ForwardRight);
  // No gap: by the half and the side of the field.
  EXPECT_EQ(visual_dodge_direction(dribble_world(1, {100, 400, 90})), DodgeDirection::ForwardRight);
  EXPECT_EQ(visual_dodge_direction(dribble_world(1, {300, 400, 90})), DodgeDirection::ForwardLeft);
  EXPECT_EQ(visual_dodge_direction(dribble_world(1, {100, 100, 90})), DodgeDirection::ForwardLeft);
  EXPECT_EQ(visual_dodge_direction(dribble_world(1, {300, 100, 90})), DodgeDirection::ForwardRight);
  WorldModel goal_without_gap = dribble_world(1, {100, 400, 90});
  see_target_goal(goal_without_gap, 30.0, 5.0);
  goal_without_gap.target_goal.percept.best_gap.reset();
  EXPECT_EQ(visual_dodge_direction(goal_without_gap), DodgeDirection::ForwardRight);
}

TEST(GapAim, LinedUpToTheBestGap) {
  WorldModel world = dribble_world(1);
  EXPECT_FALSE(lined_up_to_best_gap(world));
  see_target_goal(world, 10.0, -10.0);
  EXPECT_TRUE(lined_up_to_best_gap(world));
  see_target_goal(world, 2.0, -10.0);  // the heading too near the gap's edge
  EXPECT_FALSE(lined_up_to_best_gap(world));
  see_target_goal(world, 1.0, -0.5);  // a narrow gap: a quarter of its width as margin
  EXPECT_TRUE(lined_up_to_best_gap(world));
  see_target_goal(world, 30.0, 10.0);
  EXPECT_FALSE(lined_up_to_best_gap(world));
}

// Algorithms 4.8 and 4.9: the decision tree.
TEST(TimeElapsedAction, OffensiveChoices) {
  WorldModel world = dribble_world(1);
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::Release);
  see_target_goal(world, 8.0, -8.0);
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::HeadTap);
  see_target_goal(world, 60.0, 40.0);  // gap heading 50: on the left
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::UpennRight);
  see_target_goal(world, -40.0, -60.0);
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::UpennLeft);
  see_target_goal(world, 40.0, 20.0);  // 30: neither lined up nor far to the side
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::Release);
  see_target_goal(world, 50.0, 40.0);  // 45 exactly
  EXPECT_EQ(select_time_elapsed_action(world, TimeElapsedArgument::Offensive), TimeElapsedAction::UpennRight);
}

TEST(TimeElapsedAction, MiddleAndDefensiveChoices) {
  for (TimeElapsedArgument argument : {TimeElapsedArgument::Middle, TimeElapsedArgument::Defensive}) {
    const bool middle = argument == TimeElapsedArgument::Middle;
    WorldModel world = dribble_world(1);
    EXPECT_EQ(select_time_elapsed_action(world, argument),
              middle ? TimeElapsedAction::Release : TimeElapsedAction::NubotKick);
    // Obstacles either side of a clear lane straight ahead.
    add_obstacles(world, 3, {-30.0, 60.0});
    add_obstacles(world, 3, {30.0, 60.0});
    EXPECT_TRUE(obstacles_in_front_with_gap(world));
    EXPECT_EQ(select_time_elapsed_action(world, argument), TimeElapsedAction::GapKick);
    see_own_goal(world, 20.0);
    EXPECT_EQ(select_time_elapsed_action(world, argument), TimeElapsedAction::AvoidOwnGoal);
  }
  WorldModel blocked = dribble_world(1);
  add_obstacles(blocked, 3, {-30.0, 60.0});
  add_obstacles(blocked, 3, {30.0, 60.0});
  add_obstacles(blocked, 1, {0.0, 80.0});  // in the lane
  EXPECT_FALSE(obstacles_in_front_with_gap(blocked));
  WorldModel few = dribble_world(1);
  add_obstacles(few, 2, {-30.0, 60.0});
  add_obstacles(few, 2, {30.0, 60.0});
  EXPECT_FALSE(obstacles_in_front_with_gap(few));  // not "obstacles in front"
  EXPECT_EQ(select_time_elapsed_action(dribble_world(1), TimeElapsedArgument::Release), TimeElapsedAction::Release);
}

// Algorithm 4.2: MIN_GAP_AIM lined-up frames, not necessarily consecutive, at a step boundary.
TEST(PerformToTargetGoal, ShootsAfterMinGapAimLinedUpFrames) {
  Rig rig;
  rig.grab();
  DribbleInput completed;
  completed.step_completed = true;
  WorldModel lined = dribble_world(0);
  see_target_goal(lined, 10.0, -10.0);
  WorldModel off = dribble_world(0);
  see_target_goal(off, 30.0, 10.0);
  EXPECT_EQ(rig.to_goal(lined, completed), DribbleStatus::Dribbling);
  EXPECT_EQ(rig.to_goal(off, completed), DribbleStatus::Dribbling);
  EXPECT_GT(rig.out.walk.turn_ccw, 0.0);  // dribbles to line up with the gap on the left
  EXPECT_GT(rig.out.walk.forward, 0.0);
  EXPECT_EQ(rig.out.walk.walk_type, actuation::WalkType::GrabDribble);
  EXPECT_EQ(rig.to_goal(lined, completed), DribbleStatus::Dribbling);
  EXPECT_EQ(rig.dribbler.gap_aim_counter(), 2);
  DribbleInput mid_step;
  mid_step.step_completed = false;
  EXPECT_EQ(rig.to_goal(lined, mid_step), DribbleStatus::Dribbling);  // 3 lined-up frames, but mid-step
  EXPECT_EQ(rig.to_goal(lined, completed), DribbleStatus::ActionRunning);
  EXPECT_EQ(rig.out.kick, Kick::HeadTap);
  EXPECT_TRUE(rig.dribbler.force_time_elapsed_action());
}

// 4.4.1, Table 4.1: the turn-only line-up (an option of the same dribbler) grab turns on the spot
// at the full turn step towards the gap, however near it is, and shoots the same way once lined up.
TEST(PerformToTargetGoal, TheTurnOnlyLineUpGrabTurnsOnTheSpotAtFullTurn) {
  DribbleOptions options;
  options.line_up = LineUp::TurnOnly;
  Rig rig;
  rig.dribbler = GrabDribbler(options);
  EXPECT_EQ(rig.dribbler.options().line_up, LineUp::TurnOnly);
  rig.grab();
  DribbleInput completed;
  completed.step_completed = true;
  WorldModel near_left = dribble_world(0);
  see_target_goal(near_left, 12.0, 4.0);  // the gap's centre 8 degrees to the left
  EXPECT_EQ(rig.to_goal(near_left, completed), DribbleStatus::Dribbling);
  EXPECT_EQ(rig.out.walk.forward, 0.0);
  EXPECT_EQ(rig.out.walk.left, 0.0);
  EXPECT_EQ(rig.out.walk.walk_type, actuation::WalkType::GrabDribble);
  const double full_turn = rig.out.walk.turn_ccw;
  EXPECT_GT(full_turn, 0.0);
  WorldModel far_right = dribble_world(0);
  see_target_goal(far_right, -30.0, -40.0);
  rig.to_goal(far_right, completed);
  EXPECT_EQ(rig.out.walk.forward, 0.0);
  EXPECT_DOUBLE_EQ(rig.out.walk.turn_ccw, -full_turn);  // the same speed, the other way
  // The dribble line-up of the same situation walks forward and turns less for a near gap.
  Rig dribble;
  dribble.grab();
  dribble.to_goal(near_left, completed);
  EXPECT_GT(dribble.out.walk.forward, 0.0);
  EXPECT_LT(dribble.out.walk.turn_ccw, full_turn);
  // Lined up: the head tap, as with the dribble.
  Rig lined;
  lined.dribbler = GrabDribbler(options);
  lined.grab();
  WorldModel ahead = dribble_world(0);
  see_target_goal(ahead, 10.0, -10.0);
  for (int i = 0; i < MIN_GAP_AIM - 1; ++i) EXPECT_EQ(lined.to_goal(ahead, completed), DribbleStatus::Dribbling);
  EXPECT_EQ(lined.to_goal(ahead, completed), DribbleStatus::ActionRunning);
  EXPECT_EQ(lined.out.kick, Kick::HeadTap);
}

TEST(PerformToTargetGoal, MinTimeToDribbleUnlessTurnedRecently) {
  // The goal out of sight and not seen: turn towards the GPS target goal (straight ahead here,
  // so no turn), and at MIN_TIME_TO_DRIBBLE the OFFENSIVE action, a release without the goal.
  Rig rig;
  rig.grab();
  while (rig.timer_frames() < 57) {  // 57 frames = 1900 ms
    ASSERT_EQ(rig.to_goal(dribble_world(0)), DribbleStatus::Dribbling) << rig.timer_frames();
  }
  EXPECT_EQ(rig.to_goal(dribble_world(0)), DribbleStatus::ActionRunning);
  EXPECT_EQ(rig.out.kick, Kick::Release);
  EXPECT_EQ(*rig.dribbler.chosen_action(), TimeElapsedAction::Release);

  // Turning with the ball (the gap far to the left) holds it until MAX_TIME_TO_DRIBBLE.
  Rig turning;
  turning.grab();
  WorldModel gap_left = dribble_world(0);
  see_target_goal(gap_left, 50.0, 30.0);
  while (turning.timer_frames() < 90) {  // 90 frames = 3000 ms
    ASSERT_EQ(turning.to_goal(gap_left), DribbleStatus::Dribbling) << turning.timer_frames();
    EXPECT_GT(turning.out.walk.turn_ccw, 0.0);
  }
  EXPECT_EQ(turning.to_goal(gap_left), DribbleStatus::ActionRunning);
  EXPECT_EQ(turning.out.kick, Kick::Release);
}

TEST(PerformToTargetGoal, GoalSeenRecentlyDribblesStraightElseTurnsToTheGpsGoal) {
  Rig rig;
  rig.grab();
  WorldModel seen = dribble_world(0, {100.0, 300.0, 90.0});
  see_target_goal(seen, 30.0, 10.0);
  rig.to_goal(seen);
  const std::uint64_t seen_frame = rig.frame - 1;
  const WorldModel unseen = dribble_world(0, {100.0, 300.0, 90.0});
  while (rig.frame <= seen_frame + kTargetGoalRecentFrames) {
    rig.to_goal(unseen);
    EXPECT_GT(rig.out.walk.forward, 0.0);
    EXPECT_EQ(rig.out.walk.turn_ccw, 0.0);
  }
  rig.to_goal(unseen);  // 16 frames since: turn to the goal on the right
  EXPECT_EQ(rig.out.walk.forward, 0.0);
  EXPECT_LT(rig.out.walk.turn_ccw, 0.0);
}

TEST(PerformToTargetGoal, EdgeAndDodgeComeFirst) {
  Rig rig;
  rig.grab();
  rig.to_goal(dribble_world(0, {30.0, 300.0, 180.0}));  // near the left edge, facing it
  EXPECT_EQ(*rig.dribbler.edge_step(), EdgeStep::Back);
  EXPECT_LT(rig.out.walk.forward, 0.0);
  EXPECT_EQ(rig.dribbler.edge_counter(), kEdgeFrames);
  rig.to_goal(dribble_world(0));
  EXPECT_EQ(rig.dribbler.edge_counter(), kEdgeFrames - 1);

  Rig dodging;
  dodging.grab();
  WorldModel blocked = dribble_world(0);
  see_target_goal(blocked, 30.0, 5.0);  // not lined up, but within 20 degrees
  add_obstacles(blocked, 6, {0.0, 40.0});
  dodging.to_goal(blocked);
  EXPECT_EQ(*dodging.dribbler.dodge_direction(), DodgeDirection::ForwardLeft);
  EXPECT_GT(dodging.out.walk.left, 0.0);
  // A gap far to the side: not lined up with it, no visual dodge.
  Rig aside;
  aside.grab();
  WorldModel wide = dribble_world(0);
  see_target_goal(wide, 60.0, 40.0);
  add_obstacles(wide, 6, {0.0, 40.0});
  aside.to_goal(wide);
  EXPECT_FALSE(aside.dribbler.dodge_direction());
}

// Algorithms 4.3 and 4.4.
TEST(PerformToDad, SwitchesToTargetGoalInTheOffensivePart) {
  Rig rig;
  rig.grab();
  WorldModel world = dribble_world(0, {181.5, kL * 0.6 + 1.0, 90.0});
  see_target_goal(world, 30.0, 10.0);
  rig.to_dad(world, 90.0);
  EXPECT_TRUE(rig.dribbler.force_to_target_goal());
  EXPECT_GT(rig.out.walk.turn_ccw, 0.0);  // lining up with the gap, not the DAD (straight ahead)
  // Once switched it stays, even back in the middle with the goal out of sight.
  rig.to_dad(dribble_world(0, {100.0, 300.0, 90.0}), 90.0);
  EXPECT_EQ(rig.out.walk.turn_ccw, 0.0);  // PerformToTargetGoal: goal seen recently, straight
  Rig below;
  below.grab();
  WorldModel at_06 = dribble_world(0, {181.5, kL * 0.6, 90.0});
  see_target_goal(at_06, 30.0, 10.0);
  below.to_dad(at_06, 90.0);
  EXPECT_FALSE(below.dribbler.force_to_target_goal());
}

TEST(PerformToDad, DribblesTowardsTheDad) {
  Rig rig;
  rig.grab();
  rig.to_dad(dribble_world(0), 120.0);
  EXPECT_GT(rig.out.walk.turn_ccw, 0.0);
  EXPECT_GT(rig.out.walk.forward, 0.0);
  rig.to_dad(dribble_world(0), 30.0);
  EXPECT_LT(rig.out.walk.turn_ccw, 0.0);
}

TEST(PerformToDad, LinedUpAtMinTimeDefensiveOrMiddle) {
  struct Case {
    double y_cm;
    bool own_goal;
    Kick expected;
  };
  for (const Case c : {Case{kL * 0.4 - 1.0, false, Kick::NubotForward}, Case{kL * 0.4, false, Kick::Release},
                       Case{kL * 0.4 - 1.0, true, Kick::None}}) {
    Rig rig;
    rig.grab();
    WorldModel world = dribble_world(0, {181.5, c.y_cm, 92.0});
    if (c.own_goal) see_own_goal(world, 100.0);
    while (rig.timer_frames() < 57) ASSERT_EQ(rig.to_dad(world, 90.0), DribbleStatus::Dribbling);
    EXPECT_EQ(rig.to_dad(world, 90.0), DribbleStatus::ActionRunning);
    EXPECT_EQ(rig.out.kick, c.expected);
    if (c.own_goal) {
      EXPECT_EQ(*rig.dribbler.chosen_action(), TimeElapsedAction::AvoidOwnGoal);
      EXPECT_LT(rig.out.walk.turn_ccw, 0.0);  // the own goal on the left: turn clockwise, away
    }
  }
  // Not lined up (6 degrees off): no action at MIN_TIME_TO_DRIBBLE, the release at MAX.
  Rig off;
  off.grab();
  const WorldModel world = dribble_world(0, {181.5, 100.0, 96.0});
  while (off.timer_frames() < 90) ASSERT_EQ(off.to_dad(world, 90.0), DribbleStatus::Dribbling);
  EXPECT_EQ(off.to_dad(world, 90.0), DribbleStatus::ActionRunning);
  EXPECT_EQ(off.out.kick, Kick::Release);
}

// Algorithm 4.8 line 1-4 and 4.2.7: the action runs to its end, then the grab status is reset
// and the tracker follows the kicked ball.
TEST(TimeElapsedAction, RunsToTheBallReleaseThenResetsTheGrab) {
  Rig rig;
  rig.grab();
  WorldModel lined = dribble_world(0);
  see_target_goal(lined, 10.0, -10.0);
  DribbleInput completed;
  completed.step_completed = true;
  for (int i = 0; i < MIN_GAP_AIM - 1; ++i) rig.to_goal(lined, completed);
  ASSERT_EQ(rig.to_goal(lined, completed), DribbleStatus::ActionRunning);
  ASSERT_EQ(rig.out.kick, Kick::HeadTap);
  const std::uint64_t sent = *rig.dribbler.kick_sent_frame();
  // The motion keeps the ball until its free frame; nothing else is started meanwhile.
  while (rig.frame < sent + static_cast<std::uint64_t>(kick_ball_free_frame(Kick::HeadTap))) {
    ASSERT_EQ(rig.to_goal(lined, completed), DribbleStatus::ActionRunning);
    EXPECT_EQ(rig.out.kick, Kick::None);
    EXPECT_TRUE(rig.grabber.is_grabbed());
  }
  EXPECT_EQ(rig.to_goal(lined, completed), DribbleStatus::BallReleased);
  EXPECT_FALSE(rig.grabber.is_grabbed());
  EXPECT_EQ(rig.to_goal(lined, completed), DribbleStatus::NotGrabbed);
  // The tracker takes the follow hint when it next misses the ball.
  Actuator actuator;
  WorldModel lost = dribble_world(rig.frame, {181.5, 300.0, 90.0});
  lost.ball.lost_frames = 1;
  EXPECT_EQ(rig.tracker.perform_track_and_find_ball(lost, actuator).action, FindAction::ActionHintFollow);
}

TEST(TimeElapsedAction, AvoidOwnGoalTurnsThenReleases) {
  Rig rig;
  rig.grab();
  WorldModel world = dribble_world(0, {181.5, 100.0, 90.0});
  see_own_goal(world, -30.0);  // on the right: turn anticlockwise
  while (rig.timer_frames() < 57) rig.to_dad(world, 90.0);
  ASSERT_EQ(rig.to_dad(world, 90.0), DribbleStatus::ActionRunning);
  const std::uint64_t start = rig.frame - 1;
  ASSERT_EQ(*rig.dribbler.chosen_action(), TimeElapsedAction::AvoidOwnGoal);
  while (rig.frame < start + kAvoidOwnGoalFrames) {
    rig.to_dad(world, 90.0);
    EXPECT_GT(rig.out.walk.turn_ccw, 0.0);
    EXPECT_EQ(rig.out.kick, Kick::None);
  }
  rig.to_dad(world, 90.0);
  EXPECT_EQ(rig.out.kick, Kick::Release);
}

// A ball seen away from the chin has slipped out; after a grab turn the tracker spins for it.
TEST(SlippedBall, SeenAwayFromTheChinEndsTheGrab) {
  for (bool turning : {false, true}) {
    Rig rig;
    rig.grab();
    WorldModel world = dribble_world(0);
    if (turning) see_target_goal(world, 50.0, 30.0);  // dribbling with a turn
    rig.to_goal(world);
    WorldModel slipped = world;
    slipped.ball.visible = true;
    slipped.ball.lost_frames = 0;
    slipped.ball.last_visual.local = {-30.0, 40.0};
    EXPECT_EQ(rig.to_goal(slipped), DribbleStatus::Dribbling);  // one frame is not enough
    EXPECT_EQ(rig.to_goal(slipped), DribbleStatus::BallSlipped);
    EXPECT_FALSE(rig.grabber.is_grabbed());
    Actuator actuator;
    WorldModel lost = dribble_world(rig.frame);
    lost.ball.lost_frames = 1;
    EXPECT_EQ(rig.tracker.perform_track_and_find_ball(lost, actuator).action,
              turning ? FindAction::ActionHintSpin : FindAction::LastVisual);
  }
  // A ball seen right under the chin (a bad head angle) does not end the grab.
  Rig rig;
  rig.grab();
  WorldModel near = dribble_world(0);
  near.ball.visible = true;
  near.ball.lost_frames = 0;
  near.ball.last_visual.local = {0.0, 20.0};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(rig.to_goal(near), DribbleStatus::Dribbling);
}

// A ball-out signal while grabbed: the referee has taken the ball away, so the grab ends. A
// signal already running when the grab began does not end it.
TEST(BallOut, ANewSignalEndsTheGrab) {
  Rig rig;
  rig.grab();
  WorldModel world = dribble_world(0);
  world.game.heard = true;
  EXPECT_EQ(rig.to_goal(world), DribbleStatus::Dribbling);
  WorldModel out = world;
  out.game.drop_in_by_own_team = true;
  out.game.drop_in_time_s = 0;
  EXPECT_EQ(rig.to_goal(out), DribbleStatus::BallOut);
  EXPECT_FALSE(rig.grabber.is_grabbed());
  EXPECT_EQ(skill::dribble_status_name(DribbleStatus::BallOut), "ball out");

  // The ball out 4 s ago, then grabbed at its throw-in point: dribbled as any other.
  Rig later;
  WorldModel placed = dribble_world(0);
  placed.game.heard = true;
  placed.game.drop_in_by_own_team = false;
  placed.game.drop_in_time_s = 4;
  later.dribbler.observe(placed);
  later.grab();
  placed.game.drop_in_time_s = 5;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(later.to_goal(placed), DribbleStatus::Dribbling);
  // Another ball out while it holds the ball (the drop-in time starts again): the grab ends.
  placed.game.drop_in_time_s = 0;
  EXPECT_EQ(later.to_goal(placed), DribbleStatus::BallOut);
}

// The 3 s rule under the worst cases: a dodge re-triggered by the paws every frame, an edge
// step started at the last moment, AVOID_OWN_GOAL chosen late, a shot lined up late.
struct HoldResult {
  bool released = false;
  std::uint64_t held_frames = 0;
};

HoldResult hold_until_released(Rig& rig, const std::function<WorldModel(std::uint64_t)>& world_at,
                               const std::function<std::optional<double>(std::uint64_t)>& dad_at,
                               const std::function<DribbleInput(std::uint64_t)>& input_at) {
  HoldResult result;
  const std::uint64_t closure = *rig.grabber.closure_frame();
  for (int i = 0; i < 300 && rig.grabber.is_grabbed(); ++i) {
    const std::uint64_t t = rig.timer_frames();
    const auto dad = dad_at(t);
    const DribbleStatus status =
        dad ? rig.to_dad(world_at(t), *dad, input_at(t)) : rig.to_goal(world_at(t), input_at(t));
    if (status == DribbleStatus::BallReleased) {
      result.released = true;
      result.held_frames = *rig.dribbler.ball_free_frame() - closure;
    }
  }
  return result;
}

TEST(BallHolding, WorstCasesReleaseInTime) {
  const auto no_dad = [](std::uint64_t) -> std::optional<double> { return std::nullopt; };
  const auto no_input = [](std::uint64_t) { return DribbleInput{}; };
  {
    Rig rig;  // turning with the ball, then a paw dodge at 2.8 s that runs past MAX_TIME_TO_DRIBBLE
    rig.grab();
    const HoldResult r = hold_until_released(
        rig,
        [](std::uint64_t t) {
          WorldModel w = dribble_world(0);
          see_target_goal(w, 50.0, 30.0);
          w.body.paw_left = t >= 85;
          return w;
        },
        no_dad, no_input);
    EXPECT_TRUE(r.released);
    EXPECT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames));
    EXPECT_GT(rig.dribbler.holding_guard_releases(), 0u);
  }
  {
    Rig rig;  // turning with the ball, then an edge step at 2.9 s
    rig.grab();
    const std::uint64_t guard_before = rig.dribbler.holding_guard_releases();
    const HoldResult r = hold_until_released(
        rig,
        [](std::uint64_t t) {
          WorldModel w = dribble_world(0, t < 87 ? league::Pose{181.5, 300.0, 90.0} : league::Pose{30, 300, 180});
          see_target_goal(w, 50.0, 30.0);
          return w;
        },
        no_dad, no_input);
    EXPECT_TRUE(r.released);
    EXPECT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames));
    EXPECT_GT(rig.dribbler.holding_guard_releases(), guard_before);
  }
  {
    Rig rig;  // lined up with the DAD only at 2.95 s, with the own goal in view: AVOID_OWN_GOAL late
    rig.grab();
    const HoldResult r = hold_until_released(
        rig,
        [](std::uint64_t t) {
          WorldModel w = dribble_world(0, {181.5, 100.0, t < 88 ? 120.0 : 90.0});
          see_own_goal(w, 20.0);
          return w;
        },
        [](std::uint64_t) -> std::optional<double> { return 90.0; }, no_input);
    EXPECT_TRUE(r.released);
    EXPECT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames));
  }
  {
    Rig rig;  // turning with the ball, lined up with the gap at the very end: the head tap would be late
    rig.grab();
    const HoldResult r = hold_until_released(
        rig,
        [](std::uint64_t t) {
          WorldModel w = dribble_world(0);
          if (t < 85) {
            see_target_goal(w, 50.0, 30.0);
          } else {
            see_target_goal(w, 10.0, -10.0);
          }
          return w;
        },
        no_dad,
        [](std::uint64_t) {
          DribbleInput in;
          in.step_completed = true;
          return in;
        });
    EXPECT_TRUE(r.released);
    EXPECT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames));
  }
}

// No sequence of frames keeps the ball held for 90 frames: random worlds every frame.
TEST(BallHolding, NoRandomSequenceHoldsTheBallNinetyFrames) {
  std::mt19937 rng(20050713);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kSequences = 3000;
  std::uint64_t longest = 0;
  std::uint64_t guard_releases = 0;
  for (int sequence = 0; sequence < kSequences; ++sequence) {
    Rig rig;
    rig.grab();
    const bool to_dad = unit(rng) < 0.5;
    const double dad_deg = 360.0 * unit(rng);
    const auto world_at = [&](std::uint64_t) {
      WorldModel w = dribble_world(0, {kW * unit(rng), kL * unit(rng), 360.0 * unit(rng)});
      if (unit(rng) < 0.5) {
        const double centre = 120.0 * unit(rng) - 60.0;
        const double width = 30.0 * unit(rng);
        see_target_goal(w, centre + width / 2.0, centre - width / 2.0);
        if (unit(rng) < 0.2) w.target_goal.percept.best_gap.reset();
      }
      if (unit(rng) < 0.3) see_own_goal(w, 180.0 * unit(rng) - 90.0);
      const int obstacles = static_cast<int>(10.0 * unit(rng));
      for (int i = 0; i < obstacles; ++i) add_obstacles(w, 1, {120.0 * unit(rng) - 60.0, 120.0 * unit(rng)});
      w.body.paw_left = unit(rng) < 0.1;
      w.body.paw_right = unit(rng) < 0.1;
      return w;
    };
    const auto dad_at = [&](std::uint64_t) -> std::optional<double> {
      if (!to_dad) return std::nullopt;
      return unit(rng) < 0.8 ? dad_deg : 360.0 * unit(rng);
    };
    const auto input_at = [&](std::uint64_t) {
      DribbleInput in;
      if (unit(rng) < 0.5) in.step_completed = unit(rng) < 0.5;
      return in;
    };
    const HoldResult r = hold_until_released(rig, world_at, dad_at, input_at);
    ASSERT_TRUE(r.released) << "sequence " << sequence;
    ASSERT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames)) << "sequence " << sequence;
    longest = std::max(longest, r.held_frames);
    guard_releases += rig.dribbler.holding_guard_releases();
  }
  std::printf("[ measured ] %d random grabs: longest hold %llu frames (limit %d); 3 s guard releases %llu\n",
              kSequences, static_cast<unsigned long long>(longest), kBallHoldingLimitFrames,
              static_cast<unsigned long long>(guard_releases));
}

TEST(BallHolding, NonFiniteWorldsStillReleaseInTime) {
  Rig rig;
  rig.grab();
  const double nan = std::nan("");
  WorldModel world = dribble_world(0, {nan, nan, nan});
  add_obstacles(world, 6, {nan, 40.0});
  const HoldResult r = hold_until_released(
      rig, [&](std::uint64_t) { return world; }, [&](std::uint64_t) -> std::optional<double> { return nan; },
      [](std::uint64_t) { return DribbleInput{}; });
  EXPECT_TRUE(r.released);
  EXPECT_LT(r.held_frames, static_cast<std::uint64_t>(kBallHoldingLimitFrames));
  EXPECT_GT(rig.actuator.rejected_walks(), 0u);  // the non-finite walks were refused and counted
}

TEST(Names, Everything) {
  EXPECT_EQ(time_elapsed_action_name(TimeElapsedAction::AvoidOwnGoal), "AVOID_OWN_GOAL");
  EXPECT_EQ(dodge_direction_name(DodgeDirection::ForwardLeft), "forward left");
  EXPECT_EQ(edge_step_name(EdgeStep::DiagonalRight), "diagonal right");
  EXPECT_EQ(dribble_status_name(DribbleStatus::BallReleased), "ball released");
}

}  // namespace
}  // namespace fourlegs::skill
