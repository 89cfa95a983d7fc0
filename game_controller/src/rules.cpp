#include <fourlegs/game_controller/rules.hpp>

#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/throw_in.hpp>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace fourlegs::game_controller {
namespace {

using league::Penalty;
using league::Point;
using league::Team;

std::string printf_string(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string printf_string(const char* pattern, ...) {
  char buffer[256];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(buffer, sizeof buffer, pattern, args);
  va_end(args);
  return buffer;
}

using league::player_of_slot;
using league::slot_of;
using league::team_of_slot;
int code(Team team) { return static_cast<int>(team); }

std::string robot_label(int slot) {
  return printf_string("%s %d", team_label(code(team_of_slot(slot))).c_str(), player_of_slot(slot));
}

CommandError check_team(int team) {
  if (team != 0 && team != 1) return printf_string("team %d: expected 0 (blue) or 1 (red)", team);
  return std::nullopt;
}

CommandError check_robot(int team, int player) {
  if (auto error = check_team(team)) return error;
  if (player < 1 || player > league::kPlayersPerTeam) {
    return printf_string("player %d: expected 1..%d", player, league::kPlayersPerTeam);
  }
  return std::nullopt;
}

uint32_t ceil_secs(uint64_t ms) { return static_cast<uint32_t>((ms + 999) / 1000); }

// Which line a ball beyond the field crossed, named in the world frame (blue's view), for the
// reason string: the line it is furthest beyond.
std::string crossed_line(Point ball) {
  const double beyond_left = -ball.x_cm;
  const double beyond_right = ball.x_cm - league::kFieldWidthCm;
  const double beyond_blue = -ball.y_cm;
  const double beyond_yellow = ball.y_cm - league::kFieldLengthCm;
  const double most = std::max({beyond_left, beyond_right, beyond_blue, beyond_yellow});
  if (most == beyond_left) return "the left touch line";
  if (most == beyond_right) return "the right touch line";
  if (most == beyond_blue) return "the blue goal line";
  return "the yellow goal line";
}

Point clamp_onto_field(Point p) {
  return Point{std::clamp(p.x_cm, 0.0, league::kFieldWidthCm), std::clamp(p.y_cm, 0.0, league::kFieldLengthCm)};
}

}  // namespace

std::string team_label(int team) {
  if (team == 0) return "blue";
  if (team == 1) return "red";
  return "team ?";
}

const char* decision_kind_name(Decision::Kind kind) {
  switch (kind) {
    case Decision::StateChange: return "state_change";
    case Decision::Goal: return "goal";
    case Decision::BallOut: return "ball_out";
    case Decision::Penalty: return "penalty";
    case Decision::Unpenalise: return "unpenalise";
    case Decision::Formation: return "formation";
    case Decision::KickOff: return "kick_off";
    case Decision::BallPlaced: return "ball_placed";
    case Decision::RobotPlaced: return "robot_placed";
  }
  return "unknown";
}

const char* sim_request_kind_name(SimRequest::Kind kind) {
  switch (kind) {
    case SimRequest::PlaceBall: return "place_ball";
    case SimRequest::PlaceRobot: return "place_robot";
    case SimRequest::RemoveRobot: return "remove_robot";
    case SimRequest::ReturnRobot: return "return_robot";
    case SimRequest::Pause: return "pause";
    case SimRequest::Resume: return "resume";
    case SimRequest::ResetKickoff: return "reset_kickoff";
    case SimRequest::RobotLeaves: return "robot_leaves";
    case SimRequest::RobotJoins: return "robot_joins";
  }
  return "unknown";
}

league::Pose return_pose_world(Team team) { return league::team_to_world(kReturnPoseTeamFrame, team); }

Referee::Referee(RulesConfig config) : config_(config) {
  if (config_.half_duration_s <= 0) throw std::invalid_argument("half_duration_s must be positive");
  if (config_.halves < 1) throw std::invalid_argument("halves must be at least 1");
  if (config_.initial_s < 0 || config_.ready_limit_s < 0 || config_.set_s < 0) {
    throw std::invalid_argument("initial_s, ready_limit_s and set_s must not be negative");
  }
  if (config_.penalty_duration_s < 0) throw std::invalid_argument("penalty_duration_s must not be negative");
  status_.kick_off_team = static_cast<uint8_t>(config_.first_kick_off_team);
  status_.secs_remaining = static_cast<uint32_t>(config_.half_duration_s);
}

uint64_t Referee::half_ms() const { return static_cast<uint64_t>(config_.half_duration_s) * 1000; }

Decision& Referee::decide(Decision::Kind kind, std::string reason) {
  ++status_.revision;
  Decision decision;
  decision.kind = kind;
  decision.revision = status_.revision;
  decision.game_time_ms = status_.game_time_ms;
  decision.reason = std::move(reason);
  decisions_.push_back(std::move(decision));
  return decisions_.back();
}

void Referee::enter_phase(Phase phase, const std::string& reason) {
  const Phase from = status_.phase;
  status_.phase = phase;
  phase_elapsed_ms_ = 0;
  all_in_place_ms_ = 0;
  // The robots of the first READY stand where their handlers put them; the tally counts the
  // READYs after a goal or half time, in which they walk.
  if (phase == Phase::Ready) count_ready_ = from != Phase::Initial;
  decide(Decision::StateChange, printf_string("%s -> %s: %s", phase_name(from), phase_name(phase), reason.c_str()));
}

void Referee::refresh_secs() {
  status_.secs_remaining = status_.phase == Phase::Finished ? 0 : ceil_secs(half_ms() - half_elapsed_ms_);
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    auto& player = status_.players[code(team_of_slot(slot))][player_of_slot(slot) - 1];
    player.secs_till_unpenalised =
        player.penalty == Penalty::None
            ? 0
            : static_cast<uint16_t>(std::min<uint32_t>(ceil_secs(penalty_clocks_[slot].remaining_ms), UINT16_MAX));
  }
  status_.drop_in_time = static_cast<uint32_t>(std::min<uint64_t>(drop_in_elapsed_ms_ / 1000, UINT32_MAX));
}

