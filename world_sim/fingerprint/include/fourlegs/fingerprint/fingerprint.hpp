#pragma once
// The world's fingerprint (DESIGN.md, "Clock modes"; docs/determinism.md): world_sim hashes the
// state of every frame after its step, part by part, and chains the frames, so two runs of a
// match can be compared frame by frame. Values are hashed by their exact bits: two runs
// fingerprint alike only when they agree to the last bit.

#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::fingerprint {

inline constexpr int kSlots = league::kRobotSlots;

// 64-bit FNV-1a, fed value by value. A double is fed by its bits, with -0 as +0 and every NaN
// as one NaN, so that equal values hash alike.
class Hasher {
 public:
  Hasher& add(std::uint64_t value);
  Hasher& add(double value);
  Hasher& add(bool value) { return add(static_cast<std::uint64_t>(value)); }
  Hasher& add(int value) { return add(static_cast<std::uint64_t>(static_cast<std::int64_t>(value))); }
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

// The parts of one frame's state, each hashed on its own, and the chain after the frame.
struct FrameDigest {
  std::uint32_t frame = 0;
  std::uint64_t chain = 0;
  std::uint64_t ball = 0;     // position and velocity
  std::uint64_t holder = 0;   // who holds the ball and for how long, who touched it last
  std::uint64_t referee = 0;  // every referee request carried out or refused so far (not pauses)
  // Lock-step, the frame before (what a step of this frame reads with d = 1): the controller's
  // answer (phase, half, score, kick-off, drop-in, time, penalties, formations), and who was in
  // (FrameMembers: which robots answered, which sent a team message, whether the controller
  // answered). 0 in real time.
  std::uint64_t game = 0;
  std::uint64_t delivery = 0;
  std::array<std::uint64_t, kSlots> robots{};  // each slot's body and head; 0: not in the match
  friend bool operator==(const FrameDigest&, const FrameDigest&) = default;
};

// The chain of a run: frame by frame, with a checkpoint every 30 s of simulated time.
class Fingerprint {
 public:
  static constexpr std::uint32_t kCheckpointFrames = 30 * league::kFramesPerSecond;
  struct Checkpoint {
    std::uint32_t frame = 0;
    std::uint64_t chain = 0;
  };

  // Chains a frame's parts onto the frames before; returns the digest with its chain set.
  FrameDigest add(FrameDigest digest);
  std::uint64_t chain() const { return chain_; }
  std::optional<std::uint32_t> last_frame() const { return last_frame_; }
  // The chain after frames 900, 1800, ... (every kCheckpointFrames).
  const std::vector<Checkpoint>& checkpoints() const { return checkpoints_; }

 private:
  std::uint64_t chain_ = 0;
  std::optional<std::uint32_t> last_frame_;
  std::vector<Checkpoint> checkpoints_;
};

// 16 lower-case hex digits; parse_hash reads them back (nothing else).
std::string hash_text(std::uint64_t hash);
std::optional<std::uint64_t> parse_hash(std::string_view text);

// The trace file world_sim writes (world.fingerprint in the run folder): a header line, then
// one line per frame: the frame number and the chain, ball, holder, referee, game, delivery and
// robot-slot hashes in hex, separated by spaces.
std::string trace_header();
std::string trace_line(const FrameDigest& digest);
// One line of a trace; an error names what is wrong with it.
struct ParsedLine {
  std::optional<FrameDigest> digest;  // empty for the header or a blank line
  std::string error;
};
ParsedLine parse_trace_line(std::string_view line);

}  // namespace fourlegs::fingerprint
