// world_sim: the robots' world. For now a shell: it owns the clock (lock-step or real time),
// publishes one sensor frame per robot per frame and the ground truth, and waits for the
// robots' commands. The ODE physics and the camera renderer fill it in (issue 3).

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>
#include <fourlegs/world_sim/frame_barrier.hpp>

#include <spdlog/spdlog.h>

#include <array>
#include <thread>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;

constexpr int kSlots = 8;
constexpr double kFrameMs = 1000.0 / 30.0;  // a vision frame at 30 Hz
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);

int slot_of(int team, int player) { return team * 4 + player - 1; }

// Stand-in kick-off positions in the team frame until the simulator places robots (issue 3).
league::Pose start_pose(int team, int player) {
  static constexpr std::array<league::Point, 4> kTeamFrame{{{181.5, 40}, {181.5, 220}, {90, 180}, {273, 180}}};
  const league::Point p = kTeamFrame[static_cast<size_t>(player - 1)];
  return league::team_to_world(league::Pose{p.x_cm, p.y_cm, 90.0}, static_cast<league::Team>(team));
}

// A flat field-green YUYV frame, the placeholder camera image.
std::vector<uint8_t> placeholder_image() {
  std::vector<uint8_t> image(CAMERA_IMAGE_BYTES);
  for (size_t i = 0; i < image.size(); i += 4) {
    image[i] = 90;       // Y0
    image[i + 1] = 110;  // U
    image[i + 2] = 90;   // Y1
    image[i + 3] = 100;  // V
  }
  return image;
}

struct Robot {
  int team = 0;
  int player = 0;
  league::Pose pose;
  bool active = true;
};

class WorldSim {
 public:
  WorldSim(const runtime::MatchConfig& config, const std::string& status_file)
      : config_(config),
        clock_(*comms::parse_clock_mode(config.clock)),
        status_file_(status_file),
        participant_(runtime::participant_options(config, runtime::kWorldSimName)),
        world_(participant_, {.clock = clock_}),
        commands_(
            participant_, {.clock = clock_},
            [this](const ActuatorCommand& c) { barrier_.answered(slot_of(c.team(), c.player()), c.answers_frame()); }),
        control_(participant_, {.clock = clock_}) {
    for (const auto& team : config_.teams) {
      const int colour = team.colour == "blue" ? 0 : 1;
      for (int player = 1; player <= team.robots; ++player) {
        robots_.push_back({colour, player, start_pose(colour, player), true});
        sensors_.push_back(std::make_unique<comms::Writer<SensorFrame>>(
            participant_, comms::EndpointOptions{.clock = clock_, .team = colour, .player = player}));
        barrier_.set_active(slot_of(colour, player), true);
      }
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
      publish_frame();
      if (clock_ == comms::ClockMode::Lockstep) {
        for (int slot : barrier_.wait(frame_, std::chrono::milliseconds(config_.frame_timeout_ms))) {
          spdlog::warn("robot slot {} did not answer frame {} within {} ms: marked frozen", slot, frame_,
                       config_.frame_timeout_ms);
          ++frozen_events_;
        }
      } else {
        next_tick += period;
        std::this_thread::sleep_until(next_tick);
      }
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
      const bool all_readers = std::all_of(sensors_.begin(), sensors_.end(),
                                           [](const auto& writer) { return writer->matched_readers() > 0; });
      if (all_readers && commands_.matched_writers() >= robots_.size()) return;
      maybe_write_status();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!runtime::shutdown_requested()) {
      spdlog::warn("starting with {} of {} robots connected", commands_.matched_writers(), robots_.size());
    }
  }

  void apply_control() {
    for (const auto& command : control_.take_all()) {
      for (auto& robot : robots_) {
        if (robot.team != command.team() || robot.player != command.player()) continue;
        if (command.command() == SIM_REMOVE_ROBOT) robot.active = false;
        if (command.command() == SIM_RETURN_ROBOT) robot.active = true;
        if (command.command() == SIM_PLACE_ROBOT) {
          robot.pose = {command.place().x_cm(), command.place().y_cm(), command.place().heading_deg()};
        }
      }
    }
  }