void Referee::advance_clocks(uint64_t dt_ms) {
  phase_elapsed_ms_ += dt_ms;
  if (status_.drop_in_team != kNoDropInTeam) drop_in_elapsed_ms_ += dt_ms;
  if (status_.phase != Phase::Playing) return;
  const uint64_t playing_ms = std::min(dt_ms, half_ms() - half_elapsed_ms_);
  half_elapsed_ms_ += playing_ms;
  status_.game_time_ms += playing_ms;
  // The 30 s of a penalty count while playing (reference-facts, "Game controller").
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const auto& player = status_.players[code(team_of_slot(slot))][player_of_slot(slot) - 1];
    if (player.penalty == Penalty::None) continue;
    auto& clock = penalty_clocks_[slot];
    clock.remaining_ms -= std::min(clock.remaining_ms, playing_ms);
    if (clock.remaining_ms == 0) release(slot, printf_string("%s served the penalty", robot_label(slot).c_str()));
  }
}

void Referee::end_half() {
  ++status_.half;
  if (status_.half >= config_.halves) {
    status_.half = config_.halves - 1;
    enter_phase(Phase::Finished, "the last half is over");
    return;
  }
  status_.first_half = false;
  half_elapsed_ms_ = 0;
  // Half time changes kick-off: halves alternate between the two teams (reference-facts, "Game controller").
  const Team kicker =
      status_.half % 2 == 0 ? config_.first_kick_off_team : league::opponent(config_.first_kick_off_team);
  status_.kick_off_team = static_cast<uint8_t>(kicker);
  sim_requests_.push_back({SimRequest::PlaceBall, -1, 0, {league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 0.0}});
  enter_phase(Phase::Ready,
              printf_string("half time, %s kicks off half %d", team_label(code(kicker)).c_str(), status_.half + 1));
}

