#pragma once
// Each DDS test gets a domain of its own, so tests running in parallel never hear each other.

#include <fourlegs/comms/endpoint.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace fourlegs::comms::testing {

using namespace std::chrono_literals;

inline int test_domain() {
  static const int domain = pick_free_domain(static_cast<uint32_t>(getpid()) * 2654435761u);
  return domain;
}

// Polls `condition` until it holds or `timeout` passes.
template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout = 5000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return condition();
}

inline TeamMessage team_message(uint8_t team, uint8_t player) {
  TeamMessage message;
  message.team(team);
  message.player(player);
  message.header().sender().kind(PROCESS_ROBOT_AGENT);
  message.header().sender().team(team);
  message.header().sender().player(player);
  message.self().pose().x_cm(100);
  message.self().pose().y_cm(200);
  message.self().pose().heading_deg(90);
  return message;
}

inline GameState game_state(uint32_t revision) {
  GameState state;
  state.revision(revision);
  state.header().sender().kind(PROCESS_GAME_CONTROLLER);
  state.state(STATE_PLAYING);
  state.drop_in_team(255);
  for (uint8_t colour = 0; colour < 2; ++colour) state.teams()[colour].team_colour(colour);
  return state;
}

inline SensorFrame sensor_frame(uint8_t team, uint8_t player) {
  SensorFrame frame;
  frame.team(team);
  frame.player(player);
  frame.header().sender().kind(PROCESS_WORLD_SIM);
  frame.image_width(CAMERA_WIDTH);
  frame.image_height(CAMERA_HEIGHT);
  frame.image_yuv422(std::vector<uint8_t>(CAMERA_IMAGE_BYTES, 128));
  return frame;
}

}  // namespace fourlegs::comms::testing
