#include "sweep.hpp"

#include "process.hpp"

#include <fourlegs/comms/participant.hpp>
#include <fourlegs/league/hash.hpp>
#include <fourlegs/runtime/shutdown.hpp>
#include <fourlegs/sweep/plan.hpp>
#include <fourlegs/sweep/summary.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <deque>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

namespace fourlegs::launcher {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// A variant's config, to tell whether the runs already in DIR were played with it.
std::string fingerprint(const std::string& text) {
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << league::fnv1a(text);
  return out.str();
}

double planned_game_s(const sweep::Variant& variant) {
  return static_cast<double>(variant.config.half_duration_s) * variant.config.halves;
}

fs::path config_file(const fs::path& out, const sweep::Variant& variant) {
  return out / "configs" / (variant.name + ".yaml");
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial);
    file << text;
    if (!file.flush()) throw std::runtime_error(path.string() + ": cannot write (check the folder and the disk)");
  }
  fs::rename(partial, path);
}

// The sweep's description in DIR: what `sweep summary` reads, and what a rerun checks its plan
// against. A variant whose config changed would mix matches of two configs in one row.
void write_sweep_description(const sweep::Plan& plan, const fs::path& out) {
  const fs::path file = out / "sweep.json";
  std::map<std::string, std::string> before;
  if (fs::exists(file)) {
    try {
      const auto old = nlohmann::json::parse(read_text(file));
      for (const auto& variant : old.at("variants")) {
        before[variant.at("name").get<std::string>()] = variant.at("config_fingerprint").get<std::string>();
      }
    } catch (const nlohmann::json::exception& e) {
      throw sweep::PlanError(file.string() + ": is not a sweep description (" + e.what() +
                             "); give another --out, or remove the folder");
    }
  }
  nlohmann::json description = {{"name", plan.name},
                                {"plan", plan.file.string()},
                                {"variants", nlohmann::json::array()},
                                {"runs", nlohmann::json::array()}};
  fs::create_directories(out / "configs");
  for (const auto& variant : plan.variants) {
    const std::string print = fingerprint(variant.config_yaml + "\nscript: " + variant.script.string());
    if (const auto it = before.find(variant.name); it != before.end() && it->second != print) {
      throw sweep::PlanError(plan.file.string() + ":" + std::to_string(variant.line) + ": variant '" + variant.name +
                             "' has another config or script than the matches already in " + out.string() +
                             " were played with; give another --out (or rename the variant)");
    }
    write_text(config_file(out, variant), variant.config_yaml);
    description["variants"].push_back({{"name", variant.name},
                                       {"config", config_file(out, variant).string()},
                                       {"config_fingerprint", print},
                                       {"script", variant.script.string()},
                                       {"game_s", planned_game_s(variant)}});
  }
  for (const auto& run : plan.runs()) {
    description["runs"].push_back({{"index", run.index},
                                   {"variant", run.variant},
                                   {"seed", run.seed},
                                   {"repeat", run.repeat},
                                   {"dir", run.dir.string()}});
  }
  write_text(file, description.dump(2) + "\n");
}

// An flock held while a match of a run folder is played. The sweep hands it to the match's
// launcher (and so to its processes): the lock lasts as long as any of them, even past a killed
// sweep, and a rerun does not start a second match in a folder an orphan still writes.
class RunLock {
 public:
  // Nullopt when another process holds it.
  static std::unique_ptr<RunLock> try_take(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);  // inherited on purpose: no O_CLOEXEC
    if (fd < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      return nullptr;
    }
    return std::unique_ptr<RunLock>(new RunLock(fd));
  }
  ~RunLock() { release(); }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  // Our copy of the descriptor; the children's copies keep the lock.
  void release() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  int fd_;
};

fs::path lock_path(const fs::path& out, const sweep::RunSpec& run) { return sweep::run_lock_path(out, run.dir); }

// A domain no running match of ours has and no other DDS program uses, from `start` on.
int free_domain(int start, const std::set<int>& taken) {
  for (int i = 0; i < comms::kMaxDomainId; ++i) {
    const int domain = 1 + (start - 1 + i) % comms::kMaxDomainId;
    if (!taken.contains(domain) && !comms::domain_in_use(domain)) return domain;
  }
  throw std::runtime_error("no free DDS domain: are 232 matches running on this host? Give fewer --jobs");
}

