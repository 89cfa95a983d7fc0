// fourlegs: the match launcher. `fourlegs match [config.yaml]` plays a match with every robot,
// the simulator and the game controller as separate processes; `fourlegs compare A B` compares
// two runs frame by frame; `fourlegs experiment NAME` runs one of the thesis's experiments;
// `fourlegs replay LOG` reads a match log; `fourlegs sweep PLAN` plays many matches.

#include "compare.hpp"
#include "experiment.hpp"
#include "match.hpp"
#include "netns.hpp"
#include "replay.hpp"
#include "sweep.hpp"

#include <fourlegs/comms/participant.hpp>
#include <fourlegs/game_controller/script.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>

namespace {

using namespace fourlegs;

// A script's kill or restart of a robot that does not take part in this match could only fail
// in the middle of it: name every such line before anything starts.
std::vector<std::string> robots_not_in_match(const game_controller::script::Script& script,
                                             const runtime::MatchConfig& config) {
  namespace script_ns = game_controller::script;
  const auto processes = runtime::match_processes(config);
  std::vector<std::string> errors;
  for (const auto& timed : script.commands) {
    const script_ns::ProcessTarget* target = nullptr;
    if (const auto* kill = std::get_if<script_ns::Kill>(&timed.command)) target = &kill->target;
    if (const auto* restart = std::get_if<script_ns::Restart>(&timed.command)) target = &restart->target;
    if (!target || target->kind != script_ns::ProcessTarget::Kind::Robot) continue;
    const std::string name = runtime::agent_name(target->robot.team, target->robot.player);
    if (std::find(processes.begin(), processes.end(), name) != processes.end()) continue;
    const runtime::TeamConfig* team = runtime::find_team(config, target->robot.team);
    const std::string colour(league::team_name(target->robot.team));
    errors.push_back(
        script.file + ":" + std::to_string(timed.line) + ":1: '" + script_ns::to_string(timed) + "': " + colour + " " +
        std::to_string(target->robot.player) + " does not take part in this match (" +
        (team ? "teams." + colour + ".robots is " + std::to_string(team->robots) : "no " + colour + " team") +
        "); name a robot of the match or change the config");
  }
  return errors;
}

// --monitor's value: empty for the default port, else a number 0-65535.
std::optional<int> parse_port(const std::string& text) {
  if (text.empty()) return launcher::kDefaultMonitorPort;
  if (text.size() > 5 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int port = std::stoi(text);
  if (port > 65535) return std::nullopt;
  return port;
}

std::filesystem::path own_bin_dir() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

}  // namespace

// Only setup errors (CLI11 construction, allocation) can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  CLI::App app{"fourlegs: the 2005 four-legged-league team as a distributed system"};
  app.require_subcommand(1);
  auto* match = app.add_subcommand("match", "play a match: simulator, game controller and robots as processes");