  Header header() const {
    Header h;
    h.frame(frame_);
    h.sender().kind(PROCESS_WORLD_SIM);
    return h;
  }

  uint64_t sim_time_ms() const { return static_cast<uint64_t>(frame_ * kFrameMs); }

  void publish_frame() {
    SensorFrame sensor;
    sensor.header(header());
    sensor.sim_time_ms(sim_time_ms());
    sensor.image_width(CAMERA_WIDTH);
    sensor.image_height(CAMERA_HEIGHT);
    sensor.image_yuv422(image_);
    sensor.chest_ir_cm(90.0f);
    for (size_t i = 0; i < robots_.size(); ++i) {
      const Robot& robot = robots_[i];
      sensor.team(static_cast<uint8_t>(robot.team));
      sensor.player(static_cast<uint8_t>(robot.player));
      sensor.active(robot.active);
      sensors_[i]->write(sensor);
    }
    WorldState world;
    world.header(header());
    world.sim_time_ms(sim_time_ms());
    world.ball().x_cm(static_cast<float>(league::kFieldWidthCm / 2));
    world.ball().y_cm(static_cast<float>(league::kFieldLengthCm / 2));
    world.ball().z_cm(static_cast<float>(league::kBallRadiusCm));
    world.last_touch_team(255);
    world.holder_team(255);
    for (int slot = 0; slot < kSlots; ++slot) {
      auto& truth = world.robots()[static_cast<size_t>(slot)];
      truth.team(static_cast<uint8_t>(slot / 4));
      truth.player(static_cast<uint8_t>(slot % 4 + 1));
      truth.active(false);
    }
    for (const auto& robot : robots_) {
      auto& truth = world.robots()[static_cast<size_t>(slot_of(robot.team, robot.player))];
      truth.active(robot.active);
      truth.pose().x_cm(static_cast<float>(robot.pose.x_cm));
      truth.pose().y_cm(static_cast<float>(robot.pose.y_cm));
      truth.pose().heading_deg(static_cast<float>(robot.pose.heading_deg));
    }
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
    for (const auto& writer : sensors_) sensors_sent += writer->counters().sent.load();
    const auto command_counts = comms::snapshot(commands_.counters());
    runtime::write_status_file(
        status_file_, {
                          {"process", runtime::kWorldSimName},
                          {"clock", config_.clock},
                          {"frame", frame_},
                          {"sim_time_ms", sim_time_ms()},
                          {"peers_alive", participant_.alive_peers()},
                          {"peers_missing", participant_.missing_peers(expected_peers_)},
                          {"peers_lost", participant_.lost_peers()},
                          {"memory", runtime::memory_usage()},
                          {"frozen_events", frozen_events_},
                          {"frozen_now", barrier_.frozen_count()},
                          {"sensors", {{"sent", sensors_sent}}},
                          {"commands", {{"received", command_counts.received}, {"rejected", command_counts.rejected}}},
                      });
  }

  runtime::MatchConfig config_;
  comms::ClockMode clock_;
  std::string status_file_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  world_sim::FrameBarrier barrier_{kSlots};
  std::atomic<bool> status_dirty_{true};
  comms::Participant participant_;
  comms::Writer<WorldState> world_;
  comms::Reader<ActuatorCommand> commands_;
  comms::Reader<SimControl> control_;
  std::vector<Robot> robots_;
  std::vector<std::unique_ptr<comms::Writer<SensorFrame>>> sensors_;  // one per robot, same order
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kWorldSimName);
  std::vector<uint8_t> image_ = placeholder_image();
  uint32_t frame_ = 0;
  uint64_t frozen_events_ = 0;
  Clock::time_point last_status_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"world_sim: the fourlegs field, ball and robots; owns the match clock"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  return runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kWorldSimName); },
      [&](const runtime::MatchConfig& config) { WorldSim(config, options.status_file).run(); });
}
