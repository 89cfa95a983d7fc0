// world_sim: the robots' world. It owns the clock (lock-step or real time), steps the ODE
// world of simulation.hpp, publishes one sensor frame per robot per frame (with its rendered
// camera image) and the ground truth, carries out the referee's requests and waits for the
// robots' commands.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>
#include <fourlegs/world_sim/frame_barrier.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <spdlog/spdlog.h>

#include <array>
#include <mutex>
#include <thread>
#include <utility>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;
using world_sim::kRobotSlots;
using world_sim::slot_of;

constexpr auto kStatusPeriod = std::chrono::milliseconds(500);
constexpr auto kPausedPeriod = std::chrono::milliseconds(33);
constexpr uint8_t kNobody = 255;

std::vector<int> match_slots(const runtime::MatchConfig& config) {
  std::vector<int> slots;
  for (const auto& team : config.teams) {
    const int colour = team.colour == "blue" ? 0 : 1;
    for (int player = 1; player <= team.robots; ++player) slots.push_back(slot_of(colour, player));
  }
  std::sort(slots.begin(), slots.end());
  return slots;
}

world_sim::RobotCommand to_robot_command(const ActuatorCommand& command) {
  world_sim::RobotCommand out;
  const auto& walk = command.walk();
  out.walk = {walk.forward(),   walk.left(),           walk.turn_ccw(), walk.cmd_type().to_string(),
              walk.walk_type(), walk.minor_walk_type()};
  out.head = {command.head().tilt_deg(), command.head().pan_deg(), command.head().crane_deg(),
              command.head().mouth_deg()};
  out.kick = command.kick() <= static_cast<uint8_t>(world_sim::Kick::Release)
                 ? static_cast<world_sim::Kick>(command.kick())
                 : world_sim::Kick::None;
  return out;
}

std::optional<world_sim::ControlRequest> to_control_request(const SimControl& control) {
  using Kind = world_sim::ControlRequest::Kind;
  world_sim::ControlRequest request;
  request.slot = control.team() <= 1 && control.player() >= 1 && control.player() <= 4
                     ? slot_of(control.team(), control.player())
                     : -1;
  request.place = {control.place().x_cm(), control.place().y_cm(), control.place().heading_deg()};
  switch (control.command()) {
    case SIM_PLACE_BALL: request.kind = Kind::PlaceBall; break;
    case SIM_PLACE_ROBOT: request.kind = Kind::PlaceRobot; break;
    case SIM_REMOVE_ROBOT: request.kind = Kind::RemoveRobot; break;
    case SIM_RETURN_ROBOT: request.kind = Kind::ReturnRobot; break;
    case SIM_PAUSE: request.kind = Kind::Pause; break;
    case SIM_RESUME: request.kind = Kind::Resume; break;
    case SIM_RESET_KICKOFF:
      request.kind = Kind::ResetKickoff;
      request.kicking_off = static_cast<league::Team>(control.team());
      break;
    default: return std::nullopt;
  }
  return request;
}

class WorldSim {
 public:
  WorldSim(const runtime::MatchConfig& config, std::string status_file)
      : config_(config),
        clock_(*comms::parse_clock_mode(config.clock)),
        status_file_(std::move(status_file)),
        sim_(config.seed, match_slots(config)),
        participant_(runtime::participant_options(config, runtime::kWorldSimName)),
        world_(participant_, {.clock = clock_}),
        commands_(participant_, {.clock = clock_}, [this](const ActuatorCommand& c) { on_command(c); }),
        control_(participant_, {.clock = clock_}) {
    for (int slot : sim_.slots()) {
      barrier_.set_active(slot, true);
      sensors_[static_cast<size_t>(slot)] = std::make_unique<comms::Writer<SensorFrame>>(
          participant_,
          comms::EndpointOptions{
              .clock = clock_, .team = world_sim::team_of_slot(slot), .player = world_sim::player_of_slot(slot)});
    }
    runtime::watch_peers(participant_, status_dirty_);
  }

