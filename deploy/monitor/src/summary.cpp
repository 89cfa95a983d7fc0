#include <fourlegs/monitor/summary.hpp>

#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/monitor/top_down.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace fourlegs::monitor {

namespace {

namespace lg = league;

double time_of(uint32_t frame) { return static_cast<double>(frame) / lg::kFramesPerSecond; }

constexpr int kWidth = 1200;
constexpr int kPanelHeight = 210;
constexpr int kTop = 40;
constexpr int kGap = 46;
constexpr int kLeft = 110;
constexpr int kRight = 30;
constexpr double kErrorCeilingCm = 100.0;  // the error panel's top; a larger error is drawn there
const cv::Scalar kBackground{32, 32, 32};
const cv::Scalar kAxis{170, 170, 170};
const cv::Scalar kGrid{70, 70, 70};
const cv::Scalar kText{230, 230, 230};
constexpr int kPlotFont = cv::FONT_HERSHEY_SIMPLEX;

// Player p of a team: lighter shades of the team's colour for higher numbers.
cv::Scalar robot_colour(int slot) {
  const cv::Scalar base = slot < 4 ? kBlueTeamColour : kRedTeamColour;
  const double lift = 0.22 * (slot % 4);
  return {base[0] + (255 - base[0]) * lift, base[1] + (255 - base[1]) * lift, base[2] + (255 - base[2]) * lift};
}

std::string robot_label(int slot) { return std::string(slot < 4 ? "blue " : "red ") + std::to_string(slot % 4 + 1); }

struct Panel {
  cv::Rect area;
  double end_s;
  double y_max;

