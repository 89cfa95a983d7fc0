#include <fourlegs/game_controller/stall_watch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fourlegs::game_controller {

namespace {

double seconds(std::uint64_t ms) { return static_cast<double>(ms) / 1000.0; }

nlohmann::json stall_json(const Stall& stall) {
  nlohmann::json robots = nlohmann::json::array();
  for (const StallRobot& robot : stall.robots) {
    robots.push_back({{"robot", robot.label},
                      {"distance_cm", robot.distance_cm},
                      {"role", robot.role},
                      {"activity", robot.activity}});
  }
  return {{"half", stall.half + 1},
          {"start_game_s", seconds(stall.start_game_ms)},
          {"start_sim_s", seconds(stall.start_sim_ms)},
          {"x_cm", stall.place.x_cm},
          {"y_cm", stall.place.y_cm},
          {"duration_s", seconds(stall.duration_ms)},
          {"ongoing", stall.ongoing},
          {"robots", robots}};
}

}  // namespace

std::optional<Stall> StallWatch::add(Phase phase, int half, league::Point ball, std::uint64_t dt_ms,
                                     std::uint64_t game_time_ms, std::uint64_t sim_time_ms) {
  if (phase != Phase::Playing || !std::isfinite(ball.x_cm) || !std::isfinite(ball.y_cm)) {
    end_current();
    return std::nullopt;
  }
  if (current_ && (current_->half != half || league::distance_cm(current_->place, ball) > kStallRadiusCm)) {
    end_current();
  }
  if (!current_) {
    current_ = Stall{};
    current_->half = half;
    current_->start_game_ms = game_time_ms;
    current_->start_sim_ms = sim_time_ms;
    current_->place = ball;
    current_->ongoing = true;
    current_named_ = false;
    return std::nullopt;  // the first frame starts the count
  }
  current_->duration_ms += dt_ms;
  if (!current_named_ && current_->duration_ms >= kStallReportMs) {
    current_named_ = true;
    return current_;
  }
  return std::nullopt;
}

void StallWatch::name_robots(std::vector<StallRobot> robots) {
  if (current_ && current_named_) current_->robots = std::move(robots);
}

void StallWatch::end_current() {
  if (!current_) return;
  longest_ended_ms_ = std::max(longest_ended_ms_, current_->duration_ms);
  if (current_named_) {
    current_->ongoing = false;
    named_.push_back(std::move(*current_));
  }
  current_.reset();
  current_named_ = false;
}

std::uint64_t StallWatch::longest_ms() const {
  return std::max(longest_ended_ms_, current_ ? current_->duration_ms : 0);
}

std::vector<Stall> StallWatch::long_stalls() const {
  std::vector<Stall> stalls = named_;
  if (current_ && current_named_) stalls.push_back(*current_);
  return stalls;
}

nlohmann::json StallWatch::to_json() const {
  nlohmann::json stalls = nlohmann::json::array();
  for (const Stall& stall : long_stalls()) stalls.push_back(stall_json(stall));
  return {{"longest_still_ball_s", seconds(longest_ms())},
          {"stalls_over_10s", stalls.size()},
          {"radius_cm", kStallRadiusCm},
          {"report_s", seconds(kStallReportMs)},
          {"stalls", stalls}};
}

std::string describe_stall(const Stall& stall) {
  char head[192];
  std::snprintf(head, sizeof head,
                "stall: the ball has stayed within %.0f cm of (%.1f, %.1f) for %.1f s of play, since %.1f s "
                "into the match (half %d)",
                kStallRadiusCm, stall.place.x_cm, stall.place.y_cm, seconds(stall.duration_ms),
                seconds(stall.start_game_ms), stall.half + 1);
  std::string text = head;
  if (stall.robots.empty()) return text + "; no robot near it";
  text += "; near it:";
  for (std::size_t i = 0; i < stall.robots.size(); ++i) {
    const StallRobot& robot = stall.robots[i];
    char distance[32];
    std::snprintf(distance, sizeof distance, "%.0f cm", robot.distance_cm);
    text += (i == 0 ? " " : ", ") + robot.label + " (" + distance + ", " + robot.role;
    if (!robot.activity.empty()) text += ", " + robot.activity;
    text += ")";
  }
  return text;
}

}  // namespace fourlegs::game_controller