std::vector<std::string> match_command(const SweepOptions& options, const sweep::Plan& plan, const sweep::RunSpec& run,
                                       int domain) {
  const sweep::Variant& variant = *plan.find_variant(run.variant);
  std::vector<std::string> argv = {(options.bin_dir / "fourlegs").string(),
                                   "match",
                                   config_file(options.out, variant).string(),
                                   "--seed",
                                   std::to_string(run.seed),
                                   "--domain",
                                   std::to_string(domain),
                                   "--run-dir",
                                   (options.out / run.dir).string()};
  if (!plan.video) argv.emplace_back("--no-video");
  if (!plan.record) argv.emplace_back("--no-record");
  if (!variant.script.empty()) argv.insert(argv.end(), {"--script", variant.script.string()});
  return argv;
}

// A match being played: its launcher, and the lock of its folder.
struct Running {
  sweep::RunSpec run;
  int domain = 0;
  std::unique_ptr<ChildProcess> launcher;
  Clock::time_point start;
};

// Starts the launcher of `run` in a fresh run folder (what an earlier try left is removed).
// Nullopt when the folder is still locked by an earlier sweep's match that is stopping.
std::optional<Running> start_match(const SweepOptions& options, const sweep::Plan& plan, const sweep::RunSpec& run,
                                   int domain) {
  fs::create_directories(lock_path(options.out, run).parent_path());
  auto lock = RunLock::try_take(lock_path(options.out, run));
  if (!lock) return std::nullopt;
  const fs::path dir = options.out / run.dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  Running running{run, domain, nullptr, Clock::now()};
  running.launcher = std::make_unique<ChildProcess>(run.dir.string(), match_command(options, plan, run, domain),
                                                    (dir / "launcher.log").string());
  running.launcher->start();
  lock->release();
  return running;
}

