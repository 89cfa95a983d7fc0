// robot_agent: one robot. A thin shell around the onboard stack (stack/robot_stack.hpp): each
// sensor frame goes through vision, world model, behaviour and actuation, and its answer goes
// back as the frame's command; every 5 frames (reference-facts: the 2005 rate) it shares its
// team message, never while penalised.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/localisation/ball_filter.hpp>
#include <fourlegs/probe/probe.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>
#include <fourlegs/stack/robot_idl.hpp>
#include <fourlegs/stack/robot_stack.hpp>

#include <spdlog/spdlog.h>

#include <iostream>
#include <map>
#include <mutex>
#include <string_view>
#include <utility>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;

constexpr auto kWaitSlice = std::chrono::milliseconds(20);
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);

class RobotAgent {
 public:
  RobotAgent(const runtime::MatchConfig& config, league::Team team, int player, std::string status_file,
             const std::string& colour_table_path)
      : config_(config),
        team_enum_(team),
        team_(static_cast<uint8_t>(team)),
        player_(static_cast<uint8_t>(player)),
        name_(runtime::agent_name(team, player)),
        status_file_(std::move(status_file)),
        clock_(config.clock),
        participant_(runtime::participant_options(config, name_)),
        sensors_(participant_, {.clock = clock_, .team = team_, .player = player_}),
        commands_(participant_, {.clock = clock_}),
        game_state_(participant_),
        team_inbox_(participant_, {.team = team_}),
        team_outbox_(participant_, {.team = team_}),
        faults_(participant_),
        stack_(team, player, behaviour_of(config, team), perception::ColourTable::load(colour_table_path)) {
    // DESIGN.md: liveliness with a lease, so a dead robot is noticed by its teammates: a lost
    // teammate is forgotten at once rather than 45 frames after its last message (7.5).
    runtime::watch_peers(participant_, status_dirty_, [this](const std::string& peer) {
      for (int mate = 1; mate <= league::kPlayersPerTeam; ++mate) {
        if (mate != player_ && peer == runtime::agent_name(team_enum_, mate)) {
          const std::lock_guard lock(lost_mutex_);
          lost_teammates_.push_back(mate);
        }
      }
    });
  }

  void run() {
    while (!runtime::shutdown_requested()) {
      if (auto frame = sensors_.wait(kWaitSlice)) on_frame(*frame);
      drain_inboxes();
      if (status_dirty_ || Clock::now() - last_status_ >= kStatusPeriod) write_status();
    }
    write_status(true);
  }

 private:
  static league::Behaviour behaviour_of(const runtime::MatchConfig& config, league::Team team) {
    const runtime::TeamConfig* entry = runtime::find_team(config, team);
    return entry ? entry->behaviour : league::Behaviour::Thesis;
  }

  void on_frame(const SensorFrame& frame) {
    ++frames_;
    last_frame_ = frame.header().frame();
    drain_inboxes();
    stack::StackInput input = stack::stack_input_from(frame);
    input.new_reports = std::move(pending_reports_);
    pending_reports_.clear();
    input.game = game_info_;
    {
      const std::lock_guard lock(lost_mutex_);
      input.teammates_lost = std::move(lost_teammates_);
      lost_teammates_.clear();
    }
    teammates_lost_ += input.teammates_lost.size();
    const stack::StackOutput output = stack_.step(input);

    commands_.write(stack::actuator_command_from(output.command, team_enum_, player_, last_frame_));
    if (stack::sends_team_message(last_frame_, frames_, output.share)) {
      team_outbox_.write(stack::team_message_from(output.share, team_enum_, player_, last_frame_));
    }
  }

  void drain_inboxes() {
    for (const auto& state : game_state_.take_all()) {
      ++game_states_;
      last_game_state_ = static_cast<int>(state.state());
      game_info_ = stack::game_info_from(state, team_enum_, player_, last_frame_);
    }
    for (const auto& message : team_inbox_.take_all()) {
      auto report = stack::teammate_report_from(message, team_enum_, player_, last_frame_);
      if (!report) continue;  // our own message, looped back
      ++teammates_heard_[std::to_string(message.player())];
      pending_reports_.push_back(*report);
    }
    faults_received_ += faults_.take_all().size();
  }

