#pragma once

#include <fourlegs/league/frame_clock.hpp>
#include <optional>

#include "fourlegs/role/role.hpp"

// Wireless down strategy, thesis 7.5.

namespace fourlegs::formation {

// "No wireless messages received from the other players in the last 45 vision frames which
// equates to 1.5 seconds, and no game controller data received in the last 2 seconds." The
// 2005 code used 60 frames for the teammates (reference-facts); the thesis wins.
inline constexpr int kWirelessDownTeammateFrames = 45;
inline constexpr double kWirelessDownGameControllerMs = 2000.0;
inline constexpr double kVisionFrameMs = league::kFrameMs;

struct WirelessDownInput {
  std::optional<int> frames_since_teammate_message;     // none: never received one
  std::optional<double> ms_since_game_controller_data;  // none: never received any
};

// Down when no message came in the last 45 frames (45 or more frames since the last one) and
// no controller data in the last 2 s (2000 ms or more).
bool is_wireless_down(const WirelessDownInput& input);

// 7.5's fixed roles: players 2 and 3 attack, 4 defends; 1 stays the goalie. Other numbers:
// none.
std::optional<role::Role> wireless_down_role(int player);

// Counts the frames since the last teammate message and the last controller data, one call per
// vision frame, for is_wireless_down(). Roles return to dynamic the first frame either arrives.
class WirelessDownMonitor {
 public:
  void on_frame(bool teammate_message_received, bool game_controller_data_received);
  WirelessDownInput input() const;
  bool wireless_down() const { return is_wireless_down(input()); }

 private:
  std::optional<int> frames_since_teammate_message_;
  std::optional<int> frames_since_game_controller_data_;
};

}  // namespace fourlegs::formation