  int x(double time_s) const {
    return area.x + static_cast<int>(std::lround(area.width * std::clamp(time_s / end_s, 0.0, 1.0)));
  }
  int y(double value) const {
    return area.y + area.height - static_cast<int>(std::lround(area.height * std::clamp(value / y_max, 0.0, 1.0)));
  }
};

Panel panel(int index, double end_s, double y_max) {
  return {cv::Rect(kLeft, kTop + index * (kPanelHeight + kGap), kWidth - kLeft - kRight, kPanelHeight),
          std::max(end_s, 1.0), std::max(y_max, 1.0)};
}

void draw_axes(cv::Mat& image, const Panel& p, const std::string& title, const std::string& unit, int y_ticks) {
  cv::putText(image, title, {p.area.x, p.area.y - 10}, kPlotFont, 0.6, kText, 1, cv::LINE_AA);
  for (int i = 0; y_ticks > 0 && i <= y_ticks; ++i) {
    const double value = p.y_max * i / y_ticks;
    const int y = p.y(value);
    cv::line(image, {p.area.x, y}, {p.area.x + p.area.width, y}, kGrid, 1);
    char text[32];
    std::snprintf(text, sizeof text, value >= 10 || value == std::floor(value) ? "%.0f" : "%.1f", value);
    cv::putText(image, text, {p.area.x - 40, y + 5}, kPlotFont, 0.45, kAxis, 1, cv::LINE_AA);
  }
  cv::putText(image, unit, {8, p.area.y + p.area.height / 2}, kPlotFont, 0.45, kAxis, 1, cv::LINE_AA);
  const double minutes = p.end_s / 60.0;
  const int step = minutes > 24 ? 5 : minutes > 12 ? 2 : 1;
  for (int minute = 0; minute <= static_cast<int>(minutes); minute += step) {
    const int x = p.x(minute * 60.0);
    cv::line(image, {x, p.area.y}, {x, p.area.y + p.area.height}, kGrid, 1);
    cv::putText(image, std::to_string(minute), {x - 4, p.area.y + p.area.height + 16}, kPlotFont, 0.45, kAxis, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, p.area, kAxis, 1);
}

// A value that holds until the next one: horizontal, then vertical.
template <class Points>
void draw_steps(cv::Mat& image, const Panel& p, const Points& points, double end_s, const cv::Scalar& colour) {
  for (size_t i = 0; i < points.size(); ++i) {
    const double until = i + 1 < points.size() ? points[i + 1].first : end_s;
    cv::line(image, {p.x(points[i].first), p.y(points[i].second)}, {p.x(until), p.y(points[i].second)}, colour, 2);
    if (i + 1 < points.size()) {
      cv::line(image, {p.x(until), p.y(points[i].second)}, {p.x(until), p.y(points[i + 1].second)}, colour, 2);
    }
  }
}

void legend(cv::Mat& image, const Panel& p, int index, const std::string& label, const cv::Scalar& colour) {
  const cv::Point at{p.area.x + p.area.width - 110 * (index % 4 + 1), p.area.y - 10 - 14 * (index / 4)};
  cv::line(image, {at.x, at.y - 4}, {at.x + 18, at.y - 4}, colour, 3);
  cv::putText(image, label, {at.x + 22, at.y}, kPlotFont, 0.42, kText, 1, cv::LINE_AA);
}

}  // namespace

void MatchSummary::advance_to(double time_s) {
  now_s_ = std::max(now_s_, time_s);
  while (next_bin_s_ <= now_s_) {
    Count count{next_bin_s_, {0, 0}};
    for (int slot = 0; slot < 8; ++slot) {
      const auto& heard = heard_[static_cast<size_t>(slot)];
      if (next_bin_s_ - heard.time_s <= kRoleFreshS && heard.role == static_cast<int>(lg::Role::Attacker)) {
        ++count.attackers[static_cast<size_t>(slot / 4)];
      }
      auto& n = error_count_[static_cast<size_t>(slot)];
      if (n > 0) {
        errors_[static_cast<size_t>(slot)].push_back({next_bin_s_, error_sum_[static_cast<size_t>(slot)] / n});
        error_sum_[static_cast<size_t>(slot)] = 0;
        n = 0;
      }
    }
    attackers_.push_back(count);
    next_bin_s_ += kBinS;
  }
}

void MatchSummary::on_world(const WorldState& world) {
  advance_to(time_of(world.header().frame()));
  world_ = world;
}

void MatchSummary::on_game(const GameState& game) {
  const double time_s = time_of(game.header().frame());
  advance_to(time_s);
  const int blue = game.teams()[0].score();
  const int red = game.teams()[1].score();
  if (score_.empty() || score_.back().blue != blue || score_.back().red != red) score_.push_back({time_s, blue, red});
  for (int slot = 0; slot < 8; ++slot) {
    const int code = game.teams()[slot / 4].players()[slot % 4].penalty();
    auto& open = open_penalty_[static_cast<size_t>(slot)];
    if (open && open->code != code) {
      open->end_s = time_s;
      penalties_.push_back(*open);
      open.reset();
    }
    if (!open && code != 0) open = Penalty{slot, code, time_s, time_s};
  }
}

void MatchSummary::on_team(const TeamMessage& message) {
  if (message.team() > 1 || message.player() < 1 || message.player() > 4) return;
  const double time_s = time_of(message.header().frame());
  advance_to(time_s);
  const auto slot = static_cast<size_t>(message.team() * 4 + message.player() - 1);
  heard_[slot] = {time_s, message.role()};
  if (!world_ || message.penalised() || !world_->robots()[slot].active()) {
    end_lost_run(slot, last_lost_s_[slot]);
    return;
  }
  const auto team = lg::team_from_code(message.team()).value_or(lg::Team::Blue);
  const auto& pose = message.self().pose();
  const auto believed = lg::team_to_world(lg::Point{pose.x_cm(), pose.y_cm()}, team);
  const auto& truth = world_->robots()[slot].pose();
  const double error = std::hypot(believed.x_cm - truth.x_cm(), believed.y_cm - truth.y_cm());
  if (!std::isfinite(error)) return;
  error_sum_[slot] += error;
  ++error_count_[slot];
  errors_cm_[slot / 4].push_back(error);
  if (error > kLostCm) {
    if (!lost_since_s_[slot]) lost_since_s_[slot] = time_s;
    last_lost_s_[slot] = time_s;
  } else {
    end_lost_run(slot, time_s);
  }
}

void MatchSummary::end_lost_run(std::size_t slot, double end_s) {
  auto& since = lost_since_s_[slot];
  if (!since) return;
  lost_runs_s_[slot / 4].push_back(std::max(0.0, end_s - *since));
  since.reset();
}

MatchSummary::LocalisationFigures MatchSummary::localisation(int team) const {
  LocalisationFigures figures;
  if (team < 0 || team > 1) return figures;
  std::vector<double> errors = errors_cm_[static_cast<std::size_t>(team)];
  figures.samples = errors.size();
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    auto at = [&](double q) { return errors[static_cast<std::size_t>(q * static_cast<double>(errors.size() - 1))]; };
    figures.median_cm = at(0.5);
    figures.p95_cm = at(0.95);
    figures.max_cm = errors.back();
  }
  for (const double run_s : lost_runs_s_[static_cast<std::size_t>(team)]) {
    figures.longest_lost_s = std::max(figures.longest_lost_s, run_s);
    if (run_s > kLostLongS) ++figures.long_lost_runs;
  }
  return figures;
}

