// game_controller: the referee. For now a shell: it steps INITIAL, READY, SET, PLAYING
// through the halves on the simulator's clock and publishes gc/state (2 Hz and on every
// change) and gc/event. The 2005 rules, scripts, console and journal fill it in (issue 4).

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/game_controller/phase_schedule.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <map>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;
using game_controller::Phase;

constexpr auto kBroadcastPeriod = std::chrono::milliseconds(500);  // gc/state at 2 Hz
constexpr auto kLoopPeriod = std::chrono::milliseconds(10);
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);
constexpr uint8_t kNobody = 255;

class GameController {
 public:
  GameController(const runtime::MatchConfig& config, const std::string& status_file)
      : config_(config),
        status_file_(status_file),
        participant_(runtime::participant_options(config, runtime::kGameControllerName)),
        state_writer_(participant_),
        event_writer_(participant_),
        world_(participant_, {.clock = *comms::parse_clock_mode(config.clock)},
               [this](const WorldState& w) { sim_time_ms_ = w.sim_time_ms(); }),
        team_messages_(participant_),
        faults_writer_(participant_),
        control_writer_(participant_) {
    runtime::watch_peers(participant_, status_dirty_);
  }

  void run() {
    publish_state();
    auto last_broadcast = Clock::now();
    while (!runtime::wait_for_shutdown(kLoopPeriod)) {
      for (const auto& message : team_messages_.take_all()) {
        ++heard_[runtime::agent_name(message.team() == 0 ? "blue" : "red", message.player())];
      }
      const auto scheduled = game_controller::scheduled_state(config_, sim_time_ms_.load());
      const bool changed = scheduled.phase != current_.phase || scheduled.first_half != current_.first_half;
      const bool second_changed = scheduled.secs_remaining != current_.secs_remaining;
      if (changed) announce_change(current_, scheduled);
      current_ = scheduled;
      if (changed || second_changed || Clock::now() - last_broadcast >= kBroadcastPeriod) {
        publish_state();
        last_broadcast = Clock::now();
      }
      if (status_dirty_ || Clock::now() - last_status_ >= kStatusPeriod) write_status();
    }
    write_status();
  }

 private:
  Header header() const {
    Header h;
    h.frame(static_cast<uint32_t>(sim_time_ms_.load() * 30 / 1000));
    h.sender().kind(PROCESS_GAME_CONTROLLER);
    return h;
  }

  // Kick-off goes to blue in the first half and to red in the second (half time changes it).
  uint8_t kick_off_team() const { return current_.first_half ? TEAM_BLUE : TEAM_RED; }

  void announce_change(const game_controller::ScheduledState& from, const game_controller::ScheduledState& to) {
    ++revision_;
    spdlog::info("{} -> {} ({} half)", game_controller::phase_name(from.phase), game_controller::phase_name(to.phase),
                 to.first_half ? "first" : "second");
    GameEvent event;
    event.header(header());
    event.revision(revision_);
    event.game_time_ms(static_cast<uint32_t>(to.playing_ms));
    event.kind(EVENT_STATE_CHANGE);
    event.team(kNobody);
    event.reason(std::string("state ") + game_controller::phase_name(to.phase) + " by schedule");
    event_writer_.write(event);
  }

  void publish_state() {
    GameState state;
    state.header(header());
    state.revision(revision_);
    state.state(static_cast<GamePhase>(current_.phase));
    state.first_half(current_.first_half);
    state.kick_off_team(kick_off_team());
    state.secs_remaining(current_.secs_remaining);
    state.drop_in_team(kNobody);
    state.game_time_ms(static_cast<uint32_t>(current_.playing_ms));
    for (uint8_t colour = 0; colour < 2; ++colour) {
      state.teams()[colour].team_colour(colour);
      state.teams()[colour].team_number(colour + 1);
    }
    state_writer_.write(state);
    ++states_published_;
  }

  void write_status() {
    status_dirty_ = false;
    last_status_ = Clock::now();
    runtime::write_status_file(status_file_, {
                                                 {"process", runtime::kGameControllerName},
                                                 {"state", game_controller::phase_name(current_.phase)},
                                                 {"first_half", current_.first_half},
                                                 {"secs_remaining", current_.secs_remaining},
                                                 {"sim_time_ms", sim_time_ms_.load()},
                                                 {"states_published", states_published_},
                                                 {"peers_alive", participant_.alive_peers()},
                                                 {"peers_missing", participant_.missing_peers(expected_peers_)},
                                                 {"peers_lost", participant_.lost_peers()},
                                                 {"memory", runtime::memory_usage()},
                                                 {"team_messages_heard", heard_},
                                                 {"team_messages_rejected", team_messages_.counters().rejected.load()},
                                             });
  }

  runtime::MatchConfig config_;
  std::string status_file_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  std::atomic<uint64_t> sim_time_ms_{0};
  std::atomic<bool> status_dirty_{true};
  comms::Participant participant_;
  comms::Writer<GameState> state_writer_;
  comms::Writer<GameEvent> event_writer_;
  comms::Reader<WorldState> world_;
  comms::Reader<TeamMessage> team_messages_;  // monitoring only, both partitions
  comms::Writer<NetFaults> faults_writer_;
  comms::Writer<SimControl> control_writer_;
  game_controller::ScheduledState current_;
  uint32_t revision_ = 0;
  uint64_t states_published_ = 0;
  std::map<std::string, uint64_t> heard_;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kGameControllerName);
  Clock::time_point last_status_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"game_controller: the 2005 referee of a fourlegs match"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  return runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kGameControllerName); },
      [&](const runtime::MatchConfig& config) { GameController(config, options.status_file).run(); });
}
