#pragma once
// What the live monitor shows (docs/monitor.md), kept up to date from the match's topics and
// turned into one JSON frame for the page: the truth (sim/world), each robot's belief and word
// (team/message: believed pose and ball, in the world frame, role, time to reach ball, lost-ball
// flag, activity), the referee's game (gc/state: score, state, half, clock, penalties), and the
// latest events and console answers (gc/event). The launcher feeds it live, `fourlegs replay`
// from a match log. Thread-safe: fed on one thread, read by the server's.

#include <fourlegs/idl/game_event.h>
#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/idl/world_state.h>

#include <nlohmann/json.hpp>

#include <array>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace fourlegs::monitor {

class LiveState {
 public:
  static constexpr size_t kEventsKept = 30;
  static constexpr size_t kConsoleKept = 30;

  void on_world(const WorldState& world);
  void on_game(const GameState& game);
  void on_team(const TeamMessage& message);
  void on_event(const GameEvent& event);
  // Forgets everything (a replay that seeks back starts again from there).
  void clear();

  // The frame the page draws; `extra` (the replay's position, say) is merged on top.
  nlohmann::json frame(const nlohmann::json& extra = nlohmann::json::object()) const;
  // The field's geometry for the page (cm, world frame), sent once per connection.
  static nlohmann::json field();

 private:
  mutable std::mutex mutex_;
  std::optional<WorldState> world_;
  std::optional<GameState> game_;
  std::array<std::optional<TeamMessage>, 8> team_;  // slot = team * 4 + player - 1
  std::deque<nlohmann::json> events_;
  std::deque<nlohmann::json> console_;
};

}  // namespace fourlegs::monitor
