// The goalie (role/goalie.hpp; the thesis leaves it out): block, clear, or keep its position
// in the box, looking for a lost ball only with moves on the spot.
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/role/goalie.hpp>
#include "player_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fourlegs::player {

namespace {

using league::Point;
using league::Pose;
using localisation::WorldModel;

// The goalie's clear (role::goalie_clear): lined up when it faces the kick's way within this,
// and the ball is ahead of it on that line, within this lateral offset and distance.
constexpr double kGoalieLinedUpHeadingDeg = 25.0;
constexpr double kGoalieLinedUpLateralCm = 8.0;
constexpr double kGoalieLinedUpMaxAheadCm = 45.0;

// The goalie's active localisation (6.2.3 gives it to the attacker; the goalie's is ours). Its
// landmarks are far: facing up the field, a heading error explains their bearings away, and a
// goalie moved 80 cm along its goal line stayed that far off, confidently. So while the ball
// is far and slow it glances at the two beacons of its own half, nearer first, each for
// kLocalisationGlanceFrames, every kLocalisationGlanceEveryFrames: close landmarks, whose distances and
// bearings tell the place apart from the heading. Only with the ball beyond 250 cm: from
// 150 cm a goalie glancing away from a throw-in near its goal kept the ball still for 20 s
// (StallScenario.AfterAThrowInNearTheOpponentsGoalOnTheRight).
constexpr int kLocalisationGlanceFrames = 12;
constexpr std::uint64_t kLocalisationGlanceEveryFrames = 120;
constexpr double kLocalisationGlanceMinBallDistanceCm = 250.0;
constexpr double kLocalisationGlanceMaxBallSpeedCmS = 30.0;
constexpr int kLocalisationGlanceMaxBallLostFrames = 15;
constexpr double kGoalieBeaconLookHeightCm = 20.0;

}  // namespace

bool Player::State::localisation_glance(const WorldModel& model, actuation::Actuator& actuator) {
  const std::uint64_t frame = model.frame;
  const double ball_speed = std::hypot(model.ball.velocity_global_cm_s.x_cm, model.ball.velocity_global_cm_s.y_cm);
  const bool ball_quiet = model.ball.distance_cm >= kLocalisationGlanceMinBallDistanceCm &&
                          ball_speed <= kLocalisationGlanceMaxBallSpeedCmS;
  // A ball that comes on (as the world model still follows it) ends a glance at once.
  if (localisation_glance_frames_left > 0 && !ball_quiet) localisation_glance_frames_left = 0;
  if (localisation_glance_frames_left == 0) {
    const bool due =
        !last_localisation_glance_frame || frame >= *last_localisation_glance_frame + kLocalisationGlanceEveryFrames;
    if (!due || !ball_quiet || model.ball.lost_frames > kLocalisationGlanceMaxBallLostFrames) return false;
    // The own half's two beacons, the nearer first.
    localisation_glance_beacons.clear();
    for (const league::Beacon& beacon : league::beacons_in_team_frame(team)) {
      if (beacon.position.y_cm < league::kFieldLengthCm / 2.0) localisation_glance_beacons.push_back(beacon.position);
    }
    const Point self = self_point(model);
    std::sort(
        localisation_glance_beacons.begin(), localisation_glance_beacons.end(),
        [&](const Point& a, const Point& b) { return league::distance_cm(self, a) < league::distance_cm(self, b); });
    localisation_glance_frames_left = kLocalisationGlanceFrames * static_cast<int>(localisation_glance_beacons.size());
    last_localisation_glance_frame = frame;
    ++localisation_glances;
  }
  if (localisation_glance_frames_left <= 0 || localisation_glance_beacons.empty()) return false;
  const int total = kLocalisationGlanceFrames * static_cast<int>(localisation_glance_beacons.size());
  const auto index = static_cast<std::size_t>((total - localisation_glance_frames_left) / kLocalisationGlanceFrames);
  --localisation_glance_frames_left;
  actuator.look_at_robot_local(league::global_to_local(model.self.pose, localisation_glance_beacons[index]),
                               kGoalieBeaconLookHeightCm);
  if (localisation_glance_frames_left == 0) tracker.set_action_hint(skill::ActionHint::Scan, frame);
  return true;
}

