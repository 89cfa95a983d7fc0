#include "match.hpp"

#include "netns.hpp"
#include "process.hpp"
#include "progress.hpp"
#include "replay.hpp"

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/shared_memory.hpp>
#include <fourlegs/game_controller/controller_idl.hpp>
#include <fourlegs/game_controller/script.hpp>
#include <fourlegs/league/game_phase.hpp>
#include <fourlegs/monitor/live_server.hpp>
#include <fourlegs/monitor/live_state.hpp>
#include <fourlegs/monitor/match_video.hpp>
#include <fourlegs/monitor/top_down.hpp>
#include <fourlegs/record/recorder.hpp>
#include <fourlegs/runtime/input_reader.hpp>
#include <fourlegs/runtime/match_security.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

namespace fourlegs::launcher {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr auto kPollPeriod = std::chrono::milliseconds(10);
constexpr auto kControllerReadPeriod = std::chrono::milliseconds(50);  // its status, for the end of the match
constexpr auto kWorldStopWait = std::chrono::seconds(10);
constexpr auto kStopGrace = std::chrono::milliseconds(3000);
// The nice value of the launcher's DDS threads (make_watcher_participant).
constexpr int kWatcherNice = 10;
// The live monitor's frame rate, in wall time (a lock-step match runs far faster than 30 Hz).
constexpr auto kMonitorPeriod = std::chrono::milliseconds(100);

// The league's name of a game state read off the network ("UNKNOWN" for a bad code).
std::string_view state_text(int code) {
  const auto phase = league::game_phase_from_code(code);
  return phase ? league::game_phase_name(*phase) : std::string_view("UNKNOWN");
}

constexpr int kVideoFramesPerS = 10;  // of game time

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

std::string default_run_dir(int domain) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + std::string(stamp) + "-d" + std::to_string(domain);
}

struct MatchProcess {
  std::string name;
  fs::path status_path;
  std::unique_ptr<ChildProcess> child;
  int scripted_kills = 0;
  int restarts = 0;
  std::vector<nlohmann::json> earlier_statuses;  // the last status of each instance killed before the running one
  uint64_t netns_inode_seen = 0;                 // match.hosts: netns: /proc/<pid>/ns/net once discovery completed
  uint64_t netns_inode_at_end = 0;               // and just before the end (a restarted process: where the restart ran)
};

// The network namespace inode of a process (or "thread-self"), 0 when it cannot be read.
uint64_t netns_inode_of(const std::string& pid) {
  struct stat info {};
  return ::stat(("/proc/" + pid + "/ns/net").c_str(), &info) == 0 ? static_cast<uint64_t>(info.st_ino) : 0;
}

// A restart the launcher has to do later: after `kill controller` / `kill sim`, nothing else can.
struct PendingRestart {
  std::string name;
  Clock::time_point due;
};

namespace script = game_controller::script;