// "1 match", "4 matches".
std::string count_of(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string minutes(double seconds) {
  if (seconds < 90) return std::to_string(static_cast<int>(seconds)) + " s";
  return std::to_string(std::lround(seconds / 60.0)) + " min";
}

// "[=========          ] 12/40 done, 2 running, 1 failed, about 25 min left"
class SweepProgress {
 public:
  SweepProgress(std::ostream& err, bool on, int total) : err_(err), on_(on), total_(total) {}
  void draw(int done, int running, int failed, std::optional<double> left_s) {
    if (!on_) return;
    constexpr int kWidth = 24;
    const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
    std::string line = "[" + std::string(static_cast<std::size_t>(filled), '=') +
                       std::string(static_cast<std::size_t>(kWidth - filled), ' ') + "] " + std::to_string(done) + "/" +
                       std::to_string(total_) + " done, " + std::to_string(running) + " running, " +
                       std::to_string(failed) + " failed";
    if (left_s) line += ", about " + minutes(*left_s) + " left";
    err_ << "\r\033[K" << line << std::flush;
    shown_ = true;
  }
  void clear() {
    if (shown_) err_ << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  std::ostream& err_;
  bool on_;
  int total_;
  bool shown_ = false;
};

// "blue 5-0 red, 151 s (8.0x)" or the reason it failed.
std::string finished_line(const sweep::MatchRow& row) {
  if (row.status != sweep::MatchStatus::Finished) return "FAILED: " + row.reason;
  std::ostringstream line;
  line << "blue " << row.goals_for << "-" << row.goals_against << " red, " << std::fixed << std::setprecision(0)
       << row.wall_s << " s (" << std::setprecision(1) << row.speed() << "x)";
  return line.str();
}

sweep::MatchRow read_run(const SweepOptions& options, const sweep::Plan& plan, const sweep::RunSpec& run) {
  return sweep::read_match(options.out, run.variant, run.seed, run.repeat, run.dir,
                           planned_game_s(*plan.find_variant(run.variant)));
}

void list_failures(const std::vector<sweep::MatchRow>& rows, std::ostream& out) {
  bool any = false;
  for (const auto& row : rows) {
    if (row.status != sweep::MatchStatus::Failed) continue;
    if (!any) out << "failed matches (rerun the same command to play them again):\n";
    any = true;
    out << "  " << row.dir.string() << ": " << row.reason << "\n";
  }
}

int finish(const SweepOptions& options, const sweep::Plan& plan, std::ostream& out) {
  std::vector<sweep::MatchRow> rows;
  int complete = 0;
  for (const auto& run : plan.runs()) {
    rows.push_back(read_run(options, plan, run));
    if (rows.back().status == sweep::MatchStatus::Finished) ++complete;
  }
  list_failures(rows, out);
  out << "sweep " << plan.name << ": " << complete << " of " << count_of(rows.size(), "match", "matches")
      << " complete in " << options.out.string() << "; `fourlegs sweep summary " << options.out.string()
      << "` summarises them" << std::endl;
  return complete == static_cast<int>(rows.size()) ? 0 : 1;
}

int run_local(const SweepOptions& options, const sweep::Plan& plan, std::vector<sweep::RunSpec> pending,
              std::ostream& out, std::ostream& err) {
  const int jobs = options.jobs > 0 ? options.jobs : plan.jobs;
  const int total = static_cast<int>(plan.runs().size());
  int done = total - static_cast<int>(pending.size());
  int failed = 0;
  int finished_here = 0;
  double wall_here = 0;
  SweepProgress progress(err, options.progress, total);
  std::vector<Running> running;
  auto left_s = [&]() -> std::optional<double> {
    if (finished_here == 0) return std::nullopt;
    const double per_match = wall_here / finished_here;
    return per_match * static_cast<double>(pending.size() + running.size()) / jobs;
  };
  auto redraw = [&] { progress.draw(done, static_cast<int>(running.size()), failed, left_s()); };
  std::deque<sweep::RunSpec> queue(pending.begin(), pending.end());
  auto last_draw = Clock::now();
  while (!queue.empty() || !running.empty()) {
    if (runtime::shutdown_requested()) break;
    // Fill the free slots; a folder still locked by an earlier sweep's stopping match waits.
    for (std::size_t tries = queue.size(); tries > 0 && static_cast<int>(running.size()) < jobs; --tries) {
      const sweep::RunSpec run = queue.front();
      queue.pop_front();
      std::set<int> taken;
      for (const auto& r : running) taken.insert(r.domain);
      auto started = start_match(options, plan, run, free_domain(1 + (run.index * 37) % comms::kMaxDomainId, taken));
      if (!started) {
        queue.push_back(run);
        continue;
      }
      running.push_back(std::move(*started));
    }
    pending.assign(queue.begin(), queue.end());
    for (auto it = running.begin(); it != running.end();) {
      if (!it->launcher->poll()) {
        ++it;
        continue;
      }
      const sweep::MatchRow row = read_run(options, plan, it->run);
      ++done;
      if (row.status == sweep::MatchStatus::Finished) {
        ++finished_here;
        wall_here += std::chrono::duration<double>(Clock::now() - it->start).count();
      } else {
        ++failed;
      }
      progress.clear();
      out << "[" << done << "/" << total << "] " << it->run.dir.string() << ": " << finished_line(row) << std::endl;
      it = running.erase(it);
      redraw();
    }
    if (Clock::now() - last_draw > std::chrono::seconds(1)) {
      redraw();
      last_draw = Clock::now();
    }
    runtime::wait_for_shutdown(std::chrono::milliseconds(100));
  }
  progress.clear();
  if (runtime::shutdown_requested()) {
    // Each launcher stops its match cleanly on SIGTERM (its results.json says interrupted).
    for (auto& r : running) r.launcher->signal(SIGTERM);
    for (auto& r : running) r.launcher->stop(std::chrono::seconds(30));
    out << "sweep stopped: " << running.size() + pending.size()
        << " matches not complete; rerun the same command to go on" << std::endl;
    return 130;
  }
  return finish(options, plan, out);
}

// "0-3,7,9-12": Slurm's --array list of the pending indices.
std::string array_list(const std::vector<sweep::RunSpec>& pending) {
  std::string list;
  for (std::size_t i = 0; i < pending.size();) {
    std::size_t j = i;
    while (j + 1 < pending.size() && pending[j + 1].index == pending[j].index + 1) ++j;
    list += (list.empty() ? "" : ",") + std::to_string(pending[i].index);
    if (j > i) list += "-" + std::to_string(pending[j].index);
    i = j + 1;
  }
  return list;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

fs::path write_sbatch_script(const SweepOptions& options, const sweep::Plan& plan,
                             const std::vector<sweep::RunSpec>& pending) {
  const auto& slurm = plan.slurm;
  const fs::path dir = options.out / "slurm";
  fs::create_directories(dir);
  std::ostringstream script;
  script << "#!/bin/bash\n"
         << "# Written by `fourlegs sweep " << plan.file.string() << " --out " << options.out.string()
         << " --engine slurm`:\n# one array task per match not yet complete; each plays its match into its run "
            "folder.\n"
         << "#SBATCH --job-name=fourlegs-" << plan.name << "\n"
         << "#SBATCH --array=" << array_list(pending)
         << (slurm.max_parallel > 0 ? "%" + std::to_string(slurm.max_parallel) : "") << "\n"
         << "#SBATCH --ntasks=1\n"
         << "#SBATCH --cpus-per-task=" << slurm.cpus_per_task << "\n"
         << "#SBATCH --time=" << slurm.time_limit << "\n"
         << "#SBATCH --output=" << (dir / "task-%a.out").string() << "\n";
  if (!slurm.partition.empty()) script << "#SBATCH --partition=" << slurm.partition << "\n";
  if (!slurm.mem.empty()) script << "#SBATCH --mem=" << slurm.mem << "\n";
  script << "set -eu\n";
  if (!slurm.setup.empty()) script << slurm.setup << "\n";
  script << "exec " << shell_quote((options.bin_dir / "fourlegs").string()) << " sweep "
         << shell_quote(plan.file.string()) << " --out " << shell_quote(options.out.string())
         << " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  fs::path path = dir / "sweep.sbatch";
  write_text(path, script.str());
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return path;
}

std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

int run_slurm(const SweepOptions& options, const sweep::Plan& plan, const std::vector<sweep::RunSpec>& pending,
              std::ostream& out, std::ostream& err) {
  const auto sbatch = find_program("sbatch");
  if (!sbatch) {
    err << "fourlegs sweep: sbatch is not on PATH: install Slurm's client (Debian: slurm-client) or use "
           "--engine local\n";
    return 2;
  }
  // What earlier tries left in the folders of the matches to play goes now, so a results.json
  // seen while the job runs is this job's.
  for (const auto& run : pending) {
    if (!sweep::run_locked(options.out, run.dir)) fs::remove_all(options.out / run.dir);
  }
  const fs::path script = write_sbatch_script(options, plan, pending);
  std::vector<std::string> argv = {sbatch->string(), "--parsable"};
  if (options.wait) argv.emplace_back("--wait");
  argv.push_back(script.string());
  const fs::path log = options.out / "slurm" / "sbatch.out";
  ChildProcess submit("sbatch", argv, log.string());
  submit.start();
  const int total = static_cast<int>(plan.runs().size());
  SweepProgress progress(err, options.progress, total);
  std::set<int> reported;
  std::optional<std::string> job;
  auto read_job_id = [&] {
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line)) {
      const auto digits = line.substr(0, line.find(';'));
      if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos) return std::optional(digits);
    }
    return std::optional<std::string>();
  };
  int done = total - static_cast<int>(pending.size());
  int failed = 0;
  while (!submit.poll()) {
    if (runtime::shutdown_requested()) {
      submit.stop(std::chrono::seconds(5));
      progress.clear();
      out << "stopped waiting; the job " << (job ? *job : std::string("(id in ") + log.string() + ")")
          << " goes on in Slurm (scancel it to stop it); rerun the same command to go on" << std::endl;
      return 130;
    }
    if (!job && (job = read_job_id())) {
      progress.clear();
      out << "submitted Slurm job " << *job << ": " << pending.size() << " tasks (" << script.string() << ")"
          << std::endl;
    }
    int started = 0;
    for (const auto& run : pending) {
      if (reported.contains(run.index)) continue;
      if (fs::exists(options.out / run.dir / "launcher.log")) ++started;
      // The launcher writes results.json last, finished or failed.
      if (!fs::exists(options.out / run.dir / "results.json")) continue;
      const auto row = read_run(options, plan, run);
      reported.insert(run.index);
      ++done;
      if (row.status != sweep::MatchStatus::Finished) ++failed;
      --started;
      progress.clear();
      out << "[" << done << "/" << total << "] " << run.dir.string() << ": " << finished_line(row) << std::endl;
    }
    progress.draw(done, started, failed, std::nullopt);
    runtime::wait_for_shutdown(std::chrono::milliseconds(500));
  }
  progress.clear();
  if (!job) job = read_job_id();
  const auto& exit = submit.exit_info();
  if (!job) {
    err << "fourlegs sweep: sbatch " << (exit ? exit->describe() : "ended") << " without a job id: " << read_text(log);
    return 2;
  }
  if (!options.wait) {
    out << "submitted Slurm job " << *job << ": " << pending.size() << " tasks writing into " << options.out.string()
        << "; `squeue -j " << *job << "` shows them; rerun this command (it plays only what is not complete) or "
        << "`fourlegs sweep summary " << options.out.string() << "` when they are done" << std::endl;
    return 0;
  }
  for (const auto& run : pending) {
    if (reported.contains(run.index)) continue;
    const auto row = read_run(options, plan, run);
    out << "[" << ++done << "/" << total << "] " << run.dir.string() << ": " << finished_line(row) << std::endl;
  }
  return finish(options, plan, out);
}

