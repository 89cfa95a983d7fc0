#include <fourlegs/monitor/live_state.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/monitor/top_down.hpp>

#include <cmath>

namespace fourlegs::monitor {

namespace {

namespace lg = league;

// A number off the network can be anything; the page gets finite numbers or null.
nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

std::string colour_name(int team) { return team == 0 ? "blue" : team == 1 ? "red" : "?"; }

std::string verdict_name(ScriptVerdict verdict) {
  switch (verdict) {
    case VERDICT_PASS: return "PASS";
    case VERDICT_FAIL: return "FAIL";
    case VERDICT_MEASURE: return "MEASURE";
    case VERDICT_NONE: break;
  }
  return "";
}

nlohmann::json belief_of(const TeamMessage& message) {
  const auto team = lg::team_from_code(message.team()).value_or(lg::Team::Blue);
  const auto& pose = message.self().pose();
  const auto world = lg::team_to_world(lg::Pose{pose.x_cm(), pose.y_cm(), pose.heading_deg()}, team);
  nlohmann::json belief = {
      {"x", number(world.x_cm)},
      {"y", number(world.y_cm)},
      {"h", number(world.heading_deg)},
      {"frame", message.header().frame()},
      {"role", std::string(lg::role_name(lg::role_from_code(message.role()).value_or(lg::Role::None)))},
      {"time_to_reach_ball_ms", message.time_to_reach_ball_ms()},
      {"lost_ball", message.has_lost_ball()},
      {"seen_ball", message.has_seen_ball()},
      {"grabbed", message.has_grabbed_ball()},
      {"penalised", message.penalised()},
      {"wireless_down", message.wireless_down()},
      {"activity", message.activity().to_string()},
      {"ball", nullptr},
  };
  if (message.ball().valid()) {
    const auto ball = lg::team_to_world(lg::Point{message.ball().x_cm(), message.ball().y_cm()}, team);
    belief["ball"] = {{"x", number(ball.x_cm)}, {"y", number(ball.y_cm)}};
  }
  return belief;
}

}  // namespace

void LiveState::on_world(const WorldState& world) {
  std::lock_guard lock(mutex_);
  world_ = world;
}

void LiveState::on_game(const GameState& game) {
  std::lock_guard lock(mutex_);
  game_ = game;
}

void LiveState::on_team(const TeamMessage& message) {
  if (message.team() > 1 || message.player() < 1 || message.player() > 4) return;
  std::lock_guard lock(mutex_);
  team_[static_cast<size_t>(message.team() * 4 + message.player() - 1)] = message;
}

void LiveState::on_event(const GameEvent& event) {
  nlohmann::json entry = {{"game_time_ms", event.game_time_ms()}, {"text", event.reason().to_string()}};
  std::lock_guard lock(mutex_);
  if (event.kind() == EVENT_CONSOLE) {
    entry["line"] = event.line();
    entry["verdict"] = verdict_name(event.verdict());
    console_.push_back(std::move(entry));
    if (console_.size() > kConsoleKept) console_.pop_front();
    return;
  }
  events_.push_back(std::move(entry));
  if (events_.size() > kEventsKept) events_.pop_front();
}

void LiveState::clear() {
  std::lock_guard lock(mutex_);
  world_.reset();
  game_.reset();
  for (auto& message : team_) message.reset();
  events_.clear();
  console_.clear();
}

nlohmann::json LiveState::frame(const nlohmann::json& extra) const {
  std::lock_guard lock(mutex_);
  nlohmann::json out = {{"frame", world_ ? world_->header().frame() : 0},
                        {"sim_time_ms", world_ ? world_->sim_time_ms() : 0},
                        {"ball", nullptr},
                        {"game", nullptr},
                        {"robots", nlohmann::json::array()},
                        {"events", events_},
                        {"console", console_}};
  if (world_) out["ball"] = {{"x", number(world_->ball().x_cm())}, {"y", number(world_->ball().y_cm())}};
  if (game_) {
    nlohmann::json penalties = nlohmann::json::array();
    for (int team = 0; team < 2; ++team) {
      for (int player = 1; player <= 4; ++player) {
        const auto& info = game_->teams()[team].players()[player - 1];
        if (info.penalty() == 0) continue;
        const auto penalty = static_cast<lg::Penalty>(info.penalty());
        penalties.push_back({{"team", colour_name(team)},
                             {"player", player},
                             {"penalty", std::string(lg::penalty_name(penalty))},
                             {"secs_left", info.secs_till_unpenalised()}});
      }
    }
    out["game"] = {{"state", game_phase_name(game_->state())},
                   {"first_half", game_->first_half()},
                   {"secs_remaining", game_->secs_remaining()},
                   {"game_time_ms", game_->game_time_ms()},
                   {"score", {{"blue", game_->teams()[0].score()}, {"red", game_->teams()[1].score()}}},
                   {"penalties", penalties}};
  }
  for (size_t slot = 0; slot < 8; ++slot) {
    const RobotTruth* truth = world_ ? &world_->robots()[slot] : nullptr;
    const auto& message = team_[slot];
    if (!message && (!truth || !truth->active())) continue;
    nlohmann::json robot = {{"team", colour_name(static_cast<int>(slot / 4))},
                            {"player", static_cast<int>(slot % 4 + 1)},
                            {"active", truth ? truth->active() : false},
                            {"belief", nullptr}};
    if (truth) {
      robot["x"] = number(truth->pose().x_cm());
      robot["y"] = number(truth->pose().y_cm());
      robot["h"] = number(truth->pose().heading_deg());
    }
    if (message) {
      robot["belief"] = belief_of(*message);
      if (truth && robot["belief"]["x"].is_number() && robot["belief"]["y"].is_number()) {
        robot["belief"]["error_cm"] = number(std::hypot(robot["belief"]["x"].get<double>() - truth->pose().x_cm(),
                                                        robot["belief"]["y"].get<double>() - truth->pose().y_cm()));
      }
    }
    out["robots"].push_back(std::move(robot));
  }
  for (const auto& [key, value] : extra.items()) out[key] = value;
  return out;
}

nlohmann::json LiveState::field() {
  return {{"width_cm", lg::kFieldWidthCm},
          {"length_cm", lg::kFieldLengthCm},
          {"carpet",
           {lg::kCarpetRect.min_x_cm, lg::kCarpetRect.min_y_cm, lg::kCarpetRect.max_x_cm, lg::kCarpetRect.max_y_cm}},
          {"goal_width_cm", lg::kGoalWidthCm},
          {"goal_depth_cm", lg::kGoalDepthCm},
          {"goal_box_width_cm", lg::kGoalBoxWidthCm},
          {"goal_box_depth_cm", lg::kGoalBoxDepthCm},
          {"centre_circle_radius_cm", lg::kCentreCircleRadiusCm},
          {"ball_radius_cm", lg::kBallRadiusCm},
          {"robot_length_cm", lg::kRobotFootprintLengthCm},
          {"robot_width_cm", lg::kRobotFootprintWidthCm}};
}

}  // namespace fourlegs::monitor