void Referee::score_goal(Team scorer, const std::string& how) {
  const Team conceding = league::opponent(scorer);
  ++status_.score[code(scorer)];
  status_.kick_off_team = static_cast<uint8_t>(conceding);
  Decision& decision =
      decide(Decision::Goal,
             printf_string("goal for %s (%s), %d:%d; %s kicks off", team_label(code(scorer)).c_str(), how.c_str(),
                           status_.score[0], status_.score[1], team_label(code(conceding)).c_str()));
  decision.team = code(scorer);
  decision.place = {league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 0.0};
  sim_requests_.push_back({SimRequest::PlaceBall, -1, 0, decision.place});
  if (status_.phase != Phase::Ready) enter_phase(Phase::Ready, "after the goal");
}

void Referee::call_ball_out(Team kicker, Point exit_world, const std::string& how) {
  const Point place = league::throw_in_point(exit_world, kicker);
  status_.drop_in_team = static_cast<uint8_t>(kicker);
  drop_in_elapsed_ms_ = 0;
  status_.drop_in_time = 0;
  Decision& decision =
      decide(Decision::BallOut, how + printf_string(", placed at (%.1f, %.1f)", place.x_cm, place.y_cm));
  decision.team = code(kicker);
  decision.place = {place.x_cm, place.y_cm, 0.0};
  sim_requests_.push_back({SimRequest::PlaceBall, -1, 0, decision.place});
  last_ball_inside_world_ = place;
}

void Referee::apply_penalty(int slot, Penalty penalty, const std::string& reason) {
  const int team = code(team_of_slot(slot));
  const int player = player_of_slot(slot);
  status_.players[team][player - 1].penalty = penalty;
  penalty_clocks_[slot].remaining_ms = static_cast<uint64_t>(config_.penalty_duration_s) * 1000;
  refresh_secs();
  Decision& decision = decide(Decision::Penalty, reason);
  decision.team = team;
  decision.player = player;
  decision.penalty = static_cast<uint16_t>(penalty);
  sim_requests_.push_back({SimRequest::RemoveRobot, team, player, {}});
  // A penalty of no duration is served at once.
  if (penalty_clocks_[slot].remaining_ms == 0)
    release(slot, printf_string("%s served the penalty", robot_label(slot).c_str()));
}

namespace {

// Where the referee puts a robot (for the kick-off, back from a penalty): `place`, or the nearest
// spot beside it (along the goal line's direction, within the field) that no other robot
// occupies. Two robots put onto each other lock together in the simulator (two returned at
// the same moment walked off the carpet as one).
league::Pose free_place(league::Pose place, const std::vector<Point>& occupied) {
  const auto clear = [&](double x_cm) {
    return std::all_of(occupied.begin(), occupied.end(), [&](const Point& other) {
      return std::hypot(other.x_cm - x_cm, other.y_cm - place.y_cm) >= kPlacementClearanceCm;
    });
  };
  for (int step = 0; step <= 8; ++step) {
    const int ring = (step + 1) / 2;  // 0, 1, 1, 2, 2, ...: right and left of the spot in turn
    const double offset = kPlacementClearanceCm * static_cast<double>(ring) * (step % 2 == 0 ? 1.0 : -1.0);
    const double x_cm = place.x_cm + offset;
    if (x_cm < kPlacementClearanceCm || x_cm > league::kFieldWidthCm - kPlacementClearanceCm) continue;
    if (clear(x_cm)) return {x_cm, place.y_cm, place.heading_deg};
  }
  return place;
}

}  // namespace

void Referee::release(int slot, const std::string& reason) {
  const Team team = team_of_slot(slot);
  const int player = player_of_slot(slot);
  auto& status = status_.players[code(team)][player - 1];
  const Penalty served = status.penalty;
  status.penalty = Penalty::None;
  status.secs_till_unpenalised = 0;
  penalty_clocks_[slot].remaining_ms = 0;
  Decision& decision = decide(Decision::Unpenalise, reason);
  decision.team = code(team);
  decision.player = player;
  decision.penalty = static_cast<uint16_t>(served);
  // Clear of the robots on the field (as last seen) and of the ones placed in this frame.
  std::vector<Point> occupied;
  for (int other = 0; other < kRobotSlots; ++other) {
    const auto& pose = last_pose_[static_cast<size_t>(other)];
    if (other != slot && pose) occupied.push_back({pose->x_cm, pose->y_cm});
  }
  for (const SimRequest& request : sim_requests_) {
    if (request.kind == SimRequest::ReturnRobot || request.kind == SimRequest::PlaceRobot) {
      occupied.push_back({request.place.x_cm, request.place.y_cm});
    }
  }
  decision.place = free_place(return_pose_world(team), occupied);
  sim_requests_.push_back({SimRequest::ReturnRobot, code(team), player, decision.place});
}