  std::string config_path;
  std::string run_dir;
  std::optional<int> domain;
  std::optional<std::string> clock;
  std::optional<uint32_t> seed;
  std::optional<std::string> only_team;
  std::optional<int> robots;
  std::optional<int> half_secs;
  std::optional<int> halves;
  bool no_video = false;
  std::string script_path;
  match->add_option("config", config_path, "match config (YAML); defaults to the built-in 4v4 match")
      ->check(CLI::ExistingFile);
  match->add_option("--run-dir", run_dir, "where to write logs and results (default runs/<time>-d<domain>)");
  match->add_option("--domain", domain, "DDS domain id (0-232); default: a free one")->check(CLI::Range(0, 232));
  match->add_option("--clock", clock, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  match->add_option("--seed", seed, "random seed of the match");
  match->add_option("--team", only_team, "play one team only: blue or red")->check(CLI::IsMember({"blue", "red"}));
  match->add_option("--robots", robots, "robots per team (1-4)")->check(CLI::Range(1, 4));
  match->add_option("--half-secs", half_secs, "length of a half in seconds")->check(CLI::Range(1, 3600));
  match->add_option("--halves", halves, "number of halves (1 or 2)")->check(CLI::Range(1, 2));
  match->add_flag("--no-video", no_video, "do not write match.avi (final.png is still written)");
  bool no_record = false;
  int record_images = 0;
  match->add_flag("--no-record", no_record, "do not write the match log match.mcap (docs/match-log.md)");
  match
      ->add_option("--record-images", record_images,
                   "also record the camera images of every Nth frame in match.mcap (big: 65 KB a robot a frame)")
      ->check(CLI::Range(1, 100000));
  match
      ->add_option("--script", script_path,
                   "run this controller script (docs/scripts.md); a failed expect fails the match")
      ->check(CLI::ExistingFile);
  bool netns = false;
  match->add_flag("--netns", netns,
                  "separate hosts: every robot in its own network namespace, net faults by nftables (as "
                  "match.hosts: netns; needs root)");
  std::string monitor_port;
  auto* monitor_option =
      match
          ->add_option("--monitor", monitor_port,
                       "serve the live monitor at http://127.0.0.1:PORT/ (default 8765; 0: any free port; "
                       "docs/monitor.md)")
          ->expected(0, 1);
  bool console = false;
  match->add_flag("--console", console,
                  "type controller commands (docs/scripts.md) on stdin during the match; end of input ends the "
                  "console, not the match");
  auto* compare = app.add_subcommand("compare", "the first frame where two runs differ, and what differs");
  std::string run_a;
  std::string run_b;
  compare->add_option("run_a", run_a, "a run folder (or its world.fingerprint)")->required()->check(CLI::ExistingPath);
  compare->add_option("run_b", run_b, "the run to compare it with")->required()->check(CLI::ExistingPath);
  auto* experiment = app.add_subcommand("experiment", "run one of the thesis's experiments (docs/experiments.md)");
  launcher::ExperimentCommand experiment_command;
  bool list = false;
  bool ideal = false;
  bool calibrated = false;
  bool quiet = false;
  std::string experiment_config;
  std::string experiment_out = "runs/experiments";
  experiment->add_option("name", experiment_command.name, "the experiment (--list names them)");
  experiment->add_flag("--list", list, "name every experiment and what it measures");
  experiment->add_option("--runs", experiment_command.runs, "runs per condition (default: the experiment's)")
      ->check(CLI::Range(1, 100000));
  experiment->add_option("--seed", experiment_command.seed, "seed of the first run; run i uses seed + i");
  experiment->add_option("--out", experiment_out,
                         "where to write <name>.csv and <name>.png (default runs/experiments)");
  experiment->add_option("--config", experiment_config, "a match config whose reality_gap: section the simulator uses")
      ->check(CLI::ExistingFile);
  experiment->add_flag("--ideal", ideal, "every reality-gap model off (reality_gap: {ideal: true})");
  experiment->add_flag("--calibrated", calibrated,
                       "every reality-gap model at its calibrated value (reality_gap: {calibrated: true})");
  experiment->add_flag("--no-progress", quiet, "no progress bar on stderr");
  auto* replay = app.add_subcommand("replay", "read a match log (match.mcap): info, video, or play it in the monitor");
  launcher::ReplayOptions replay_options;
  std::string replay_log;
  std::string replay_video;
  std::string replay_summary;
  std::string replay_monitor_port;
  replay->add_option("log", replay_log, "the match log (RUN/match.mcap)")->required()->check(CLI::ExistingFile);
  replay->add_flag("--info", replay_options.info, "say what the log holds: topics, counts, game time, damage");
  replay->add_flag("--json", replay_options.json, "with --info: as one JSON object");
  replay->add_option("--video", replay_video, "render the top-down match video from the log into this file (.avi)");
  replay->add_option("--summary", replay_summary,
                     "draw the match's score, attackers, localisation error and penalties over time into this PNG");
  auto* replay_monitor = replay
                             ->add_option("--monitor", replay_monitor_port,
                                          "play the match in the monitor at http://127.0.0.1:PORT/ (default 8765; 0: "
                                          "any free port), with play, pause, speed and seek")
                             ->expected(0, 1);
  replay->add_option("--speed", replay_options.speed, "with --monitor: times game time at the start (default 1)");
  auto* sweep = app.add_subcommand("sweep", "play a plan of many matches, here or on Slurm (docs/sweeps.md)");
  launcher::SweepOptions sweep_options;
  std::string sweep_plan;
  std::string sweep_out;
  bool sweep_no_wait = false;
  std::optional<int> sweep_task;
  sweep->add_option("plan", sweep_plan, "the sweep plan (YAML)")->check(CLI::ExistingFile);
  sweep->add_option("--out", sweep_out, "the sweep's folder: one run folder per match, and its summary");
  sweep
      ->add_option("--engine", sweep_options.engine, "local (this machine; the default) or slurm (an sbatch array job)")
      ->check(CLI::IsMember({"local", "slurm"}));
  sweep->add_option("--jobs", sweep_options.jobs, "local: matches played at once (default: the plan's jobs, else 1)")
      ->check(CLI::Range(1, 256));
  sweep->add_flag("--no-wait", sweep_no_wait, "slurm: submit and return the job id without waiting");
  sweep->add_option("--task", sweep_task, "play run INDEX of the plan only (what each Slurm array task runs)")
      ->check(CLI::Range(0, 10000000))
      ->group("");
  auto* sweep_summary = sweep->add_subcommand("summary", "summarise a sweep's folder: table, CSV, plots, tests");
  std::string summary_dir;
  sweep_summary->add_option("dir", summary_dir, "the sweep's folder (--out of `fourlegs sweep`)")
      ->required()
      ->check(CLI::ExistingDirectory);
  if (const auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  if (*replay) {
    replay_options.log = replay_log;
    replay_options.video = replay_video;
    replay_options.summary = replay_summary;
    if (replay_monitor->count() > 0) {
      const auto port = parse_port(replay_monitor_port);
      if (!port) {
        std::cerr << "fourlegs replay: --monitor " << replay_monitor_port
                  << ": give a port number 0-65535 (0: any free one)\n";
        return 2;
      }
      replay_options.monitor_port = *port;
      runtime::install_shutdown_handlers();
    }
    return launcher::replay(replay_options, std::cout, std::cerr);
  }
  if (*sweep) {
    if (*sweep_summary) return launcher::sweep_summary(summary_dir, std::cout, std::cerr);
    if (sweep_plan.empty() || sweep_out.empty()) {
      std::cerr << "fourlegs sweep: give a plan and --out DIR (`fourlegs sweep PLAN --out DIR`), or `fourlegs sweep "
                   "summary DIR`\n";
      return 2;
    }
    sweep_options.plan = sweep_plan;
    sweep_options.out = sweep_out;
    sweep_options.wait = !sweep_no_wait;
    sweep_options.task = sweep_task;
    sweep_options.bin_dir = own_bin_dir();
    sweep_options.progress = ::isatty(STDERR_FILENO) == 1;
    runtime::install_shutdown_handlers();
    return launcher::run_sweep(sweep_options, std::cout, std::cerr);
  }
  if (*compare) return launcher::compare_runs(run_a, run_b, std::cout, std::cerr);
  if (*experiment) {
    if (list) {
      launcher::list_experiments(std::cout);
      return 0;
    }
    if (experiment_command.name.empty()) {
      std::cerr << "fourlegs experiment: name an experiment; `fourlegs experiment --list` names them\n";
      return 2;
    }
    try {
      if (!experiment_config.empty()) {
        experiment_command.gap = runtime::load_match_config(experiment_config).reality_gap;
      }
      if (ideal && calibrated) throw runtime::ConfigError("--ideal and --calibrated exclude each other; keep one");
      if (ideal) experiment_command.gap = world_sim::ideal_world();
      if (calibrated) experiment_command.gap = world_sim::calibrated_gap();
      experiment_command.out_dir = experiment_out;
      experiment_command.progress = !quiet;
      return launcher::run_experiment(experiment_command, std::cout, std::cerr);
    } catch (const runtime::ConfigError& e) {
      std::cerr << "fourlegs experiment: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "fourlegs experiment: " << e.what() << "\n";
      return 1;
    }
  }

  launcher::MatchOptions options;
  try {
    if (!config_path.empty()) options.config = runtime::load_match_config(config_path);
    auto& config = options.config;
    if (domain) config.domain_id = domain;
    if (clock) config.clock = comms::parse_clock_mode(*clock).value_or(config.clock);
    if (seed) config.seed = *seed;
    if (half_secs) config.half_duration_s = *half_secs;
    if (halves) config.halves = *halves;
    if (only_team) {
      const league::Team team_colour = league::parse_team(*only_team).value_or(league::Team::Blue);
      std::erase_if(config.teams, [&](const runtime::TeamConfig& team) { return team.colour != team_colour; });
      if (config.teams.empty()) {
        config.teams.push_back(
            {team_colour, 4,
             team_colour == league::Team::Blue ? league::Behaviour::Thesis : league::Behaviour::Baseline});
      }
    }
    if (robots) {
      for (auto& team : config.teams) team.robots = *robots;
    }
    if (netns) config.hosts = runtime::HostsMode::Netns;
    runtime::check_match_config(config, config_path.empty() ? "command line" : config_path);
    // Two matches on one domain would hear each other's referee and simulator: an explicit
    // domain another match (or any DDS program) is on is refused, with nothing started.
    if (config.domain_id && comms::domain_in_use(*config.domain_id)) {
      throw runtime::ConfigError("domain " + std::to_string(*config.domain_id) +
                                 " is in use by another match or DDS program on this host; give another --domain "
                                 "(or match.domain_id), or none to have a free one picked");
    }
    if (config.hosts == runtime::HostsMode::Netns) {
      // Refused before anything starts: nothing to clean up, and the user learns the fix.
      if (const auto why = launcher::netns_unavailable()) throw runtime::ConfigError(*why);
      if (!config.peer_hosts.empty()) {
        throw runtime::ConfigError(
            "'match.peer_hosts' is set by the launcher with match.hosts: netns (every namespace's address); remove it");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "fourlegs match: " << e.what() << "\n";
    return 2;
  }
  options.run_dir = run_dir;
  options.bin_dir = own_bin_dir();
  options.video = !no_video;
  options.record = !no_record;
  options.record_images_every = record_images;
  options.console = console;
  if (monitor_option->count() > 0) {
    options.monitor_port = parse_port(monitor_port);
    if (!options.monitor_port) {
      std::cerr << "fourlegs match: --monitor " << monitor_port << ": give a port number 0-65535 (0: any free one)\n";
      return 2;
    }
  }
  if (!script_path.empty()) {
    // Nothing runs from a script that does not parse: check it before starting any process.
    std::ifstream file(script_path);
    const std::string text{std::istreambuf_iterator<char>(file), {}};
    const auto parsed = game_controller::script::parse_script(text, script_path);
    if (const auto* errors = std::get_if<std::vector<game_controller::script::ParseError>>(&parsed)) {
      for (const auto& error : *errors) std::cerr << error.to_string() << "\n";
      return 2;
    }
    if (const auto errors = robots_not_in_match(std::get<game_controller::script::Script>(parsed), options.config);
        !errors.empty()) {
      for (const auto& error : errors) std::cerr << error << "\n";
      return 2;
    }
    options.script = script_path;
  }

  runtime::install_shutdown_handlers();
  spdlog::set_level(spdlog::level::warn);
  try {
    return static_cast<int>(launcher::run_match(std::move(options)));
  } catch (const std::exception& e) {
    std::cerr << "fourlegs match: " << e.what() << "\n";
    return 1;
  }
}
