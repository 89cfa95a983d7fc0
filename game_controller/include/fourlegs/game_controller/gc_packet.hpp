#pragma once
// The 2005 RoboCupGameControlData (reference-facts, "Game controller"), broadcast so a tool of that time can follow
// the game: struct version 4, header "RGme", UDP port 3838, every field a uint32
// (spec/reference-facts.md).
//
// Wire layout, 120 bytes, no padding:
//   offset  0  char header[4] = "RGme" (no terminating NUL)
//   offset  4  uint32 version = 4
//   offset  8  uint32 state, firstHalf, kickOffTeam, secsRemaining, dropInTeam, dropInTime
//   offset 32  TeamInfo teams[2], 44 bytes each:
//              uint32 teamNumber, teamColour, score; RobotInfo players[4] = {penalty, secsTillUnpenalised}
// Integers are little-endian: the 2005 GameController sent the C struct as it lay in memory,
// and the ERS-7 (a little-endian MIPS) read it the same way. encode/decode fix the byte order
// explicitly, so the packet is the same on any host.
//
// GcBroadcaster sends only to 127.0.0.1 (DESIGN: the controller talks over loopback only).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace fourlegs::game_controller {

inline constexpr std::array<char, 4> kGcHeader = {'R', 'G', 'm', 'e'};
inline constexpr uint32_t kGcVersion = 4;
inline constexpr uint16_t kGcPort = 3838;
inline constexpr size_t kGcPlayersPerTeam = 4;
// header + 7 uint32 (version .. dropInTime) + 2 teams * (3 + 4 * 2) uint32
inline constexpr size_t kGcPacketBytes = 4 + 7 * 4 + 2 * (3 + kGcPlayersPerTeam * 2) * 4;
static_assert(kGcPacketBytes == 120);

struct GcRobotInfo {
  uint32_t penalty = 0;  // penalty code of reference-facts, 0 = NONE
  uint32_t secs_till_unpenalised = 0;

  bool operator==(const GcRobotInfo&) const = default;
};

struct GcTeamInfo {
  uint32_t team_number = 0;
  uint32_t team_colour = 0;  // BLUE 0, RED 1
  uint32_t score = 0;
  std::array<GcRobotInfo, kGcPlayersPerTeam> players = {};  // [player - 1], player 1 is the goalie

  bool operator==(const GcTeamInfo&) const = default;
};

// The packet's fields after header and version, which encode writes and decode checks.
struct GameControlData {
  uint32_t state = 0;  // INITIAL 0, READY 1, SET 2, PLAYING 3, FINISHED 4
  uint32_t first_half = 1;
  uint32_t kick_off_team = 0;  // team colour
  uint32_t secs_remaining = 0;
  uint32_t drop_in_team = 0;
  uint32_t drop_in_time = 0;  // seconds since the last drop-in
  std::array<GcTeamInfo, 2> teams = {};

  bool operator==(const GameControlData&) const = default;
};

std::array<uint8_t, kGcPacketBytes> encode(const GameControlData& data);
// Empty unless bytes is exactly one packet with header "RGme" and version 4.
std::optional<GameControlData> decode(std::span<const uint8_t> bytes);

// Sends GameControlData as UDP datagrams to 127.0.0.1:port, and nowhere else.
class GcBroadcaster {
 public:
  explicit GcBroadcaster(uint16_t port = kGcPort);
  GcBroadcaster(GcBroadcaster&& other) noexcept;
  GcBroadcaster& operator=(GcBroadcaster&& other) noexcept;
  GcBroadcaster(const GcBroadcaster&) = delete;
  GcBroadcaster& operator=(const GcBroadcaster&) = delete;
  ~GcBroadcaster();

  // False (and counted) when the socket could not be made or the datagram was not sent whole.
  bool send(const GameControlData& data);

  uint16_t port() const { return port_; }
  uint64_t packets_sent() const { return packets_sent_; }
  uint64_t send_failures() const { return send_failures_; }

 private:
  int fd_ = -1;
  uint16_t port_;
  uint64_t packets_sent_ = 0;
  uint64_t send_failures_ = 0;
};

}  // namespace fourlegs::game_controller