void Referee::judge_ball(const WorldView& view, bool ball_valid) {
  if (!ball_valid) return;
  const Point ball = view.ball_cm;
  const std::optional<league::FieldEnd> in_goal = league::ball_in_goal(ball);
  const bool out = !in_goal && league::is_ball_out_of_field(ball);
  if (!in_goal) goal_latched_ = false;
  if (!out && !in_goal) out_latched_ = false;
  last_ball_world_ = ball;
  if (league::is_inside_field(ball)) last_ball_inside_world_ = ball;
  if (status_.phase != Phase::Playing) return;

  if (in_goal && !goal_latched_) {
    goal_latched_ = true;
    // Blue attacks the yellow goal at world y = L (the world's target end), red the blue one.
    const Team scorer = *in_goal == league::FieldEnd::Target ? Team::Blue : Team::Red;
    score_goal(scorer, printf_string("ball in the %s goal", *in_goal == league::FieldEnd::Target ? "yellow" : "blue"));
    return;
  }
  if (out && !out_latched_) {
    out_latched_ = true;
    const Point exit = last_ball_inside_world_ ? *last_ball_inside_world_ : clamp_onto_field(ball);
    std::string how = "ball out over " + crossed_line(ball);
    Team kicker;
    if (view.last_touch_slot) {
      kicker = team_of_slot(*view.last_touch_slot);
      how += ", last touched by " + robot_label(*view.last_touch_slot);
    } else {
      kicker = exit.y_cm < league::kFieldCentre.y_cm ? Team::Blue : Team::Red;
      how += ", touched by nobody, left " + team_label(code(kicker)) + "'s half";
    }
    call_ball_out(kicker, exit, how);
  }
}

void Referee::watch_chins(const WorldView& view, bool ball_valid, uint64_t dt_ms) {
  const double dt_s = static_cast<double>(dt_ms) / 1000.0;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotView& robot = view.robots[static_cast<size_t>(slot)];
    const auto index = static_cast<size_t>(slot);
    uint64_t& kept = at_chin_ms_[index];
    if (!robot.active || !league::is_finite(robot.pose)) {
      last_pose_[index].reset();
      speed_cm_s_[index] = 0.0;
      kept = 0;
      continue;
    }
    if (last_pose_[index] && dt_s > 0.0) {
      const double moved =
          league::distance_cm({robot.pose.x_cm, robot.pose.y_cm}, {last_pose_[index]->x_cm, last_pose_[index]->y_cm});
      const double weight = std::min(1.0, dt_s / kSpeedSmoothingS);
      // Faster than any walk is a placement (the referee's, a restart's), not a walk.
      if (moved / dt_s > kPlacementSpeedCmS) {
        speed_cm_s_[index] = 0.0;
      } else {
        speed_cm_s_[index] += (moved / dt_s - speed_cm_s_[index]) * weight;
      }
    }
    last_pose_[index] = robot.pose;
    if (status_.phase != Phase::Playing || !ball_valid || !on_field(slot) ||
        !league::is_ball_at_chin(robot.pose, view.ball_cm, view.ball_z_cm)) {
      kept = 0;
      continue;
    }
    if (speed_cm_s_[index] < kKeepingMaxSpeedCmS) kept += dt_ms;
  }
}

bool Referee::on_field(int slot) const {
  return status_.players[code(team_of_slot(slot))][player_of_slot(slot) - 1].penalty == Penalty::None;
}

