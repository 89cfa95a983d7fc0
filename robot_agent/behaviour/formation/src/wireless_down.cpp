#include "fourlegs/formation/wireless_down.hpp"
#include <fourlegs/league/frame_clock.hpp>

namespace fourlegs::formation {

bool is_wireless_down(const WirelessDownInput& input) {
  const bool no_teammate =
      !input.frames_since_teammate_message || *input.frames_since_teammate_message >= kWirelessDownTeammateFrames;
  const bool no_game_controller =
      !input.ms_since_game_controller_data || *input.ms_since_game_controller_data >= kWirelessDownGameControllerMs;
  return no_teammate && no_game_controller;
}

std::optional<role::Role> wireless_down_role(int player) {
  switch (player) {
    case 1: return role::Role::Goalie;
    case 2:
    case 3: return role::Role::Attacker;
    case 4: return role::Role::Defender;
    default: return std::nullopt;
  }
}

void WirelessDownMonitor::on_frame(bool teammate_message_received, bool game_controller_data_received) {
  if (teammate_message_received) {
    frames_since_teammate_message_ = 0;
  } else if (frames_since_teammate_message_) {
    ++*frames_since_teammate_message_;
  }
  if (game_controller_data_received) {
    frames_since_game_controller_data_ = 0;
  } else if (frames_since_game_controller_data_) {
    ++*frames_since_game_controller_data_;
  }
}

WirelessDownInput WirelessDownMonitor::input() const {
  WirelessDownInput input;
  input.frames_since_teammate_message = frames_since_teammate_message_;
  if (frames_since_game_controller_data_) {
    input.ms_since_game_controller_data = league::frames_to_ms(*frames_since_game_controller_data_);
  }
  return input;
}

}  // namespace fourlegs::formation
