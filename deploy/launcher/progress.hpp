#pragma once
// The progress line of a running match on a terminal: one line, rewritten at most once a second,
// with the game time, the half and its clock, the state, the score and the speed in times real
// time. Every other line the launcher prints first clears it, so it never mixes with them. When
// the output is not a terminal (a file, a pipe, a test) it prints nothing.

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace fourlegs::launcher {

// What the line shows; the launcher fills it from gc/state and sim/world.
struct ProgressFacts {
  uint32_t game_time_ms = 0;
  bool first_half = true;
  uint32_t secs_remaining = 0;
  std::string state;
  int blue = 0;
  int red = 0;
  double speed = 0;  // game seconds per wall second since the last line; 0: not shown
};

// "game 3:12  first half, 6:48 left  PLAYING  blue 1 - 0 red  7.9x real time"
std::string progress_text(const ProgressFacts& facts);

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr auto kPeriod = std::chrono::seconds(1);

  // `on` only when `out` is a terminal (the launcher asks isatty).
  ProgressLine(std::ostream& out, bool on) : out_(out), on_(on) {}

  // Draws the line if a period has passed since the last one (or since the first call, which
  // draws nothing); the speed is the sim time (ms) gone by since then per wall second.
  void update(ProgressFacts facts, uint64_t sim_time_ms, Clock::time_point now = Clock::now());
  // Removes the line (before another line is printed, and at the end).
  void clear();
  bool shown() const { return shown_; }

 private:
  std::ostream& out_;
  bool on_;
  bool shown_ = false;
  bool started_ = false;
  Clock::time_point last_draw_{};
  uint64_t last_sim_time_ms_ = 0;
};

}  // namespace fourlegs::launcher