void Referee::watch_goalie_pushing(const WorldView& view, uint64_t dt_ms) {
  std::array<bool, kRobotSlots> touching{};
  if (status_.phase == Phase::Playing) {
    for (const Team goalie_team : {Team::Blue, Team::Red}) {
      const int goalie = slot_of(code(goalie_team), league::kGoaliePlayer);
      const RobotView& keeper = view.robots[static_cast<size_t>(goalie)];
      if (!keeper.active || !league::is_finite(keeper.pose) || !on_field(goalie)) continue;
      if (!league::is_in_own_goal_box(league::world_to_team(Point{keeper.pose.x_cm, keeper.pose.y_cm}, goalie_team))) {
        continue;
      }
      for (int player = 1; player <= league::kPlayersPerTeam; ++player) {
        const int slot = slot_of(code(goalie_team == Team::Blue ? Team::Red : Team::Blue), player);
        const RobotView& robot = view.robots[static_cast<size_t>(slot)];
        if (player == league::kGoaliePlayer || !robot.active || !league::is_finite(robot.pose) || !on_field(slot))
          continue;
        touching[static_cast<size_t>(slot)] = league::robots_touch(robot.pose, keeper.pose);
      }
    }
  }
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    uint64_t& pushing = pushing_goalie_ms_[static_cast<size_t>(slot)];
    pushing = touching[static_cast<size_t>(slot)] ? pushing + dt_ms : 0;
  }
}

void Referee::judge_ready(const WorldView& view, uint64_t dt_ms) {
  std::array<bool, kRobotSlots> judged{};
  std::array<bool, kRobotSlots> in_place{};
  bool any = false;
  bool all = true;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotView& robot = view.robots[slot];
    if (!robot.active || !league::is_finite(robot.pose) || !on_field(slot)) continue;
    const Team team = team_of_slot(slot);
    const bool kicking_off = code(team) == status_.kick_off_team;
    judged[slot] = true;
    in_place[slot] =
        league::in_kick_off_position(league::world_to_team(robot.pose, team), player_of_slot(slot), kicking_off);
    any = true;
    all = all && in_place[slot];
  }
  all_in_place_ms_ = any && all ? all_in_place_ms_ + dt_ms : 0;
  const bool limit =
      config_.ready_limit_s > 0 && phase_elapsed_ms_ >= static_cast<uint64_t>(config_.ready_limit_s) * 1000;
  const bool everyone_in_place = config_.auto_advance && all_in_place_ms_ >= kReadySettleMs;
  if (!limit && !everyone_in_place) return;

  // Robots in place stay where they are and keep their spots; each placed robot takes one.
  std::vector<Point> occupied;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    if (in_place[slot]) occupied.push_back({view.robots[slot].pose.x_cm, view.robots[slot].pose.y_cm});
  }
  int placed = 0;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    if (!judged[slot]) continue;
    const Team team = team_of_slot(slot);
    if (count_ready_) ++kick_off_tally_.robots[code(team)];
    if (in_place[slot]) continue;
    if (count_ready_) ++kick_off_tally_.placed[code(team)];
    ++placed;
    const int player = player_of_slot(slot);
    const league::Pose place = free_place(
        league::team_to_world(league::kickoff_position(player, code(team) == status_.kick_off_team), team), occupied);
    occupied.push_back({place.x_cm, place.y_cm});
    const league::Pose& at = view.robots[slot].pose;
    Decision& decision =
        decide(Decision::RobotPlaced,
               printf_string("%s was not in its kick-off position at the READY limit: at (%.1f, %.1f), %.0f cm from "
                             "where it is placed, (%.1f, %.1f)",
                             robot_label(slot).c_str(), at.x_cm, at.y_cm,
                             std::hypot(at.x_cm - place.x_cm, at.y_cm - place.y_cm), place.x_cm, place.y_cm));
    decision.team = code(team);
    decision.player = player;
    decision.place = place;
    sim_requests_.push_back({SimRequest::PlaceRobot, code(team), player, place});
  }
  sim_requests_.push_back({SimRequest::PlaceBall, -1, 0, {league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 0.0}});
  const std::string kicker = team_label(status_.kick_off_team);
  enter_phase(Phase::Set,
              limit ? printf_string("the READY limit of %d s is over; %d robots placed for %s's kick-off",
                                    config_.ready_limit_s, placed, kicker.c_str())
                    : printf_string("every robot is in its kick-off position for %s's kick-off", kicker.c_str()));
}

