// robot_agent: one robot. A thin shell around the onboard stack (stack/robot_stack.hpp): each
// sensor frame goes through vision, world model, behaviour and actuation, and its answer goes
// back as the frame's command; every 5 frames (reference-facts: the 2005 rate) it shares its
// team message, never while penalised.
//
// In lock-step (DESIGN.md "Clock modes") its step for frame N uses exactly the game state and the
// teammates' messages of frame N - d (frame_delivery.hpp): the simulator says with each frame who
// was in for the one before, and the robot waits for those samples, with the net/faults plan of
// their frame deciding per (seed, frame, sender, receiver) which of them the radio lost. In real
// time it uses whatever has arrived, as a 2005 robot did.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/frame_delivery.hpp>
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
#include <thread>
#include <utility>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;

constexpr auto kWaitSlice = std::chrono::milliseconds(20);
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);
// A sensor frame this many frames or fewer behind the last one is a copy sent again (a robot
// joining, docs/determinism.md); further behind, a new simulator counting from 0.
constexpr uint32_t kResentFrames = 8;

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
        slot_(league::slot_of(team, player)),
        lockstep_(config.clock == comms::ClockMode::Lockstep),
        frame_faults_(lockstep_ && config.fault_injection),
        state_delivery_(slot_, static_cast<uint32_t>(config.radio_delay_frames), frame_faults_),
        team_delivery_(slot_, static_cast<uint32_t>(config.radio_delay_frames), frame_faults_),
        participant_(runtime::participant_options(config, name_)),
        sensors_(participant_, {.clock = clock_, .team = team_, .player = player_}),
        commands_(participant_, {.clock = clock_}),
        game_state_(participant_, {.clock = clock_}, [this](const GameState& s) { on_game_state(s); }),
        team_inbox_(participant_, {.clock = clock_, .team = team_},
                    [this](const TeamMessage& m) { on_team_message(m); }),
        team_outbox_(participant_, {.clock = clock_, .team = team_}),
        faults_(participant_, {}, [this](const NetFaults& plan) { on_plan(plan); }),
        stack_(team, player, behaviour_of(config, team), perception::ColourTable::load(colour_table_path)) {
    // DESIGN.md: liveliness with a lease, so a dead robot is noticed by its teammates: a lost
    // teammate is forgotten at once rather than 45 frames after its last message (7.5).
    runtime::watch_peers(participant_, status_dirty_, [this](const std::string& peer) {
      if (lockstep_) return;  // lock-step: a teammate is lost at the frame it stops answering (lockstep_inputs)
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
      if (!lockstep_) drain_inboxes();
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
    const uint32_t n = frame.header().frame();
    // A frame the simulator sent again while this robot joined, arriving after it was answered.
    if (frames_ > 0 && n <= last_frame_ && last_frame_ - n <= kResentFrames) return;
    if (lockstep_) {
      if (frames_ > 0 && n < last_frame_) new_world(n);
      if (frames_ == 0) {
        wait_until_connected(frame.previous().with_controller());
        team_delivery_.start_at(n);
      }
      members_.record(frame.previous());
    }
    ++frames_;
    last_frame_ = n;
    if (lockstep_) {
      lockstep_inputs(n);
    } else {
      drain_inboxes();
    }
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

    // The team message goes out before the command that says so: the simulator tells the team
    // which robots sent one for this frame, and they wait for it (lock-step).
    bool sent = false;
    if (stack::sends_team_message(last_frame_, frames_, output.share)) {
      sent = team_outbox_.write(stack::team_message_from(output.share, team_enum_, player_, last_frame_));
    }
    ActuatorCommand command = stack::actuator_command_from(output.command, team_enum_, player_, last_frame_);
    command.team_message_sent(sent);
    command.first_of_process(frames_ == 1);
    commands_.write(command);
  }

  // DDS threads. In lock-step the samples go to their frame's delivery; in real time to the
  // inboxes the next frame drains.
  void on_game_state(const GameState& state) {
    if (lockstep_) {
      // Only the controller's answers to frames: its state before the first frame is not of one.
      if (state.frame_answer()) state_delivery_.add(state.header().frame(), comms::kControllerSender, state);
      return;
    }
    const std::lock_guard lock(inbox_mutex_);
    states_in_.push_back(state);
  }

  void on_team_message(const TeamMessage& message) {
    if (message.team() == team_ && message.player() == player_) return;  // our own, looped back
    if (lockstep_) {
      team_delivery_.add(message.header().frame(), league::slot_of(message.team(), message.player()), message);
      return;
    }
    const std::lock_guard lock(inbox_mutex_);
    messages_in_.push_back(message);
  }

  void on_plan(const NetFaults& plan) {
    ++faults_received_;
    plans_.add(plan);
  }

  void use_game_state(const GameState& state, uint32_t frame) {
    ++game_states_;
    last_game_state_ = static_cast<int>(state.state());
    game_info_ = stack::game_info_from(state, team_enum_, player_, frame);
  }

  void use_team_message(const TeamMessage& message, uint32_t frame) {
    auto report = stack::teammate_report_from(message, team_enum_, player_, frame);
    if (!report) return;
    ++teammates_heard_[std::to_string(message.player())];
    pending_reports_.push_back(*report);
  }

  void drain_inboxes() {
    std::vector<GameState> states;
    std::vector<TeamMessage> messages;
    {
      const std::lock_guard lock(inbox_mutex_);
      states.swap(states_in_);
      messages.swap(messages_in_);
    }
    for (const auto& state : states) use_game_state(state, last_frame_);
    for (const auto& message : messages) use_team_message(message, last_frame_);
  }

  // Lock-step, step n: the team messages of frame n - d and the newest game state sent by then,
  // waited for as the simulator's FrameMembers of that frame say, judged under the net/faults
  // plan of their frame.
  void lockstep_inputs(uint32_t n) {
    const auto d = static_cast<uint32_t>(config_.radio_delay_frames);
    const auto frame_timeout = std::chrono::milliseconds(config_.frame_timeout_ms);
    const auto stop = [] { return runtime::shutdown_requested(); };
    // A robot behind the simulator (frozen, catching up on queued frames) takes what is there:
    // its run is not reproducible anyway, and waiting on every old frame it would never catch up.
    // A copy of this frame (sent again while it joined) is not a newer one.
    const bool behind = sensors_.any_queued([n](const SensorFrame& queued) { return queued.header().frame() > n; });
    if (behind) ++steps_behind_;
    if (n >= d && !behind) {
      const uint32_t m = n - d;
      if (const FrameMembers* members = members_.find(m)) {
        comms::SenderMask mates = 0;
        for (int mate = 1; mate <= league::kPlayersPerTeam; ++mate) {
          const int slot = league::slot_of(team_enum_, mate);
          if (slot != slot_ && (members->team_messages() & (1u << slot)) != 0) mates |= comms::sender_bit(slot);
        }
        if (frame_faults_) wait_for_plan(members->net_revision(), frame_timeout);
        report_late(m, "team messages", team_delivery_.wait_for(m, mates, frame_timeout, stop));
        // The newest game state the controller had sent when it answered frame m.
        if (members->controller()) {
          const uint32_t sent = members->state_frame();
          report_late(sent, "game state",
                      state_delivery_.wait_for(sent, comms::sender_bit(comms::kControllerSender), frame_timeout, stop));
        }
        lost_by_members(m);
      }
    }
    const auto plan_of = [this](uint32_t frame) -> std::shared_ptr<const NetFaults> {
      const FrameMembers* members = members_.find(frame);
      if (!members) return nullptr;
      auto plan = plans_.find(members->net_revision());
      return plan ? std::make_shared<const NetFaults>(std::move(*plan)) : nullptr;
    };
    const auto controller_of = [this](uint32_t frame) -> std::optional<comms::SenderMask> {
      const FrameMembers* members = members_.find(frame);
      if (!members) return std::nullopt;
      return members->controller() ? comms::sender_bit(comms::kControllerSender) : 0;
    };
    const auto senders_of = [this](uint32_t frame) -> std::optional<comms::SenderMask> {
      const FrameMembers* members = members_.find(frame);
      if (!members) return std::nullopt;
      return members->team_messages();
    };
    for (const auto& state : state_delivery_.take_for_step(n, plan_of, controller_of)) use_game_state(state.sample, n);
    for (const auto& message : team_delivery_.take_for_step(n, plan_of, senders_of)) {
      use_team_message(message.sample, n);
    }
  }

  // A teammate that answered frame m - 1 and not frame m has stopped (killed, or frozen by the
  // simulator): it is forgotten at that frame, in every run alike (thesis 7.5).
  void lost_by_members(uint32_t m) {
    if (m == 0) return;
    const FrameMembers* before = members_.find(m - 1);
    const FrameMembers* now = members_.find(m);
    if (!before || !now) return;
    for (int mate = 1; mate <= league::kPlayersPerTeam; ++mate) {
      const int slot = league::slot_of(team_enum_, mate);
      const unsigned bit = 1u << slot;
      if (slot != slot_ && (before->commands() & bit) != 0 && (now->commands() & bit) == 0) {
        const std::lock_guard lock(lost_mutex_);
        lost_teammates_.push_back(mate);
      }
    }
  }

  void wait_for_plan(uint32_t revision, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (!plans_.has(revision) && Clock::now() < deadline && !runtime::shutdown_requested()) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (!plans_.has(revision)) {
      ++late_plans_;
      spdlog::warn("net/faults plan {} named for frame {} not heard within {} ms: judged without it", revision,
                   last_frame_, timeout.count());
    }
  }

  void report_late(uint32_t frame, const char* what, comms::SenderMask missing) {
    if (missing == 0) return;
    spdlog::warn("frame {}: {} of frame {} from sender mask {:#x} not in within {} ms: the step goes on without them",
                 last_frame_, what, frame, missing, config_.frame_timeout_ms);
  }

  // The simulator started again (its frames count from 0): what was held belongs to the old world.
  void new_world(uint32_t n) {
    spdlog::warn("sensor frame {} after {}: a new simulator; frame-stamped inputs start again", n, last_frame_);
    members_.clear();
    team_delivery_.new_simulator(n);
    state_delivery_.new_simulator(n);
  }

  // Lock-step, before the first answer: every teammate's team endpoints and the controller's
  // game state are matched, so no sample of the first frames is sent before its reader exists.
  void wait_until_connected(bool with_controller) {
    const runtime::TeamConfig* team = runtime::find_team(config_, team_enum_);
    const size_t robots = team ? static_cast<size_t>(team->robots) : 1;
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.startup_timeout_ms);
    auto connected = [&] {
      return team_inbox_.matched_writers() >= robots &&
             team_outbox_.matched_readers() >= robots + (with_controller ? 1 : 0) &&
             (!with_controller || game_state_.matched_writers() > 0);
    };
    while (!connected() && Clock::now() < deadline && !runtime::shutdown_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!connected()) {
      spdlog::warn(
          "answering the first frame before every teammate and the controller are matched: team writers {} "
          "of {}, team readers {} of {}, game state writers {}",
          team_inbox_.matched_writers(), robots, team_outbox_.matched_readers(), robots + (with_controller ? 1 : 0),
          game_state_.matched_writers());
    }
  }

  nlohmann::json frame_fault_status() const {
    const auto team = team_delivery_.counters();
    const auto state = state_delivery_.counters();
    return {{"enabled", true},
            {"level", "frame"},
            {"received", team.received + state.received},
            {"passed", team.passed + state.passed},
            {"dropped_loss", team.dropped_loss + state.dropped_loss},
            {"dropped_partition", team.dropped_partition + state.dropped_partition},
            {"delayed", team.delayed + state.delayed},
            {"late", team.late + state.late},
            {"stale", team.stale + state.stale},
            {"unannounced", team.unannounced + state.unannounced},
            {"late_plans", late_plans_}};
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
            {"faults_received", faults_received_.load()},
            {"steps_behind", steps_behind_},
            {"peers_alive", participant_.alive_peers()},
            {"peers_missing", participant_.missing_peers(expected_peers_)},
            {"peers_lost", participant_.lost_peers()},
            {"memory", runtime::memory_usage()},
            {"faults", frame_faults_ ? frame_fault_status() : runtime::fault_status(participant_)},
            {"match", runtime::match_status(participant_)},
            {"rejected", runtime::rejected_status({{sensors_.topic(), &sensors_.counters()},
                                                   {game_state_.topic(), &game_state_.counters()},
                                                   {team_inbox_.topic(), &team_inbox_.counters()},
                                                   {faults_.topic(), &faults_.counters()}})},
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
            {"guarded_walks", stack_.player().guarded_walks()},
            {"localisation_glances", stack_.player().localisation_glances()}};
  }

  runtime::MatchConfig config_;
  league::Team team_enum_;
  uint8_t team_;
  uint8_t player_;
  std::string name_;
  runtime::StatusFile status_file_;
  comms::ClockMode clock_;
  int slot_;
  bool lockstep_;
  bool frame_faults_;  // lock-step with match.fault_injection: the plan acts per frame
  // Filled from DDS callbacks: declared before the participant, so they outlive it.
  std::atomic<bool> status_dirty_{true};
  std::mutex lost_mutex_;            // guards lost_teammates_
  std::vector<int> lost_teammates_;  // players lost since the last frame
  std::mutex inbox_mutex_;           // real time: guards the two below
  std::vector<GameState> states_in_;
  std::vector<TeamMessage> messages_in_;
  comms::FrameDelivery<GameState> state_delivery_;
  comms::FrameDelivery<TeamMessage> team_delivery_;
  comms::PlanBook plans_;
  std::atomic<uint64_t> faults_received_{0};
  comms::MembersLog members_;
  uint64_t late_plans_ = 0;
  uint64_t steps_behind_ = 0;  // lock-step steps taken with frames queued behind them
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
