#pragma once
// Kicks (thesis 5.2.1 action types; Algorithms 4.8 and 4.9 choose the kicks from a grab) and the
// executor that owns an ongoing kick, so behaviour knows when the motion ends.

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::actuation {

// Codes are the IDL's ActuatorCommand.kick, shared with the simulator's Kick enum.
enum class Kick : std::uint8_t {
  None = 0,
  PawKick = 1,       // thesis 5.2.1: with the paw while walking
  UpennLeft = 2,     // UPenn side swipe with the left leg: the ball goes to the robot's right
  UpennRight = 3,    // ... with the right leg: the ball goes left (Algorithms 4.8, 5.2)
  HeadTap = 4,       // Algorithm 4.8: the shot when lined up with the best gap
  NubotForward = 5,  // Algorithm 4.9: the clearing kick of the defensive third
  SoftTap = 6,
  GapKick = 7,  // Algorithm 4.9: through the gap between obstacles
  Release = 8,  // thesis 4.2.7: let the ball roll ahead and walk on after it
};
inline constexpr std::uint8_t kLastKickCode = static_cast<std::uint8_t>(Kick::Release);

// nullopt for a code that names no kick.
std::optional<Kick> kick_from_code(std::uint8_t code);
std::string_view kick_name(Kick kick);

// How many vision frames the motion lasts (reference-facts, "Grab, approach and dribble
// constants": head tap 28, NUBot forward kick 24, soft tap 22, UPenn side swipe 15, release 90).
// Reference-facts gives no length for the paw kick and the gap kick; these are the simulator's
// (world_sim ball_handling.cpp): the paw kick is one full step of the default walk (2 x 22 x 8 ms
// = 352 ms, 11 frames), the gap kick 20 frames. None lasts 0.
inline constexpr int kPawKickFrames = 11;
inline constexpr int kUpennSideSwipeFrames = 15;
inline constexpr int kHeadTapFrames = 28;
inline constexpr int kNubotForwardKickFrames = 24;
inline constexpr int kSoftTapFrames = 22;
inline constexpr int kGapKickFrames = 20;
inline constexpr int kReleaseFrames = 90;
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