void Referee::judge_robots(const WorldView& view) {
  if (status_.phase != Phase::Playing) return;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotView& robot = view.robots[slot];
    if (!robot.active || !league::is_finite(robot.pose)) continue;
    const Team team = team_of_slot(slot);
    const int player = player_of_slot(slot);
    if (!on_field(slot)) continue;
    const Point centre_world{robot.pose.x_cm, robot.pose.y_cm};
    // Thesis 4.1: holding the ball over 3 s costs half a minute off the field. The referee sees
    // a ball kept under or before the chin as held, grabbed or not (league::ball_held_by).
    if (view.holder_slot == slot && view.holding_ms > config_.ball_holding_limit_ms) {
      apply_penalty(slot, Penalty::BallHolding,
                    printf_string("%s held the ball %.1f s", robot_label(slot).c_str(), view.holding_ms / 1000.0));
      continue;
    }
    if (at_chin_ms_[static_cast<size_t>(slot)] > config_.ball_holding_limit_ms) {
      apply_penalty(slot, Penalty::BallHolding,
                    printf_string("%s kept the ball before its chin %.1f s, at (%.1f, %.1f)", robot_label(slot).c_str(),
                                  static_cast<double>(at_chin_ms_[static_cast<size_t>(slot)]) / 1000.0,
                                  view.ball_cm.x_cm, view.ball_cm.y_cm));
      continue;
    }
    if (pushing_goalie_ms_[static_cast<size_t>(slot)] > config_.goalie_pushing_limit_ms) {
      const Team other = team == Team::Blue ? Team::Red : Team::Blue;
      apply_penalty(slot, Penalty::GoaliePushing,
                    printf_string("%s pushed %s's goalie in its goal box %.1f s, at (%.1f, %.1f)",
                                  robot_label(slot).c_str(), team_label(code(other)).c_str(),
                                  static_cast<double>(pushing_goalie_ms_[static_cast<size_t>(slot)]) / 1000.0,
                                  centre_world.x_cm, centre_world.y_cm));
      continue;
    }
    if (player != league::kGoaliePlayer && league::is_in_own_goal_box(league::world_to_team(centre_world, team))) {
      apply_penalty(
          slot, Penalty::IllegalDefender,
          printf_string("%s (a field player) entered its own goal box at (%.1f, %.1f), the ball at (%.1f, %.1f)",
                        robot_label(slot).c_str(), centre_world.x_cm, centre_world.y_cm, view.ball_cm.x_cm,
                        view.ball_cm.y_cm));
      continue;
    }
    if (league::is_leaving_field(centre_world)) {
      apply_penalty(
          slot, Penalty::Leaving,
          printf_string("%s left the field at (%.1f, %.1f), the ball at (%.1f, %.1f)", robot_label(slot).c_str(),
                        centre_world.x_cm, centre_world.y_cm, view.ball_cm.x_cm, view.ball_cm.y_cm));
    }
  }
}