void MatchSummary::finish() {
  for (std::size_t slot = 0; slot < lost_since_s_.size(); ++slot) end_lost_run(slot, last_lost_s_[slot]);
  for (auto& open : open_penalty_) {
    if (!open) continue;
    open->end_s = now_s_;
    penalties_.push_back(*open);
    open.reset();
  }
}

cv::Mat MatchSummary::render() const {
  const int height = kTop + 4 * (kPanelHeight + kGap);
  cv::Mat image(height, kWidth, CV_8UC3, kBackground);
  const double end_s = std::max(now_s_, 1.0);

  int max_score = 1;
  for (const auto& change : score_) max_score = std::max({max_score, change.blue, change.red});
  const Panel score = panel(0, end_s, max_score);
  draw_axes(image, score, "score", "goals", std::min(max_score, 5));
  for (int colour = 0; colour < 2; ++colour) {
    std::vector<std::pair<double, double>> points{{0.0, 0.0}};
    for (const auto& change : score_) points.emplace_back(change.time_s, colour == 0 ? change.blue : change.red);
    draw_steps(image, score, points, end_s, colour == 0 ? kBlueTeamColour : kRedTeamColour);
    legend(image, score, colour, colour == 0 ? "blue" : "red", colour == 0 ? kBlueTeamColour : kRedTeamColour);
  }

  const Panel attackers = panel(1, end_s, 4);
  draw_axes(image, attackers, "attackers per team (thesis 6.3: one)", "robots", 4);
  for (int colour = 0; colour < 2; ++colour) {
    std::vector<std::pair<double, double>> points;
    for (const auto& count : attackers_) {
      points.emplace_back(count.time_s, count.attackers[static_cast<size_t>(colour)] + (colour == 0 ? 0.04 : -0.04));
    }
    draw_steps(image, attackers, points, end_s, colour == 0 ? kBlueTeamColour : kRedTeamColour);
    legend(image, attackers, colour, colour == 0 ? "blue" : "red", colour == 0 ? kBlueTeamColour : kRedTeamColour);
  }

  const Panel errors = panel(2, end_s, kErrorCeilingCm);
  draw_axes(image, errors, "localisation error: believed against true position", "cm", 4);
  for (int slot = 0; slot < 8; ++slot) {
    const auto& series = errors_[static_cast<size_t>(slot)];
    if (series.empty()) continue;
    for (size_t i = 1; i < series.size(); ++i) {
      if (series[i].time_s - series[i - 1].time_s > 1.5 * kBinS) continue;  // not heard: a gap
      cv::line(image, {errors.x(series[i - 1].time_s), errors.y(series[i - 1].error_cm)},
               {errors.x(series[i].time_s), errors.y(series[i].error_cm)}, robot_colour(slot), 1, cv::LINE_AA);
    }
    legend(image, errors, slot, robot_label(slot), robot_colour(slot));
  }

  const Panel timeline = panel(3, end_s, 8);
  draw_axes(image, timeline, "penalties", "", 0);
  const int row = timeline.area.height / 8;
  for (int slot = 0; slot < 8; ++slot) {
    const int y = timeline.area.y + slot * row;
    cv::putText(image, robot_label(slot), {timeline.area.x - 62, y + row - 8}, kPlotFont, 0.42, robot_colour(slot), 1,
                cv::LINE_AA);
  }
  for (const auto& penalty : penalties_) {
    const int y = timeline.area.y + penalty.slot * row;
    const cv::Rect bar(cv::Point(timeline.x(penalty.start_s), y + 3),
                       cv::Point(std::max(timeline.x(penalty.end_s), timeline.x(penalty.start_s) + 2), y + row - 3));
    cv::rectangle(image, bar, robot_colour(penalty.slot), cv::FILLED);
    const auto name = lg::penalty_name(static_cast<lg::Penalty>(penalty.code));
    cv::putText(image, std::string(name), {bar.x + 2, bar.y + bar.height - 4}, kPlotFont, 0.35, kText, 1, cv::LINE_AA);
  }
  cv::putText(image, "game minutes", {kWidth / 2 - 50, height - 8}, kPlotFont, 0.5, kAxis, 1, cv::LINE_AA);
  return image;
}

}  // namespace fourlegs::monitor