void Player::State::goalie_clear(const WorldModel& model, actuation::Actuator& actuator) {
  const Point ball = best_ball(model);
  const role::GoalieClear clear = role::goalie_clear(ball);
  const Pose& self = model.self.pose;
  // Where the ball is from the robot: seen, when it is (a few cm of pose error near the goal
  // line would otherwise keep it lining up); else from the world model.
  const Point local = model.ball.visible ? model.ball.local : league::global_to_local(self, ball);  // +y ahead
  const bool lined_up =
      std::abs(league::normaliseAngle_180(clear.stand.heading_deg - self.heading_deg)) <= kGoalieLinedUpHeadingDeg &&
      local.y_cm > 0.0 && local.y_cm <= kGoalieLinedUpMaxAheadCm && std::abs(local.x_cm) <= kGoalieLinedUpLateralCm;
  if (!lined_up && !actuator.kick_busy()) {
    activity = "goalie: clear: line up";
    track_head(model, actuator, false);
    WalkTarget target{{clear.stand.x_cm, clear.stand.y_cm}, clear.stand.heading_deg};
    // At the stand (within walk_to_target's few cm, where it stops) the ball in view can still
    // lie beyond the lateral limit; then face the ball itself. A goalie that stood
    // there, 5 cm and 5 degrees off with the ball 9.6 cm to its side, froze a match for 90 s.
    if (model.ball.visible && league::distance_cm({self.x_cm, self.y_cm}, target.position) <= kArrivedCm) {
      target.final_heading_deg = league::normaliseAngle_0_360(self.heading_deg + league::local_heading_deg(local));
    }
    actuator.walk(walk_to_target(self, target));
    return;
  }
  switch (clear.kick) {
    case role::GoalieClearKick::PawKick:
      activity = "goalie: clear: paw kick";
      chase(model, actuator, true);
      return;
    case role::GoalieClearKick::SwipeToTheRight:
    case role::GoalieClearKick::SwipeToTheLeft:
      activity = "goalie: clear: side swipe";
      // The leg on the far side from where the ball should go (UPenn left sends it right).
      swipe(model, actuator,
            clear.kick == role::GoalieClearKick::SwipeToTheRight ? actuation::Kick::UpennLeft
                                                                 : actuation::Kick::UpennRight,
            skill::kUpennKickActivateDistanceCm);
      return;
  }
}

void Player::State::goalie(const WorldModel& model, actuation::Actuator& actuator) {
  const role::GoalieInput input = goalie_input(model);
  switch (role::decide_goalie_action(input)) {
    case role::GoalieAction::Clear: goalie_clear(model, actuator); return;
    case role::GoalieAction::Block:
    case role::GoalieAction::Position: {
      // A lost ball is looked for with chapter 2's finding routine, but only with its moves on
      // the spot (scan, turn to the wireless ball, spin): the goalie keeps its place in the box.
      skill::TrackOptions options;
      options.attacker = false;
      const skill::TrackResult track = tracker.perform_track_and_find_ball(model, actuator, options);
      if (track.body_controlled &&
          (track.action == skill::FindAction::Scan || track.action == skill::FindAction::WirelessBall ||
           track.action == skill::FindAction::Spin)) {
        activity = "goalie: find ball";
        return;
      }
      const Pose spot = role::goalie_position(input.ball_global);
      if (localisation_glance(model, actuator)) activity = "goalie: active localisation";
      actuator.walk(walk_to_target(model.self.pose, {{spot.x_cm, spot.y_cm}, spot.heading_deg}));
      return;
    }
  }
}

}  // namespace fourlegs::player
