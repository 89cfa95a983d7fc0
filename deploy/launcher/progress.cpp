#include "progress.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace fourlegs::launcher {

namespace {

std::string minutes_seconds(uint64_t seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%llu:%02llu", static_cast<unsigned long long>(seconds / 60),
                static_cast<unsigned long long>(seconds % 60));
  return text;
}

// The terminal's "erase the line" after a carriage return.
constexpr const char* kEraseLine = "\r\033[K";

}  // namespace

std::string progress_text(const ProgressFacts& facts) {
  std::string text = "game " + minutes_seconds(facts.game_time_ms / 1000) + "  " +
                     (facts.first_half ? "first half, " : "second half, ") + minutes_seconds(facts.secs_remaining) +
                     " left  " + facts.state + "  blue " + std::to_string(facts.blue) + " - " +
                     std::to_string(facts.red) + " red";
  if (facts.speed > 0) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "  %.1fx real time", facts.speed);
    text += speed;
  }
  return text;
}

void ProgressLine::update(ProgressFacts facts, uint64_t sim_time_ms, Clock::time_point now) {
  if (!on_) return;
  // The first call only notes where the game and the clock stand: every line drawn knows its speed.
  if (!started_) {
    started_ = true;
    last_draw_ = now;
    last_sim_time_ms_ = sim_time_ms;
    return;
  }
  if (now - last_draw_ < kPeriod) return;
  const double wall_s = std::chrono::duration<double>(now - last_draw_).count();
  const double game_s = static_cast<double>(sim_time_ms - std::min(sim_time_ms, last_sim_time_ms_)) / 1000.0;
  facts.speed = game_s / wall_s;
  out_ << kEraseLine << progress_text(facts) << std::flush;
  shown_ = true;
  last_draw_ = now;
  last_sim_time_ms_ = sim_time_ms;
}

void ProgressLine::clear() {
  if (!shown_) return;
  out_ << kEraseLine << std::flush;
  shown_ = false;
}

}  // namespace fourlegs::launcher