std::vector<Decision> Referee::update(const WorldView& view) {
  uint64_t dt_ms = 0;
  if (last_sim_time_ms_ && view.sim_time_ms > *last_sim_time_ms_) dt_ms = view.sim_time_ms - *last_sim_time_ms_;
  if (last_sim_time_ms_ && view.sim_time_ms < *last_sim_time_ms_) ++ignored_inputs_;  // time going back
  if (!last_sim_time_ms_ || view.sim_time_ms > *last_sim_time_ms_) last_sim_time_ms_ = view.sim_time_ms;

  const bool ball_valid = league::is_finite(view.ball_cm);
  if (!ball_valid || !std::isfinite(view.ball_z_cm)) ++ignored_inputs_;
  for (const RobotView& robot : view.robots) {
    if (robot.active && !league::is_finite(robot.pose)) ++ignored_inputs_;
  }
  WorldView checked = view;
  if (view.last_touch_slot && (*view.last_touch_slot < 0 || *view.last_touch_slot >= kRobotSlots)) {
    ++ignored_inputs_;
    checked.last_touch_slot.reset();
  }
  if (view.holder_slot && (*view.holder_slot < 0 || *view.holder_slot >= kRobotSlots)) {
    ++ignored_inputs_;
    checked.holder_slot.reset();
  }

  advance_clocks(dt_ms);
  judge_ball(checked, ball_valid);
  watch_chins(checked, ball_valid && std::isfinite(view.ball_z_cm), dt_ms);
  watch_goalie_pushing(checked, dt_ms);
  judge_robots(checked);
  // Checked after the ball, so a goal at the final whistle still counts.
  if (half_elapsed_ms_ >= half_ms() && status_.phase != Phase::Finished) end_half();

  const uint64_t phase_s_ms = phase_elapsed_ms_;
  switch (status_.phase) {
    case Phase::Initial:
      if (config_.auto_advance && phase_s_ms >= static_cast<uint64_t>(config_.initial_s) * 1000) {
        enter_phase(Phase::Ready, "the initial time is over");
      }
      break;
    case Phase::Ready: judge_ready(checked, dt_ms); break;
    case Phase::Set:
      if (config_.auto_advance && phase_s_ms >= static_cast<uint64_t>(config_.set_s) * 1000) {
        enter_phase(Phase::Playing, "the set time is over");
      }
      break;
    case Phase::Playing:
    case Phase::Finished: break;
  }
  refresh_secs();
  return std::exchange(decisions_, {});
}

RefereeSnapshot Referee::snapshot() const {
  RefereeSnapshot snapshot;
  snapshot.status = status_;
  snapshot.first_kick_off_team = config_.first_kick_off_team;
  snapshot.last_sim_time_ms = last_sim_time_ms_;
  snapshot.phase_elapsed_ms = phase_elapsed_ms_;
  snapshot.half_elapsed_ms = half_elapsed_ms_;
  snapshot.drop_in_elapsed_ms = drop_in_elapsed_ms_;
  for (int slot = 0; slot < kRobotSlots; ++slot)
    snapshot.penalty_remaining_ms[slot] = penalty_clocks_[slot].remaining_ms;
  snapshot.last_ball_inside_world = last_ball_inside_world_;
  snapshot.last_ball_world = last_ball_world_;
  snapshot.goal_latched = goal_latched_;
  snapshot.out_latched = out_latched_;
  return snapshot;
}

void Referee::restore(const RefereeSnapshot& snapshot) {
  status_ = snapshot.status;
  at_chin_ms_.fill(0);
  pushing_goalie_ms_.fill(0);
  last_pose_.fill(std::nullopt);
  speed_cm_s_.fill(0.0);
  config_.first_kick_off_team = snapshot.first_kick_off_team;
  last_sim_time_ms_ = snapshot.last_sim_time_ms;
  phase_elapsed_ms_ = snapshot.phase_elapsed_ms;
  half_elapsed_ms_ = std::min(snapshot.half_elapsed_ms, half_ms());
  drop_in_elapsed_ms_ = snapshot.drop_in_elapsed_ms;
  for (int slot = 0; slot < kRobotSlots; ++slot)
    penalty_clocks_[slot].remaining_ms = snapshot.penalty_remaining_ms[slot];
  last_ball_inside_world_ = snapshot.last_ball_inside_world;
  last_ball_world_ = snapshot.last_ball_world;
  goal_latched_ = snapshot.goal_latched;
  out_latched_ = snapshot.out_latched;
  decisions_.clear();
  sim_requests_.clear();
}

std::vector<Decision> Referee::take_decisions() { return std::exchange(decisions_, {}); }

std::vector<SimRequest> Referee::take_sim_requests() { return std::exchange(sim_requests_, {}); }

CommandError Referee::set_phase(Phase phase) {
  const auto value = static_cast<int>(phase);
  if (value < static_cast<int>(Phase::Initial) || value > static_cast<int>(Phase::Finished)) {
    return printf_string("phase %d: expected 0 (INITIAL) .. 4 (FINISHED)", value);
  }
  if (phase == status_.phase) return std::nullopt;
  if (status_.phase == Phase::Finished) return std::string("the game is finished");
  enter_phase(phase, "by command");
  refresh_secs();
  return std::nullopt;
}