// One run of the plan, in this process's terms: what a Slurm array task does.
int run_task(const SweepOptions& options, const sweep::Plan& plan, std::ostream& out, std::ostream& err) {
  const auto runs = plan.runs();
  if (*options.task < 0 || *options.task >= static_cast<int>(runs.size())) {
    err << "fourlegs sweep: --task " << *options.task << ": the plan has runs 0 to " << runs.size() - 1 << "\n";
    return 2;
  }
  if (!fs::exists(options.out / "sweep.json")) {
    err << "fourlegs sweep: " << (options.out / "sweep.json").string()
        << " is missing: run `fourlegs sweep PLAN --out DIR` first (it writes the sweep's folder)\n";
    return 2;
  }
  const auto& run = runs[static_cast<std::size_t>(*options.task)];
  // The plan may have changed since the job was submitted: the task plays the run sweep.json
  // (written at submission) names at its index, or none.
  try {
    const auto description = nlohmann::json::parse(read_text(options.out / "sweep.json"));
    const auto& described = description.at("runs").at(static_cast<std::size_t>(*options.task));
    if (described.at("dir").get<std::string>() != run.dir.string()) {
      err << "fourlegs sweep: --task " << *options.task << ": the plan now puts " << run.dir.string()
          << " there, and the submitted sweep " << described.at("dir").get<std::string>()
          << "; the plan changed after submission: submit it again\n";
      return 2;
    }
  } catch (const nlohmann::json::exception& e) {
    err << "fourlegs sweep: " << (options.out / "sweep.json").string() << " has no run " << *options.task << " ("
        << e.what() << "); submit the sweep again\n";
    return 2;
  }
  if (sweep::results_complete(options.out / run.dir / "results.json")) {
    out << run.dir.string() << ": already complete" << std::endl;
    return 0;
  }
  // Tasks of one job that share a node start from different domains and step past used ones.
  auto running = start_match(options, plan, run, free_domain(1 + (run.index * 37) % comms::kMaxDomainId, {}));
  if (!running) {
    err << "fourlegs sweep: " << run.dir.string() << " is being played by another process (its lock "
        << lock_path(options.out, run).string() << " is held)\n";
    return 1;
  }
  while (!running->launcher->poll()) {
    if (runtime::shutdown_requested()) {
      running->launcher->stop(std::chrono::seconds(30));
      return 130;
    }
    runtime::wait_for_shutdown(std::chrono::milliseconds(200));
  }
  const auto row = read_run(options, plan, run);
  out << run.dir.string() << ": " << finished_line(row) << std::endl;
  return row.status == sweep::MatchStatus::Finished ? 0 : 1;
}

