#pragma once
// Kicks (thesis 5.2.1 action types; Algorithms 4.8 and 4.9 choose the kicks from a grab) and the
// executor that owns an ongoing kick, so behaviour knows when the motion ends.

#include <fourlegs/ers7/kicks.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::actuation {

// The kicks, their codes and lengths are the ERS-7's kick catalogue (ers7/kicks.hpp), which the
// simulator's ball handling reads too.
using ers7::Kick;
using ers7::kick_from_code;
using ers7::kLastKickCode;
// "unknown" for a code that names no kick.
std::string_view kick_name(Kick kick);

// How many vision frames the motion lasts (ers7::kick_motion); None lasts 0.
inline constexpr int kUpennSideSwipeFrames = ers7::kick_motion(Kick::UpennLeft).length_frames;
inline constexpr int kHeadTapFrames = ers7::kick_motion(Kick::HeadTap).length_frames;
int kick_duration_frames(Kick kick);

enum class KickVerdict : std::uint8_t {
  Started,
  Busy,    // a kick is running: the request is dropped, as the kick motion runs to its end
  NoKick,  // Kick::None or an unknown kick
};

// Owns the state of an ongoing kick. A kick requested in frame N is sent in frame N's output
// only, and is busy for frames N .. N + duration - 1, so a request in frame N + duration starts
// the next kick. The simulator counts the same way (the accepting update is the motion's first
// frame) and ignores requests while a motion runs, so sending the kick once keeps both in step.
class KickExecutor {
 public:
  KickVerdict request(Kick kick);
  // Ends the frame: returns the kick to send in this frame's output (the one started in this
  // frame, else Kick::None) and advances the motion by one frame.
  Kick end_frame();

  bool busy() const { return active_ != Kick::None; }
  Kick active() const { return active_; }
  // Frames of the running kick still to come, this one included; 0 when idle.
  int frames_remaining() const;

  std::uint64_t kicks_started() const { return kicks_started_; }
  std::uint64_t requests_while_busy() const { return requests_while_busy_; }
  std::uint64_t invalid_requests() const { return invalid_requests_; }

 private:
  Kick active_ = Kick::None;
  int frames_done_ = 0;
  bool started_this_frame_ = false;
  std::uint64_t kicks_started_ = 0;
  std::uint64_t requests_while_busy_ = 0;
  std::uint64_t invalid_requests_ = 0;
};

}  // namespace fourlegs::actuation