CommandError Referee::set_kick_off(int team) {
  if (auto error = check_team(team)) return error;
  if (status_.kick_off_team == team) return std::nullopt;
  status_.kick_off_team = static_cast<uint8_t>(team);
  // Before the second half this also fixes who kicks off the later halves.
  if (status_.half == 0) config_.first_kick_off_team = static_cast<Team>(team);
  decide(Decision::KickOff, team_label(team) + " kicks off, by command").team = team;
  return std::nullopt;
}

CommandError Referee::goal(int team) {
  if (auto error = check_team(team)) return error;
  if (status_.phase == Phase::Finished) return std::string("the game is finished");
  score_goal(static_cast<Team>(team), "by command");
  refresh_secs();
  return std::nullopt;
}

CommandError Referee::ball_out(int team_that_kicked_out, std::optional<Point> exit_point_world) {
  if (auto error = check_team(team_that_kicked_out)) return error;
  if (exit_point_world && !league::is_finite(*exit_point_world))
    return std::string("the exit point is not a finite position");
  Point exit;
  if (exit_point_world) {
    exit = *exit_point_world;
  } else if (last_ball_inside_world_) {
    exit = *last_ball_inside_world_;
  } else {
    exit = last_ball_world_ ? clamp_onto_field(*last_ball_world_) : league::kFieldCentre;
  }
  call_ball_out(static_cast<Team>(team_that_kicked_out), exit,
                printf_string("ball out at (%.1f, %.1f), kicked out by %s, by command", exit.x_cm, exit.y_cm,
                              team_label(team_that_kicked_out).c_str()));
  refresh_secs();
  return std::nullopt;
}

CommandError Referee::place_ball(Point point_world) {
  if (!league::is_finite(point_world)) return std::string("the ball position is not finite");
  if (!league::kCarpetRect.contains(point_world)) {
    return printf_string("(%.1f, %.1f) is off the carpet", point_world.x_cm, point_world.y_cm);
  }
  Decision& decision = decide(Decision::BallPlaced, printf_string("ball placed at (%.1f, %.1f), by command",
                                                                  point_world.x_cm, point_world.y_cm));
  decision.place = {point_world.x_cm, point_world.y_cm, 0.0};
  sim_requests_.push_back({SimRequest::PlaceBall, -1, 0, decision.place});
  return std::nullopt;
}

CommandError Referee::penalise(int team, int player, Penalty penalty) {
  if (auto error = check_robot(team, player)) return error;
  if (!league::penalty_from_code(static_cast<uint16_t>(penalty))) {
    return printf_string("penalty code %u is not a 2005 penalty", static_cast<unsigned>(penalty));
  }
  if (penalty == Penalty::None) return std::string("penalty none: use unpenalise");
  const int slot = slot_of(team, player);
  const Penalty current = status_.players[team][player - 1].penalty;
  if (current != Penalty::None) {
    return printf_string("%s is already penalised (%s)", robot_label(slot).c_str(),
                         std::string(league::penalty_name(current)).c_str());
  }
  apply_penalty(slot, penalty,
                printf_string("%s penalised for %s, by command", robot_label(slot).c_str(),
                              std::string(league::penalty_name(penalty)).c_str()));
  return std::nullopt;
}

CommandError Referee::unpenalise(int team, int player) {
  if (auto error = check_robot(team, player)) return error;
  const int slot = slot_of(team, player);
  if (status_.players[team][player - 1].penalty == Penalty::None) {
    return printf_string("%s is not penalised", robot_label(slot).c_str());
  }
  release(slot, printf_string("%s unpenalised, by command", robot_label(slot).c_str()));
  return std::nullopt;
}

CommandError Referee::set_formation(int team, uint8_t formation) {
  if (auto error = check_team(team)) return error;
  if (status_.formation[team] == formation) return std::nullopt;
  status_.formation[team] = formation;
  decide(Decision::Formation, printf_string("%s switches to formation %u", team_label(team).c_str(), formation)).team =
      team;
  return std::nullopt;
}

}  // namespace fourlegs::game_controller