  void run() {
    if (clock_ == comms::ClockMode::Lockstep) wait_for_robots();
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.realtime_hz));
    auto next_tick = Clock::now();
    last_status_ = Clock::now();
    while (!runtime::shutdown_requested()) {
      apply_control();
      if (sim_.paused()) {
        publish_world();
        runtime::wait_for_shutdown(kPausedPeriod);
        next_tick = Clock::now();
        maybe_write_status();
        continue;
      }
      publish_frame();
      if (clock_ == comms::ClockMode::Lockstep) {
        for (int slot : barrier_.wait(frame_, std::chrono::milliseconds(config_.frame_timeout_ms),
                                      [] { return runtime::shutdown_requested(); })) {
          spdlog::warn("robot slot {} did not answer frame {} within {} ms: marked frozen", slot, frame_,
                       config_.frame_timeout_ms);
          ++frozen_events_;
        }
      } else {
        next_tick += period;
        std::this_thread::sleep_until(next_tick);
      }
      apply_commands();
      sim_.step();
      ++frame_;
      maybe_write_status();
    }
    write_status();
  }

 private:
  // Lock-step waits until every robot is connected (or the startup timeout), so the first
  // frames are not spent freezing robots that are still starting.
  void wait_for_robots() {
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.startup_timeout_ms);
    while (!runtime::shutdown_requested() && Clock::now() < deadline) {
      const bool all_readers = std::all_of(sim_.slots().begin(), sim_.slots().end(), [this](int slot) {
        return sensors_[static_cast<size_t>(slot)]->matched_readers() > 0;
      });
      if (all_readers && commands_.matched_writers() >= sim_.slots().size()) return;
      maybe_write_status();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!runtime::shutdown_requested()) {
      spdlog::warn("starting with {} of {} robots connected", commands_.matched_writers(), sim_.slots().size());
    }
  }

  // DDS thread: keep the newest command per robot; the main thread applies it before a step.
  void on_command(const ActuatorCommand& command) {
    const int slot = slot_of(command.team(), command.player());
    if (!sim_.takes_part(slot)) {
      ++commands_from_strangers_;
      return;
    }
    {
      std::lock_guard lock(commands_mutex_);
      pending_commands_[static_cast<size_t>(slot)] = command;
    }
    barrier_.answered(slot, command.answers_frame());
  }

  void apply_commands() {
    std::array<std::optional<ActuatorCommand>, kRobotSlots> pending;
    {
      std::lock_guard lock(commands_mutex_);
      pending.swap(pending_commands_);
    }
    for (int slot : sim_.slots()) {
      if (const auto& command = pending[static_cast<size_t>(slot)]) sim_.command(slot, to_robot_command(*command));
    }
  }

  void apply_control() {
    for (const auto& control : control_.take_all()) {
      last_control_revision_ = control.revision();
      const auto request = to_control_request(control);
      std::optional<std::string> error =
          request ? sim_.control(*request) : std::optional<std::string>("unknown sim/control command");
      last_control_error_ = error.value_or("");
      if (error) {
        ++control_rejected_;
        spdlog::warn("sim/control request {} refused: {}", control.revision(), *error);
      }
    }
  }

  Header header() const {
    Header h;
    h.frame(frame_);
    h.sender().kind(PROCESS_WORLD_SIM);
    return h;
  }

  void publish_frame() {
    SensorFrame sensor;
    sensor.header(header());
    sensor.sim_time_ms(sim_.physics().sim_time_ms());
    sensor.image_width(CAMERA_WIDTH);
    sensor.image_height(CAMERA_HEIGHT);
    for (int slot : sim_.slots()) {
      const auto state = sim_.robot(slot);
      sim_.render_camera(slot, image_);
      sensor.team(static_cast<uint8_t>(world_sim::team_of_slot(slot)));
      sensor.player(static_cast<uint8_t>(world_sim::player_of_slot(slot)));
      sensor.active(state.on_field);
      sensor.image_yuv422(image_);
      sensor.head().tilt_deg(static_cast<float>(state.head.tilt_deg));
      sensor.head().pan_deg(static_cast<float>(state.head.pan_deg));
      sensor.head().crane_deg(static_cast<float>(state.head.crane_deg));
      sensor.head().mouth_deg(static_cast<float>(state.head.mouth_deg));
      sensor.paw_left(state.paw_left);
      sensor.paw_right(state.paw_right);
      sensor.chest_ir_cm(static_cast<float>(state.chest_ir_cm));
      sensor.rear_leg_effort(static_cast<float>(state.rear_leg_effort));
      sensor.odometry().forward_cm(static_cast<float>(state.odometry_since_last_frame.forward_cm));
      sensor.odometry().left_cm(static_cast<float>(state.odometry_since_last_frame.left_cm));
      sensor.odometry().turn_ccw_deg(static_cast<float>(state.odometry_since_last_frame.turn_ccw_deg));
      sensors_[static_cast<size_t>(slot)]->write(sensor);
    }
    publish_world();
  }

  void publish_world() {
    const auto& physics = sim_.physics();
    WorldState world;
    world.header(header());
    world.sim_time_ms(physics.sim_time_ms());
    const auto ball = physics.ball_position_cm();
    const auto ball_velocity = physics.ball_velocity_cm_s();
    world.ball().x_cm(static_cast<float>(ball.x()));
    world.ball().y_cm(static_cast<float>(ball.y()));
    world.ball().z_cm(static_cast<float>(ball.z()));
    world.ball().vx_cm_s(static_cast<float>(ball_velocity.x()));
    world.ball().vy_cm_s(static_cast<float>(ball_velocity.y()));
    world.ball().vz_cm_s(static_cast<float>(ball_velocity.z()));
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      auto& truth = world.robots()[static_cast<size_t>(slot)];
      truth.team(static_cast<uint8_t>(world_sim::team_of_slot(slot)));
      truth.player(static_cast<uint8_t>(world_sim::player_of_slot(slot)));
      const auto state = physics.robot(slot);
      truth.active(sim_.takes_part(slot) && state.on_field);
      truth.pose().x_cm(static_cast<float>(state.pose.x_cm));
      truth.pose().y_cm(static_cast<float>(state.pose.y_cm));
      truth.pose().heading_deg(static_cast<float>(state.pose.heading_deg));
    }
    const auto set_robot = [](std::optional<int> slot, auto set_team, auto set_player) {
      set_team(slot ? static_cast<uint8_t>(world_sim::team_of_slot(*slot)) : kNobody);
      set_player(slot ? static_cast<uint8_t>(world_sim::player_of_slot(*slot)) : uint8_t{0});
    };
    set_robot(
        physics.last_touch(), [&](uint8_t t) { world.last_touch_team(t); },
        [&](uint8_t p) { world.last_touch_player(p); });
    set_robot(
        physics.ball_holder(), [&](uint8_t t) { world.holder_team(t); }, [&](uint8_t p) { world.holder_player(p); });
    world.holding_ms(physics.holding_ms());
    for (const auto& contact : physics.contacts()) {
      if (world.contacts().size() >= 28) break;
      RobotContact out;
      out.team_a(static_cast<uint8_t>(world_sim::team_of_slot(contact.first_slot)));
      out.player_a(static_cast<uint8_t>(world_sim::player_of_slot(contact.first_slot)));
      out.team_b(static_cast<uint8_t>(world_sim::team_of_slot(contact.second_slot)));
      out.player_b(static_cast<uint8_t>(world_sim::player_of_slot(contact.second_slot)));
      world.contacts().push_back(out);
    }
    world.control_revision(last_control_revision_);
    world.control_error(last_control_error_.substr(0, 128));
    world_.write(world);
  }

  void maybe_write_status() {
    if (!status_dirty_ && Clock::now() - last_status_ < kStatusPeriod) return;
    write_status();
  }

  void write_status() {
    status_dirty_ = false;
    last_status_ = Clock::now();
    uint64_t sensors_sent = 0;
    for (int slot : sim_.slots()) sensors_sent += sensors_[static_cast<size_t>(slot)]->counters().sent.load();
    const auto command_counts = comms::snapshot(commands_.counters());
    const auto clamped = sim_.physics().command_counters();
    runtime::write_status_file(status_file_,
                               {
                                   {"process", runtime::kWorldSimName},
                                   {"clock", config_.clock},
                                   {"frame", frame_},
                                   {"sim_time_ms", sim_.physics().sim_time_ms()},
                                   {"paused", sim_.paused()},
                                   {"peers_alive", participant_.alive_peers()},
                                   {"peers_missing", participant_.missing_peers(expected_peers_)},
                                   {"peers_lost", participant_.lost_peers()},
                                   {"memory", runtime::memory_usage()},
                                   {"faults", runtime::fault_status(participant_)},
                                   {"frozen_events", frozen_events_},
                                   {"ball_speed_clamps", sim_.physics().ball_speed_clamps()},
                                   {"ball_escapes", sim_.physics().ball_escapes()},
                                   {"frozen_now", barrier_.frozen_count()},
                                   {"sensors", {{"sent", sensors_sent}}},
                                   {"commands",
                                    {{"received", command_counts.received},
                                     {"rejected", command_counts.rejected},
                                     {"from_robots_not_in_match", commands_from_strangers_.load()},
                                     {"walk_rejected", clamped.walk_rejected},
                                     {"walk_clamped", clamped.walk_clamped},
                                     {"head_rejected", clamped.head_rejected},
                                     {"head_clamped", clamped.head_clamped},
                                     {"kicks_rejected", sim_.kicks_rejected()}}},
                                   {"control", {{"rejected", control_rejected_}, {"last_error", last_control_error_}}},
                               });
  }

  runtime::MatchConfig config_;
  comms::ClockMode clock_;
  std::string status_file_;
  world_sim::Simulation sim_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  world_sim::FrameBarrier barrier_{kRobotSlots};
  std::atomic<bool> status_dirty_{true};
  std::mutex commands_mutex_;
  std::array<std::optional<ActuatorCommand>, kRobotSlots> pending_commands_;
  std::atomic<uint64_t> commands_from_strangers_{0};
  comms::Participant participant_;
  comms::Writer<WorldState> world_;
  comms::Reader<ActuatorCommand> commands_;
  comms::Reader<SimControl> control_;
  std::array<std::unique_ptr<comms::Writer<SensorFrame>>, kRobotSlots> sensors_;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kWorldSimName);
  std::vector<uint8_t> image_;
  uint32_t frame_ = 0;
  uint64_t frozen_events_ = 0;
  uint32_t last_control_revision_ = 0;
  std::string last_control_error_;
  uint64_t control_rejected_ = 0;
  Clock::time_point last_status_;
};

}  // namespace

// Only CLI11 setup errors and allocation can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  CLI::App app{"world_sim: the fourlegs field, ball and robots; owns the match clock"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  return runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kWorldSimName); },
      [&](const runtime::MatchConfig& config) { WorldSim(config, options.status_file).run(); });
}