// Only one sweep at a time in a folder; a second is refused with the holder named.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_;
  bool held_ = false;
};

}  // namespace

int run_sweep(const SweepOptions& given, std::ostream& out, std::ostream& err) {
  SweepOptions options = given;
  try {
    const sweep::Plan plan = sweep::load_plan(options.plan);
    options.plan = plan.file;
    options.out = fs::absolute(options.out).lexically_normal();
    if (options.task) return run_task(options, plan, out, err);
    fs::create_directories(options.out);
    FolderLock lock(options.out / "sweep.lock");
    if (!lock.held()) {
      err << "fourlegs sweep: another sweep is running in " << options.out.string()
          << "; wait for it, or give another --out\n";
      return 2;
    }
    write_sweep_description(plan, options.out);
    std::vector<sweep::RunSpec> pending;
    const auto runs = plan.runs();
    for (const auto& run : runs) {
      if (!sweep::results_complete(options.out / run.dir / "results.json")) pending.push_back(run);
    }
    out << "sweep " << plan.name << ": " << count_of(runs.size(), "match", "matches") << " ("
        << count_of(plan.variants.size(), "variant", "variants") << "), " << runs.size() - pending.size()
        << " complete already, " << pending.size() << " to play, "
        << (options.engine == "slurm" ? std::string("on Slurm")
                                      : std::to_string(options.jobs > 0 ? options.jobs : plan.jobs) + " at once")
        << std::endl;
    if (pending.empty()) return finish(options, plan, out);
    if (options.engine == "slurm") return run_slurm(options, plan, pending, out, err);
    return run_local(options, plan, std::move(pending), out, err);
  } catch (const sweep::PlanError& e) {
    err << "fourlegs sweep: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "fourlegs sweep: " << e.what() << "\n";
    return 2;
  }
}

int sweep_summary(const fs::path& dir, std::ostream& out, std::ostream& err) {
  try {
    const auto summary = sweep::summarise(dir);
    sweep::print_summary(summary, out);
    out << "\n";
    for (const auto& path : sweep::write_summary_files(summary, dir / "summary"))
      out << "wrote " << path.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "fourlegs sweep summary: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace fourlegs::launcher