  void write_status(bool last = false) {
    status_dirty_ = false;
    last_status_ = Clock::now();
    const auto command_counts = comms::snapshot(commands_.counters());
    const auto sensor_counts = comms::snapshot(sensors_.counters());
    const auto inbox_counts = comms::snapshot(team_inbox_.counters());
    status_file_.write(
        {
            {"process", name_},
            {"team", league::team_name(static_cast<league::Team>(team_))},
            {"player", player_},
            {"frames", frames_},
            {"last_frame", last_frame_},
            {"game_states_received", game_states_},
            {"last_game_state", last_game_state_},
            {"teammates_heard", teammates_heard_},
            {"teammates_lost", teammates_lost_},
            {"team_messages_sent", comms::snapshot(team_outbox_.counters()).sent},
            {"team_messages_rejected", inbox_counts.rejected},
            {"sensors", {{"received", sensor_counts.received}, {"rejected", sensor_counts.rejected}}},
            {"commands_sent", command_counts.sent},
            {"faults_received", faults_received_},
            {"peers_alive", participant_.alive_peers()},
            {"peers_missing", participant_.missing_peers(expected_peers_)},
            {"peers_lost", participant_.lost_peers()},
            {"memory", runtime::memory_usage()},
            {"faults", runtime::fault_status(participant_)},
            {"world_model", world_model_status()},
        },
        last);
  }

  static double frames_to_s(uint64_t frames) { return static_cast<double>(frames) * localisation::kFrameSeconds; }

  nlohmann::json world_model_status() const {
    const auto& model = stack_.world_model();
    return {{"pose", {model.self.pose.x_cm, model.self.pose.y_cm, model.self.pose.heading_deg}},
            {"position_variance_cm2", model.self.position_variance_cm2},
            {"ball_visible", model.ball.visible},
            {"ball_lost_frames", model.ball.lost_frames},
            {"ball", {model.ball.global.x_cm, model.ball.global.y_cm}},
            {"role", league::role_name(stack_.player().role())},
            {"images_dropped", stack_.vision().dropped_images()},
            {"activity", stack_.player().activity()},
            {"activity_unchanged_s", frames_to_s(stack_.player().activity_unchanged_frames())},
            {"still_s", frames_to_s(stack_.player().still_frames())},
            {"escapes", stack_.player().escapes()},
            {"no_progress_reselections", stack_.player().no_progress_reselections()},
            {"grabs", {{"attempts", stack_.player().grab_attempts()}, {"successes", stack_.player().grabs()}}},
            {"guarded_walks", stack_.player().guarded_walks()}};
  }

  runtime::MatchConfig config_;
  league::Team team_enum_;
  uint8_t team_;
  uint8_t player_;
  std::string name_;
  runtime::StatusFile status_file_;
  comms::ClockMode clock_;
  std::atomic<bool> status_dirty_{true};  // set from DDS callbacks: outlives the participant
  std::mutex lost_mutex_;                 // the same: lost_teammates_ is filled on a DDS thread
  std::vector<int> lost_teammates_;       // players lost since the last frame
  comms::Participant participant_;
  comms::Reader<SensorFrame> sensors_;
  comms::Writer<ActuatorCommand> commands_;
  comms::Reader<GameState> game_state_;
  comms::Reader<TeamMessage> team_inbox_;
  comms::Writer<TeamMessage> team_outbox_;
  comms::Reader<NetFaults> faults_;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, name_);
  uint64_t frames_ = 0;
  uint32_t last_frame_ = 0;
  uint64_t game_states_ = 0;
  int last_game_state_ = -1;
  std::map<std::string, uint64_t> teammates_heard_;
  uint64_t faults_received_ = 0;
  Clock::time_point last_status_;
  stack::RobotStack stack_;
  localisation::GameInfo game_info_;
  std::vector<localisation::TeammateReport> pending_reports_;
  uint64_t teammates_lost_ = 0;
};

}  // namespace

// Only CLI11 setup errors and allocation can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  // `robot_agent probe`: the behaviour probe of DESIGN.md (docs/probe.md), no DDS.
  if (argc >= 2 && std::string_view(argv[1]) == "probe") return probe::run_probe(std::cin, std::cout, std::cerr);
  CLI::App app{"robot_agent: one fourlegs robot with its full onboard stack"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  std::string team_text;
  int player = 0;
  std::string colour_table = perception::default_colour_table_path().string();
  app.add_option("--colour-table", colour_table, "the colour calibration (docs/perception.md)");
  app.add_option("--team", team_text, "blue or red")->required()->check(CLI::IsMember({"blue", "red"}));
  app.add_option("--player", player, "player number 1-4 (1 is the goalie)")
      ->required()
      ->check(CLI::Range(1, league::kPlayersPerTeam));
  return runtime::run_shell(
      app, options, argc, argv, [&] { return runtime::agent_name(*league::parse_team(team_text), player); },
      [&](const runtime::MatchConfig& config) {
        RobotAgent(config, *league::parse_team(team_text), player, options.status_file, colour_table).run();
      });
}