// 16 hex digits from the system's random source: a match's identity, never its dice.
std::string random_match_id() {
  std::random_device random;
  const std::uint64_t value = (static_cast<std::uint64_t>(random()) << 32) ^ random();
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

class MatchRunner {
 public:
  explicit MatchRunner(MatchOptions options) : options_(std::move(options)) {}
  ~MatchRunner() { stop_console(); }
  MatchRunner(const MatchRunner&) = delete;
  MatchRunner& operator=(const MatchRunner&) = delete;

  MatchOutcome run() {
    auto& config = options_.config;
    if (!config.domain_id) config.domain_id = comms::pick_free_domain(config.seed ^ static_cast<uint32_t>(getpid()));
    // Every participant announces the match it belongs to, so another match on this domain is
    // heard as such, and dropped (participant.hpp).
    if (config.match_id.empty()) config.match_id = random_match_id();
    if (options_.run_dir.empty()) options_.run_dir = default_run_dir(*config.domain_id);
    // Who is who (identity.hpp): every process of the match, and this launcher's own participant,
    // takes a sample claiming process X only from the pid the launcher started as X. Set before
    // any thread is made, so every child inherits it.
    process_table_path_ = options_.run_dir / "processes.json";
    ::setenv(runtime::kProcessTableVariable, process_table_path_.c_str(), 1);
    fs::create_directories(options_.run_dir);
    // Decided on the user's network settings, before separate hosts change them for the processes.
    config.security = runtime::security_on(config);
    if (config.hosts == runtime::HostsMode::Netns) make_hosts();
    if (*config.security && !make_security()) return finish(MatchOutcome::Failed);
    const fs::path config_path = options_.run_dir / "config.yaml";
    if (!options_.script.empty())
      fs::copy_file(options_.script, options_.run_dir / "script.gcs", fs::copy_options::overwrite_existing);
    {
      std::ofstream out(config_path);
      out << runtime::to_yaml(config);
      out.close();
      if (!out) throw std::runtime_error("cannot write " + config_path.string() + ": check the free disk space");
    }

    out() << "fourlegs match: domain " << *config.domain_id << ", " << comms::clock_mode_name(config.clock)
          << " clock, seed " << config.seed << ", run folder " << options_.run_dir.string() << std::endl;

    // The monitor listens on the host's loopback, so it is made before we enter a namespace.
    std::optional<monitor::LiveServer> monitor;
    if (options_.monitor_port && !start_monitor(monitor)) return finish(MatchOutcome::Failed);
    // Our own participant follows the game; it is not one of the match's processes. With
    // separate hosts it lives in the field namespace, beside the controller and the simulator.
    if (hosts_) hosts_->enter_field();
    std::optional<comms::Participant> participant_slot;
    make_watcher_participant(participant_slot, runtime::participant_options(config, runtime::kLauncherName));
    comms::Participant& participant = *participant_slot;
    std::optional<comms::Reader<NetFaults>> net_faults;
    if (hosts_) net_faults.emplace(participant);
    net_faults_ = net_faults ? &*net_faults : nullptr;
    comms::Reader<GameState> game_state(participant, {.clock = config.clock});
    comms::Reader<WorldState> world(participant, {.clock = config.clock});
    comms::Reader<GameEvent> events(participant);
    comms::Writer<SimControl> sim_control(participant);
    // The recorder subscribes before any process starts, so the log holds the match from its
    // first sample; it lives until finish() has stopped every process.
    std::optional<record::Recorder> recorder;
    if (options_.record && !start_recording(recorder, participant)) return finish(MatchOutcome::Failed);
    std::optional<comms::Reader<TeamMessage>> team_messages;
    if (monitor_) team_messages.emplace(participant, comms::EndpointOptions{.clock = config.clock, .watcher = true});
    team_messages_ = team_messages ? &*team_messages : nullptr;
    world_ = &world;
    events_ = &events;
    game_state_ = &game_state;
    sim_control_ = &sim_control;
    if (options_.video) open_video();

    // What crashed processes of earlier runs left in /dev/shm (never a living process's files).
    shared_memory_["on"] = comms::uses_shared_memory(runtime::participant_options(config, runtime::kLauncherName));
    clean_shared_memory("at_start");
    start_ = Clock::now();
    if (!start_all(config_path)) return finish(MatchOutcome::Failed);
    if (options_.console) start_console();
    if (!wait_for_discovery()) return finish(outcome_or(MatchOutcome::Failed));
    if (!follow_game(game_state)) return finish(outcome_or(MatchOutcome::Failed));
    return finish(MatchOutcome::Finished);
  }

 private:
  // Every line the launcher prints goes through these: the progress line is cleared first.
  std::ostream& out() {
    progress_.clear();
    return std::cout;
  }
  std::ostream& err() {
    progress_.clear();
    return std::cerr;
  }

  void show_progress() {
    if (!last_state_) return;
    const auto& state = *last_state_;
    progress_.update({.game_time_ms = state.game_time_ms(),
                      .first_half = state.first_half(),
                      .secs_remaining = state.secs_remaining(),
                      .state = std::string(state_text(static_cast<int>(state.state()))),
                      .blue = state.teams()[0].score(),
                      .red = state.teams()[1].score()},
                     last_world_ ? last_world_->sim_time_ms() : 0);
  }

  // The launcher only watches the match (it takes no part in a frame), yet receives thousands of
  // samples a second for the log. Its participant is made on a thread of lower priority, whose
  // nice value every DDS thread it starts inherits, so on a busy machine that work waits for the
  // match's processes rather than slowing them. The main thread, which starts the processes,
  // keeps its priority: the processes do too.
  static void make_watcher_participant(std::optional<comms::Participant>& slot, comms::ParticipantOptions options) {
    std::exception_ptr failure;
    std::thread maker([&] {
      ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), kWatcherNice);
      try {
        slot.emplace(std::move(options));
      } catch (...) {
        failure = std::current_exception();
      }
    });
    maker.join();
    if (failure) std::rethrow_exception(failure);
  }

  MatchOutcome outcome_or(MatchOutcome fallback) const {
    return runtime::shutdown_requested() ? MatchOutcome::Interrupted : fallback;
  }

  // match.hosts: netns: the namespaces, and every process's DDS addressing to cross them (no
  // loopback-only binding; unicast discovery of every namespace's address, no multicast).
  void make_hosts() {
    auto& config = options_.config;
    hosts_.emplace(config);
    config.loopback_only = false;
    config.peer_hosts = hosts_->addresses();
    out() << "fourlegs match: separate hosts: " << config.peer_hosts.size() << " network namespaces "
          << netns_prefix(getpid()) << "* on a bridge in " << netns_prefix(getpid()) << "sw" << std::endl;
  }

  // The controller's net/faults plan, carried out by nftables on the bridge (netns mode only).
  void follow_net_faults() {
    if (!net_faults_) return;
    for (const auto& faults : net_faults_->take_all()) {
      if (!hosts_->apply(faults))
        failures_.push_back("nft refused net/faults revision " + std::to_string(faults.revision()) +
                            " (see the launcher output)");
    }
  }

  // Proof that every process runs where it should: the namespace each one is in, read from /proc
  // once all are up (before that a child may not have entered its namespace yet).
  void record_namespaces() {
    if (!hosts_) return;
    for (auto& process : processes_) {
      if (process.child->running()) process.netns_inode_seen = netns_inode_of(std::to_string(process.child->pid()));
    }
    launcher_netns_inode_ = netns_inode_of("thread-self");
  }

  void record_namespaces_at_end() {
    if (!hosts_) return;
    for (auto& process : processes_) {
      if (process.child->running()) process.netns_inode_at_end = netns_inode_of(std::to_string(process.child->pid()));
    }
  }

  std::vector<std::string> command_of(const std::string& name, const fs::path& config_path,
                                      const fs::path& status_path) const {
    std::vector<std::string> argv;
    if (name.rfind("robot_agent/", 0) == 0) {
      const auto colour_end = name.find('/', 12);
      argv = {(options_.bin_dir / "robot_agent").string(), "--team", name.substr(12, colour_end - 12), "--player",
              name.substr(colour_end + 1)};
    } else {
      argv = {(options_.bin_dir / name).string()};
    }
    argv.insert(argv.end(), {"--config", config_path.string(), "--status-file", status_path.string()});
    if (name == runtime::kWorldSimName) {
      argv.insert(argv.end(), {"--fingerprint", (options_.run_dir / "world.fingerprint").string()});
      argv.emplace_back("--with-controller");  // every match has one: lock-step waits for its answers
    }
    if (name == runtime::kGameControllerName) {
      argv.insert(argv.end(), {"--journal", (options_.run_dir / "game_controller.journal").string()});
      if (options_.console || options_.monitor_port) argv.emplace_back("--console");
      if (!options_.script.empty()) argv.insert(argv.end(), {"--script", (options_.run_dir / "script.gcs").string()});
    }
    return argv;
  }

  bool start_all(const fs::path& config_path) {
    for (const auto& name : runtime::match_processes(options_.config)) {
      const std::string stem = runtime::file_stem(name);
      MatchProcess process{name, options_.run_dir / (stem + ".status.json"), nullptr};
      fs::remove(process.status_path);
      process.child = std::make_unique<ChildProcess>(name, command_of(name, config_path, process.status_path),
                                                     (options_.run_dir / (stem + ".log")).string());
      if (name == runtime::kGameControllerName) {
        process.child->set_stdin_pipe(options_.console || options_.monitor_port.has_value());
        process.child->set_restart_args({"--resume"});  // a restart goes on with the journal's game, or fails
      }
      if (hosts_) process.child->set_netns(hosts_->host_of(name).fd);
      try {
        process.child->start();
      } catch (const std::exception& e) {
        failures_.push_back(name + " failed to start: " + e.what());
        return false;
      }
      processes_.push_back(std::move(process));
      if (!write_process_table()) return false;
    }
    return true;
  }

  // match.security: the CA (or the user's), an identity per process and the signed documents in
  // RUN/security, which every process's config then names (docs/security.md).
  bool make_security() {
    auto& config = options_.config;
    const fs::path folder = fs::absolute(options_.run_dir / "security");
    std::optional<runtime::UserCa> ca;
    if (!config.security_ca_certificate.empty())
      ca = runtime::UserCa{config.security_ca_certificate, config.security_ca_key};
    const auto started = Clock::now();
    const auto identities = runtime::security_identities(runtime::match_processes(config));
    if (const auto error = runtime::make_match_security(folder, identities, *config.domain_id, ca)) {
      failures_.push_back("DDS Security: " + *error);
      err() << "fourlegs match: " << failures_.back() << std::endl;
      return false;
    }
    config.security_dir = folder.string();
    security_s_ = seconds_since(started);
    out() << "security: " << identities.size() << " identities signed by " << (ca ? "your CA" : "the match's CA")
          << " in " << folder.string() << std::endl;
    return true;
  }

  // processes.json: the pid of each process this launcher runs now (identity.hpp). The
  // controller's instrument participant lives in the controller's process.
  bool write_process_table() {
    std::map<std::string, std::uint32_t> pids{{runtime::kLauncherName, static_cast<std::uint32_t>(::getpid())}};
    for (const auto& process : processes_) {
      if (process.child->pid() <= 0) continue;
      const auto pid = static_cast<std::uint32_t>(process.child->pid());
      pids[process.name] = pid;
      if (process.name == runtime::kGameControllerName) pids[runtime::kGameControllerMonitorName] = pid;
    }
    if (const auto error = comms::write_process_table(process_table_path_, pids)) {
      failures_.push_back("the process table: " + *error);
      err() << "fourlegs match: " << failures_.back() << std::endl;
      return false;
    }
    return true;
  }

  // A process that ends before we stop it has crashed (or failed to start): name it.
  bool check_children() {
    bool all_running = true;
    for (auto& process : processes_) {
      if (process.child->exit_info() || !process.child->poll()) continue;
      failures_.push_back(process.name + " " + process.child->exit_info()->describe() +
                          " (log: " + process.child->log_path() + ")");
      err() << "fourlegs match: " << failures_.back() << std::endl;
      all_running = false;
    }
    return all_running;
  }

  bool everyone_discovered() {
    for (const auto& process : processes_) {
      const auto status = read_json(process.status_path);
      if (!status.is_object() || !status.contains("peers_missing") || !status["peers_missing"].empty()) return false;
    }
    return true;
  }

  bool wait_for_discovery() {
    const auto deadline = start_ + std::chrono::milliseconds(options_.config.discovery_timeout_ms);
    while (!runtime::shutdown_requested()) {
      if (!check_children()) return false;
      record_world();
      carry_out_events();
      follow_net_faults();
      if (everyone_discovered()) {
        discovery_s_ = seconds_since(start_);
        record_namespaces();
        out() << "all " << processes_.size() << " processes discovered each other in " << discovery_s_ << " s"
              << std::endl;
        return true;
      }
      if (Clock::now() > deadline) {
        std::string late;
        for (const auto& process : processes_) {
          const auto status = read_json(process.status_path);
          if (!status.is_object())
            late += " " + process.name + " (no status yet in " + process.status_path.string() + ")";
          else if (!status["peers_missing"].empty())
            late += " " + process.name + " (misses " + status["peers_missing"].dump() + ")";
        }
        failures_.push_back("discovery did not complete within " +
                            std::to_string(options_.config.discovery_timeout_ms) + " ms:" + late);
        err() << "fourlegs match: " << failures_.back() << std::endl;
        return false;
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    return false;
  }

  int wall_timeout_s() const {
    const auto& c = options_.config;
    if (c.wall_timeout_s > 0) return c.wall_timeout_s;
    // Lock-step runs at least as fast as real time on this machine; triple it for safety.
    return 60 + 3 * (c.initial_s + c.halves * (c.ready_s + c.set_s + c.half_duration_s));
  }

  bool follow_game(comms::Reader<GameState>& game_state) {
    const auto deadline = Clock::now() + std::chrono::seconds(wall_timeout_s());
    int last_state = -1;
    bool last_half = true;
    while (!runtime::shutdown_requested()) {
      if (!check_children()) return false;
      record_world();
      carry_out_events();
      follow_net_faults();
      for (const auto& state : game_state.take_all()) {
        last_state_ = state;
        if (monitor_) live_.on_game(state);
        const int phase = static_cast<int>(state.state());
        if (phase != last_state || state.first_half() != last_half) {
          out() << "game: " << state_text(phase) << (state.first_half() ? " (first half)" : " (second half)")
                << ", blue " << state.teams()[0].score() << " - " << state.teams()[1].score() << " red" << std::endl;
          last_state = phase;
          last_half = state.first_half();
        }
      }
      if (controller_says_finished()) {
        wait_for_the_world_to_stop();
        record_world();
        return true;
      }
      show_progress();
      feed_monitor();
      if (Clock::now() > deadline) {
        failures_.push_back("the game did not finish within " + std::to_string(wall_timeout_s()) + " s of wall time");
        err() << "fourlegs match: " << failures_.back() << std::endl;
        return false;
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    return false;
  }

  // The end of the match is the controller's word, from the process the launcher started (its
  // status file), never a gc/state sample: anyone on the network can send one (docs/security.md).
  bool controller_says_finished() {
    const auto now = Clock::now();
    if (now - last_controller_read_ < kControllerReadPeriod) return false;
    last_controller_read_ = now;
    const MatchProcess* controller = find_process(runtime::kGameControllerName);
    if (!controller) return false;
    const auto status = read_json(controller->status_path);
    if (!status.is_object() || !status.contains("state") || !status["state"].is_string()) return false;
    return status["state"].get<std::string>() == league::game_phase_name(league::GamePhase::Finished);
  }

  // The game as the controller's last status (of its last instance) left it: state, half, score.
  nlohmann::json controller_final_state() const {
    for (const auto& process : processes_) {
      if (process.name != runtime::kGameControllerName) continue;
      const auto status = read_json(process.status_path);
      if (!status.is_object() || !status.contains("state") || !status.contains("score")) return nullptr;
      return {{"state", status["state"]}, {"first_half", status.value("first_half", true)}, {"score", status["score"]}};
    }
    return nullptr;
  }

  // Lock-step: the simulator stops d frames after the game has finished, once every robot has
  // read so (world_sim's status says game_over). Stopping the processes before would end each run
  // of a seed at another frame.
  void wait_for_the_world_to_stop() {
    if (options_.config.clock != comms::ClockMode::Lockstep) return;
    const MatchProcess* sim = find_process(runtime::kWorldSimName);
    if (!sim) return;
    const auto deadline = Clock::now() + kWorldStopWait;
    while (Clock::now() < deadline && !runtime::shutdown_requested() && check_children()) {
      const auto status = read_json(sim->status_path);
      if (status.is_object() && status.value("game_over", false)) return;
      std::this_thread::sleep_for(kPollPeriod);
    }
    err() << "fourlegs match: the simulator did not stop after the game within "
          << std::chrono::duration_cast<std::chrono::seconds>(kWorldStopWait).count() << " s; stopping it" << std::endl;
  }

  MatchProcess* find_process(const std::string& name) {
    for (auto& process : processes_) {
      if (process.name == name) return &process;
    }
    return nullptr;
  }

  static std::string process_name(const script::ProcessTarget& target) {
    switch (target.kind) {
      case script::ProcessTarget::Kind::Robot: return runtime::agent_name(target.robot.team, target.robot.player);
      case script::ProcessTarget::Kind::Controller: return runtime::kGameControllerName;
      case script::ProcessTarget::Kind::Simulator: return runtime::kWorldSimName;
    }
    return "";
  }

  void action_failed(const std::string& what) {
    failures_.push_back(what);
    err() << "fourlegs match: " << what << std::endl;
  }

  // What the controller asks of us, typed in gc/event's process request; console answers are
  // printed for the user who typed the line.
  void carry_out_events() {
    if (events_) {
      for (const auto& event : events_->take_all()) {
        if (monitor_) live_.on_event(event);
        if (event.kind() == EVENT_CONSOLE) {
          out() << event.reason().to_string() << std::endl;
          continue;
        }
        if (event.process().kind() == PROCESS_NONE) continue;
        const auto request = game_controller::process_request_of(event);
        if (!request) {
          action_failed("cannot carry out the controller's request '" + event.reason().to_string() +
                        "': it names no process of a match");
          continue;
        }
        const std::string name = process_name(request->target);
        switch (request->kind) {
          case game_controller::ProcessRequest::Kind::Kill: kill_process(name, event.reason().to_string()); break;
          case game_controller::ProcessRequest::Kind::KillAndRestart:
            // One request: the restart is due whatever the killed process could still have said.
            kill_process(name, event.reason().to_string());
            pending_restarts_.push_back({name, Clock::now() + std::chrono::milliseconds(request->delay_ms)});
            break;
          case game_controller::ProcessRequest::Kind::Restart:
            pending_restarts_.push_back({name, Clock::now() + std::chrono::milliseconds(request->delay_ms)});
            break;
          case game_controller::ProcessRequest::Kind::Stall:
            stall_sim(std::chrono::milliseconds(request->delay_ms));
            break;
        }
      }
    }
    const auto now = Clock::now();
    for (auto it = pending_restarts_.begin(); it != pending_restarts_.end();) {
      if (it->due > now) {
        ++it;
        continue;
      }
      restart_process(it->name);
      it = pending_restarts_.erase(it);
    }
    if (stall_until_ && now >= *stall_until_) {
      stall_until_.reset();
      send_sim_control(SIM_RESUME);
    }
  }

  // A killed instance's status file is replaced by its restart's: results.json keeps it. (The
  // controller writes its status just before it asks for its own kill.)
  static void keep_last_status(MatchProcess& process) {
    if (!process.child->running()) return;
    if (auto status = read_json(process.status_path); status.is_object()) {
      process.earlier_statuses.push_back(std::move(status));
    }
  }

  void kill_process(const std::string& name, const std::string& reason) {
    auto* process = find_process(name);
    if (!process) {
      action_failed("'" + reason + "': " + name + " does not take part in this match");
      return;
    }
    out() << "script: kill -9 " << name << std::endl;
    std::lock_guard lock(console_mutex_);
    keep_last_status(*process);
    process->child->kill_now();
    ++process->scripted_kills;
  }

  // The same arguments again; a running process is killed first. A restarted robot learns the
  // game at once (gc/state is transient-local), a restarted controller resumes from its journal.
  void restart_process(const std::string& name) {
    auto* process = find_process(name);
    if (!process) {
      action_failed("restart: " + name + " does not take part in this match");
      return;
    }
    out() << "script: restart " << name << std::endl;
    std::lock_guard lock(console_mutex_);  // the controller's stdin pipe changes
    if (process->child->running()) {
      keep_last_status(*process);
      process->child->kill_now();
    }
    try {
      process->child->start(/*append_log=*/true);
    } catch (const std::exception& e) {
      action_failed(name + " failed to restart: " + e.what());
      return;
    }
    ++process->restarts;
    write_process_table();
    if (console_ended_) process->child->close_stdin();
  }

  // The simulator stops stepping for `duration` of wall time (its clock stops with it, so the
  // game and the script stand still too).
  void stall_sim(std::chrono::milliseconds duration) {
    out() << "script: stall the simulator for " << duration.count() << " ms" << std::endl;
    send_sim_control(SIM_PAUSE);
    stall_until_ = Clock::now() + duration;
  }

  void send_sim_control(SimCommandKind kind) {
    if (!sim_control_) return;
    SimControl control;
    control.header().sender().kind(PROCESS_LAUNCHER);
    control.revision(++sim_control_revision_);
    control.command(kind);
    sim_control_->write(control);
  }

  // --console: our stdin goes to the controller's as it comes; end of input closes the
  // controller's stdin, which ends its console and not the match.
  void start_console() {
    console_.emplace(
        STDIN_FILENO, [this](std::string_view chunk) { forward_to_controller(chunk); },
        [this] {
          std::lock_guard lock(console_mutex_);
          console_ended_ = true;
          if (auto* controller = find_process(runtime::kGameControllerName)) controller->child->close_stdin();
        });
  }

  // A controller that is down misses what was typed meanwhile (the pipe is gone).
  void forward_to_controller(std::string_view chunk) {
    std::lock_guard lock(console_mutex_);
    auto* controller = find_process(runtime::kGameControllerName);
    const int out = controller ? controller->child->stdin_fd() : -1;
    if (out >= 0 && ::write(out, chunk.data(), chunk.size()) < 0) {
      err() << "fourlegs match: console: the controller is not reading (" << std::strerror(errno) << ")" << std::endl;
    }
  }

  void stop_console() { console_.reset(); }

  // The video encodes on a worker thread of idle priority (MatchVideo). OpenCV would also spread
  // each frame over every core; one is enough at 10 frames per second of game time and leaves
  // the others to the match.
  void open_video() {
    cv::setNumThreads(0);
    video_ = std::make_unique<monitor::MatchVideo>(options_.run_dir / "match.avi",
                                                   monitor::MatchVideoOptions{.frames_per_s = kVideoFramesPerS});
    if (!video_->is_open()) err() << "fourlegs match: warning: " << video_->warning() << std::endl;
  }

  // Ground truth, best-effort every frame: keeps the latest for the final picture and offers
  // each sample to the video, which keeps one per frame period of sim time.
  void record_world() {
    if (!world_) return;
    for (const auto& world : world_->take_all()) {
      if (monitor_) live_.on_world(world);
      if (video_) video_->offer(world, last_state_ ? &*last_state_ : nullptr);
      last_world_ = world;
    }
  }

  bool start_monitor(std::optional<monitor::LiveServer>& server) {
    try {
      server.emplace(monitor::LiveServerOptions{
          .port = *options_.monitor_port,
          .on_console = [this](const std::string& line) { return console_line_from_page(line); }});
    } catch (const std::exception& e) {
      failures_.emplace_back(e.what());
      err() << "fourlegs match: " << e.what() << std::endl;
      return false;
    }
    monitor_ = &*server;
    out() << "monitor: " << monitor_->url() << std::endl;
    return true;
  }

  // A line typed on the monitor's page goes to the controller's console, as a line typed with
  // --console does; the controller's answer comes back on gc/event and into the page's frames.
  std::optional<std::string> console_line_from_page(const std::string& line) {
    const auto parsed = script::parse_command(line);
    if (const auto* error = std::get_if<script::ParseError>(&parsed)) return "console:" + error->to_string();
    std::lock_guard lock(console_mutex_);
    if (match_over_) return std::string("the match has ended");
    auto* controller = find_process(runtime::kGameControllerName);
    const int fd = controller && controller->child->running() ? controller->child->stdin_fd() : -1;
    if (fd < 0) return std::string("the game controller is not running now (a restart?); send the line again");
    const std::string text = line + "\n";
    if (::write(fd, text.data(), text.size()) < 0) {
      return std::string("the game controller is not reading its console (") + std::strerror(errno) + ")";
    }
    return std::nullopt;
  }

  // The monitor's model follows every sample the launcher takes; a frame goes to the pages at
  // most every kMonitorPeriod of wall time.
  void feed_monitor() {
    if (!monitor_) return;
    if (team_messages_) {
      for (const auto& message : team_messages_->take_all()) live_.on_team(message);
    }
    const auto now = Clock::now();
    if (now - last_monitor_frame_ < kMonitorPeriod) return;
    last_monitor_frame_ = now;
    monitor_->publish(live_.frame());
  }

  void finish_monitor() {
    if (!monitor_) return;
    monitor_->publish(live_.frame());
    const auto stats = monitor_->stats();
    monitor_json_ = {{"url", monitor_->url()},
                     {"pages_served", stats.pages_served},
                     {"streams_opened", stats.streams_opened},
                     {"frames_published", stats.frames_published},
                     {"frames_sent", stats.frames_sent},
                     {"frames_dropped", stats.frames_dropped},
                     {"refused", stats.refused},
                     {"console_lines", stats.console_lines},
                     {"console_refused", stats.console_refused}};
  }

  bool start_recording(std::optional<record::Recorder>& recorder, comms::Participant& participant) {
    const auto& config = options_.config;
    try {
      recorder.emplace(participant, record::RecorderOptions{
                                        .path = options_.run_dir / "match.mcap",
                                        .clock = config.clock,
                                        .images_every_frames = options_.record_images_every,
                                        .match_metadata = {{"match_id", config.match_id},
                                                           {"seed", std::to_string(config.seed)},
                                                           {"clock", std::string(comms::clock_mode_name(config.clock))},
                                                           {"config", runtime::to_yaml(config)}}});
    } catch (const std::exception& e) {
      lost_file(std::string("the match log could not be started: ") + e.what());
      return false;
    }
    recorder_ = &*recorder;
    return true;
  }

  // After every process has stopped: the log is complete, or the match fails naming why.
  void finish_recording() {
    if (!recorder_) {
      recording_ = {{"path", nullptr}, {"disabled", !options_.record}};
      pictures_["summary"] = {{"path", nullptr}, {"warning", "drawn from the match log, and there is none"}};
      return;
    }
    const auto closing = Clock::now();
    const bool ok = recorder_->stop();
    const auto stats = recorder_->stats();
    recording_ = {{"path", recorder_->path().string()},
                  {"messages", stats.messages},
                  {"lost", stats.lost},
                  {"file_bytes", stats.file_bytes},
                  {"uncompressed_bytes", stats.uncompressed_bytes},
                  {"chunks", stats.chunks},
                  {"dropped", stats.dropped},
                  {"serialise_failures", stats.serialise_failures},
                  {"queue_peak_bytes", stats.queue_peak_bytes},
                  {"images_every_frames", options_.record_images_every},
                  {"close_s", seconds_since(closing)}};
    if (!ok) {
      recording_["error"] = stats.error;
      lost_file("the match log " + recorder_->path().string() + " is incomplete: " + stats.error);
    } else if (stats.dropped > 0) {
      recording_["warning"] =
          "the recorder's queue was full and " + std::to_string(stats.dropped) + " samples were not recorded";
      err() << "fourlegs match: warning: " << recording_["warning"].get<std::string>() << std::endl;
    }
    recorder_ = nullptr;
    write_summary_picture();
  }

  // summary.png, from the finished log: score, attackers, localisation error and penalties over
  // the match. Without a log (--no-record) there is none.
  void write_summary_picture() {
    const fs::path png = options_.run_dir / "summary.png";
    if (const auto error = write_summary(options_.run_dir / "match.mcap", png, &localisation_)) {
      pictures_["summary"] = {{"path", nullptr}, {"warning", *error}};
      err() << "fourlegs match: warning: no summary picture: " << *error << std::endl;
      return;
    }
    pictures_["summary"] = {{"path", png.string()}};
  }

  void finish_pictures() {
    if (video_) {
      // The encoder may still hold queued frames; the time to finish them is the video's cost.
      const auto closing = Clock::now();
      video_->close();
      const double close_s = seconds_since(closing);
      const auto stats = video_->stats();
      auto& video = pictures_["video"];
      video["path"] = video_->path().string();
      video["frames_written"] = stats.frames_written;
      video["frames_dropped"] = stats.frames_dropped;
      video["frames_per_s"] = kVideoFramesPerS;
      video["codec"] = video_->codec();
      video["encode_ms_mean"] = stats.encode_ms_mean;
      video["close_s"] = close_s;
      if (!video_->warning().empty()) {
        video["path"] = nullptr;
        video["warning"] = video_->warning();
      } else if (stats.frames_dropped > 0) {
        video["warning"] = "the encoder fell behind and dropped " + std::to_string(stats.frames_dropped) + " frames";
      }
    } else {
      pictures_["video"] = {{"path", nullptr}, {"frames_written", 0}, {"disabled", true}};
    }

    const fs::path snapshot = options_.run_dir / "final.png";
    pictures_["snapshot"] = {{"path", nullptr}};
    if (!last_world_) {
      pictures_["snapshot"]["warning"] = "no sim/world sample was heard, so there is no final picture";
      return;
    }
    try {
      const cv::Mat image = monitor::render_top_down(*last_world_, last_state_ ? &*last_state_ : nullptr);
      if (cv::imwrite(snapshot.string(), image)) {
        pictures_["snapshot"]["path"] = snapshot.string();
      } else {
        pictures_["snapshot"]["warning"] = "OpenCV could not write " + snapshot.string();
      }
    } catch (const cv::Exception& e) {
      pictures_["snapshot"]["warning"] = "OpenCV could not write " + snapshot.string() + ": " + e.what();
    }
    if (pictures_["snapshot"].contains("warning")) {
      err() << "fourlegs match: warning: " << pictures_["snapshot"]["warning"].get<std::string>() << std::endl;
    }
  }

  // A script's expects are a test: the controller reports them in its status; any FAIL, or a
  // script still running when the match ended, fails the match.
  void check_script() {
    if (options_.script.empty()) return;
    const auto status = read_json(options_.run_dir / "game_controller.status.json");
    if (!status.is_object() || !status.contains("script")) {
      failures_.emplace_back("the controller reported no script results (see game_controller.log)");
      return;
    }
    script_ = status["script"];
    for (const auto& result : script_.value("results", nlohmann::json::array())) {
      out() << "script: " << result.value("text", std::string("(a result without text)")) << std::endl;
    }
    if (script_.value("failed", true)) failures_.emplace_back("the script failed: see the FAIL lines above");
    if (!script_.value("finished", false)) failures_.emplace_back("the script had not finished when the match ended");
  }

  // No silent loss of results: every file a process writes in the run folder (its status, the
  // journal, the fingerprint trace) was written, or the match fails naming it. A process that
  // stopped cleanly has written its last status ("final"); one that could not says so there or
  // leaves an older one.
  void check_written_files() {
    for (const auto& process : processes_) {
      const auto& exit = process.child->exit_info();
      const auto status = read_json(process.status_path);
      const std::string path = process.status_path.string();
      if (exit && exit->clean() && (!status.is_object() || !status.value("final", false))) {
        lost_file(process.name + " could not write its last status to " + path + " (see " + process.child->log_path() +
                  ")");
      }
      if (!status.is_object()) continue;
      if (const auto failed = status.value("status_write_failures", 0); failed > 0) {
        lost_file(process.name + " could not write its status file " + path + " " + std::to_string(failed) +
                  " times (see " + process.child->log_path() + ")");
      }
      if (const auto failed = status.value("journal_failures", 0); failed > 0) {
        lost_file(process.name + " could not write its journal " + status.value("journal_path", std::string("?")) +
                  " " + std::to_string(failed) +
                  " times, the last: " + status.value("journal_last_error", std::string()));
      }
      if (status.contains("fingerprint") && status["fingerprint"].is_object()) {
        if (const auto error = status["fingerprint"].value("trace_error", std::string()); !error.empty()) {
          lost_file(process.name + ": " + error);
        }
      }
    }
  }

  void lost_file(const std::string& what) {
    failures_.push_back(what);
    err() << "fourlegs match: " << what << std::endl;
  }

  void stop_process(MatchProcess& process) {
    const bool was_running = process.child->running();
    if (!process.child->stop(kStopGrace) && was_running) {
      failures_.push_back(process.name + " did not stop within " + std::to_string(kStopGrace.count()) +
                          " ms of SIGTERM and was killed");
    }
  }

  MatchOutcome finish(MatchOutcome outcome) {
    {
      std::lock_guard lock(console_mutex_);
      match_over_ = true;  // the monitor's page sends no more lines to a stopping controller
    }
    progress_.clear();
    stop_console();
    if (outcome == MatchOutcome::Interrupted) out() << "fourlegs match: interrupted, stopping" << std::endl;
    record_namespaces_at_end();
    // The simulator is the clock: stopped first, it sends no frame that a stopping robot
    // could fail to answer. Then everyone else at once.
    for (auto& process : processes_) {
      if (process.name == runtime::kWorldSimName) stop_process(process);
    }
    for (auto& process : processes_) process.child->signal(SIGTERM);
    for (auto& process : processes_) stop_process(process);
    clean_shared_memory("at_end");
    finish_monitor();
    finish_recording();
    finish_pictures();
    check_script();
    check_written_files();
    if (hosts_) {
      netns_ = hosts_->summary();
      netns_["launcher_inode_seen"] = launcher_netns_inode_;
      out() << "separate hosts: nft dropped " << netns_["nft_dropped_packets"] << " packets" << std::endl;
    }
    if (outcome == MatchOutcome::Finished && !failures_.empty()) outcome = MatchOutcome::Failed;
    // A match whose results are lost has not done its job, however it went.
    if (!write_results(outcome)) outcome = MatchOutcome::Failed;
    if (const auto final_state = controller_final_state(); final_state.is_object()) {
      out() << "final score: blue " << final_state["score"].value("blue", 0) << " - "
            << final_state["score"].value("red", 0) << " red" << std::endl;
    }
    for (const auto& failure : failures_) out() << "FAILED: " << failure << std::endl;
    const auto& video = pictures_["video"];
    if (video["path"].is_string()) {
      out() << "video: " << video["path"].get<std::string>() << " (" << video["frames_written"] << " frames)"
            << std::endl;
    }
    if (recording_["path"].is_string()) {
      out() << "match log: " << recording_["path"].get<std::string>() << " (" << recording_["file_bytes"] << " bytes)"
            << std::endl;
    }
    if (pictures_.contains("summary") && pictures_["summary"]["path"].is_string()) {
      out() << "summary: " << pictures_["summary"]["path"].get<std::string>() << std::endl;
    }
    if (pictures_["snapshot"]["path"].is_string()) {
      out() << "final picture: " << pictures_["snapshot"]["path"].get<std::string>() << std::endl;
    }
    if (results_error_.empty()) {
      out() << "results: " << (options_.run_dir / "results.json").string() << std::endl;
    } else {
      out() << "FAILED: " << results_error_ << std::endl;
      err() << "fourlegs match: " << results_error_ << std::endl;
    }
    return outcome;
  }

  // What the launcher's own readers dropped (a forged gc/state or gc/event among them).
  nlohmann::json launcher_rejections() const {
    std::vector<runtime::ReaderCounts> readers;
    if (game_state_) readers.push_back({game_state_->topic(), &game_state_->counters()});
    if (events_) readers.push_back({events_->topic(), &events_->counters()});
    if (world_) readers.push_back({world_->topic(), &world_->counters()});
    if (team_messages_) readers.push_back({team_messages_->topic(), &team_messages_->counters()});
    return runtime::rejected_status(readers);
  }

  // Fast DDS's shared-memory files of processes that died without removing them (a scripted
  // kill, a crash): removed, and counted in results.json.
  void clean_shared_memory(const std::string& when) {
    const auto counts = comms::clean_shared_memory();
    shared_memory_[when] = {{"zombie_segments_removed", counts.segments},
                            {"zombie_ports_removed", counts.ports},
                            {"in_use", counts.in_use},
                            {"failed_removals", counts.failed_removals}};
    if (counts.segments + counts.ports > 0) {
      out() << "shared memory: removed " << counts.segments << " segments and " << counts.ports
            << " ports of processes that died (" << when << ")" << std::endl;
    }
  }

  // Returns false, with results_error_ set, when results.json could not be written.
  bool write_results(MatchOutcome outcome) {
    nlohmann::json processes = nlohmann::json::object();
    for (const auto& process : processes_) {
      const auto& exit = process.child->exit_info();
      processes[process.name] = {
          {"pid", process.child->pid()},
          {"exit_code", exit ? exit->code : -1},
          {"signal", exit ? exit->signal : 0},
          {"log", process.child->log_path()},
          {"status", read_json(process.status_path)},
          {"scripted_kills", process.scripted_kills},
          {"restarts", process.restarts},
          {"earlier_instances", process.earlier_statuses},
      };
      if (hosts_) {
        const auto& host = hosts_->host_of(process.name);
        processes[process.name]["netns"] = {{"name", host.netns},
                                            {"inode", host.inode},
                                            {"inode_seen", process.netns_inode_seen},
                                            {"inode_at_end", process.netns_inode_at_end}};
      }
    }
    nlohmann::json result = {
        {"outcome", outcome == MatchOutcome::Finished      ? "finished"
                    : outcome == MatchOutcome::Interrupted ? "interrupted"
                                                           : "failed"},
        {"ok", outcome == MatchOutcome::Finished},
        {"domain_id", *options_.config.domain_id},
        {"match_id", options_.config.match_id},
        {"clock", comms::clock_mode_name(options_.config.clock)},
        {"hosts", runtime::hosts_mode_name(options_.config.hosts)},
        {"seed", options_.config.seed},
        {"discovery_s", discovery_s_},
        {"security", {{"on", runtime::security_on(options_.config)}, {"setup_s", security_s_}}},
        {"shared_memory", shared_memory_},
        {"wall_s", seconds_since(start_)},
        {"failures", failures_},
        {"script", script_},
        {"processes", processes},
        {"video", pictures_.value("video", nlohmann::json())},
        {"snapshot", pictures_.value("snapshot", nlohmann::json())},
        {"summary", pictures_.value("summary", nlohmann::json())},
        {"localisation", localisation_},
        {"recording", recording_},
        {"monitor", monitor_json_},
        {"rejected", launcher_rejections()},
    };
    if (hosts_) result["netns"] = netns_;
    // The world's hash chain (world_sim's status; the frames are in world.fingerprint), on top.
    if (processes.contains(runtime::kWorldSimName)) {
      const auto& status = processes[runtime::kWorldSimName]["status"];
      if (status.is_object() && status.contains("fingerprint")) result["fingerprint"] = status["fingerprint"];
    }
    // The controller over every instance of the match (a scripted kill restarts it), and its
    // stalls (the ball within 20 cm of one spot in PLAYING), on top.
    if (const auto* controller = find_process(runtime::kGameControllerName)) {
      std::vector<nlohmann::json> instances = controller->earlier_statuses;
      instances.push_back(processes[runtime::kGameControllerName]["status"]);
      result["controller"] = game_controller::merge_controller_statuses(instances);
      result["stalls"] = result["controller"]["stalls"];
    }
    // The final state is the controller's (its status), not what a gc/state sample said.
    if (const auto final_state = controller_final_state(); final_state.is_object()) result["final_state"] = final_state;
    const auto error = runtime::write_status_file((options_.run_dir / "results.json").string(), result, true);
    results_error_ = error.value_or("");
    return !error;
  }

  MatchOptions options_;
  // Declared before the processes: they are stopped before their namespaces go.
  std::optional<NetnsHosts> hosts_;
  comms::Reader<NetFaults>* net_faults_ = nullptr;  // lives in run()
  uint64_t launcher_netns_inode_ = 0;
  nlohmann::json netns_;
  std::vector<MatchProcess> processes_;
  std::vector<std::string> failures_;
  std::string results_error_;  // why results.json could not be written
  nlohmann::json script_;
  std::optional<GameState> last_state_;  // for the progress line, the video and the monitor only
  fs::path process_table_path_;
  Clock::time_point last_controller_read_{};
  comms::Reader<WorldState>* world_ = nullptr;      // lives in run()
  comms::Reader<GameEvent>* events_ = nullptr;      // lives in run()
  comms::Reader<GameState>* game_state_ = nullptr;  // lives in run()
  comms::Writer<SimControl>* sim_control_ = nullptr;
  uint32_t sim_control_revision_ = 0;
  std::vector<PendingRestart> pending_restarts_;
  std::optional<Clock::time_point> stall_until_;
  std::mutex console_mutex_;  // the controller's stdin, shared with the forwarding thread
  bool console_ended_ = false;
  bool match_over_ = false;  // under console_mutex_
  std::optional<WorldState> last_world_;
  std::unique_ptr<monitor::MatchVideo> video_;
  record::Recorder* recorder_ = nullptr;                 // lives in run()
  monitor::LiveServer* monitor_ = nullptr;               // lives in run()
  comms::Reader<TeamMessage>* team_messages_ = nullptr;  // lives in run(), with the monitor only
  monitor::LiveState live_;
  Clock::time_point last_monitor_frame_{};
  nlohmann::json monitor_json_;
  nlohmann::json recording_ = nlohmann::json::object();
  nlohmann::json pictures_ = nlohmann::json::object();
  nlohmann::json localisation_;                              // from the match log (write_summary); null without one
  nlohmann::json shared_memory_ = nlohmann::json::object();  // clean_shared_memory's counts
  Clock::time_point start_ = Clock::now();
  double discovery_s_ = -1;
  double security_s_ = 0;  // making the security folder
  ProgressLine progress_{std::cout, ::isatty(STDOUT_FILENO) == 1};
  std::optional<runtime::InputReader> console_;  // last: its thread uses the members above
};

}  // namespace

MatchOutcome run_match(MatchOptions options) {
  const MatchOutcome outcome = MatchRunner(std::move(options)).run();
  // The launcher's own participant is gone now too: what Fast DDS left of it in /dev/shm (its
  // port, which the match's processes had open) goes as well.
  comms::clean_shared_memory();
  return outcome;
}

}  // namespace fourlegs::launcher
