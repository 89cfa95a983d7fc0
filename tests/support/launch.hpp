#pragma once
// Helpers of the multi-process tests (tests/integration): start a program with its output in a
// file, wait for it with a deadline, read what it wrote, and find processes a test left behind.
// Header-only, for test executables that do not link the support library.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <linux/capability.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace fourlegs::testing {

#ifdef FOURLEGS_BIN_DIR
// The folder this build starts the match's processes from (PROCESSES in
// cmake/FourlegsTargets.cmake).
inline const std::filesystem::path kBin = FOURLEGS_BIN_DIR;
#endif

struct Spawned {
  pid_t pid = -1;
  // Waits up to `timeout`; returns the wait status, or kills it and fails the test.
  int wait(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) return status;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    ADD_FAILURE() << "process " << pid << " did not finish within " << timeout.count() << " s";
    return -1;
  }
};

// Runs argv[0] with stdout and stderr in `output`. drop_network_admin: the child loses
// CAP_NET_ADMIN and CAP_SYS_ADMIN from its bounding set, so even as root the program it runs
// has neither (what an unprivileged user would see). stdin_fd: if given, the child's stdin is a
// pipe whose write end is put there (a console to type into); otherwise it inherits ours.
inline Spawned spawn(const std::vector<std::string>& argv, const std::filesystem::path& output,
                     bool drop_network_admin = false, int* stdin_fd = nullptr) {
  int in[2] = {-1, -1};
  if (stdin_fd && pipe(in) != 0) {
    ADD_FAILURE() << "pipe failed";
    return {};
  }
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& arg : copy) args.push_back(arg.data());
  args.push_back(nullptr);
  Spawned spawned;
  spawned.pid = fork();
  if (spawned.pid == 0) {
    if (stdin_fd) {
      dup2(in[0], STDIN_FILENO);
      close(in[0]);
      close(in[1]);
    }
    const int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    if (drop_network_admin &&
        (prctl(PR_CAPBSET_DROP, CAP_NET_ADMIN, 0, 0, 0) != 0 || prctl(PR_CAPBSET_DROP, CAP_SYS_ADMIN, 0, 0, 0) != 0)) {
      _exit(126);
    }
    execv(args[0], args.data());
    _exit(127);
  }
  if (stdin_fd) {
    close(in[0]);
    *stdin_fd = in[1];
  }
  return spawned;
}

// Writes `text` to dir/name (a config, a script) and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

inline int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The launcher's command line: `fourlegs match CONFIG --run-dir RUN_DIR EXTRA...`.
inline std::vector<std::string> match_command(const std::filesystem::path& bin_dir, const std::filesystem::path& config,
                                              const std::filesystem::path& run_dir,
                                              const std::vector<std::string>& extra = {}) {
  std::vector<std::string> command{(bin_dir / "fourlegs").string(), "match", config.string(), "--run-dir",
                                   run_dir.string()};
  command.insert(command.end(), extra.begin(), extra.end());
  return command;
}

// A match the launcher played to its end: its pid, its exit code (-1: it was killed at the
// deadline, and the test failed), what it printed, and the run folder's results.json (a
// discarded json value if it wrote none).
struct PlayedMatch {
  pid_t pid = -1;
  int exit_code = -1;
  std::string output;
  nlohmann::json results;
};

// Plays match_command(bin_dir, config, run_dir, extra) and waits up to `timeout` for it. What
// the launcher prints goes to RUN_DIR.txt beside the run folder (which the launcher creates).
inline PlayedMatch play_match(const std::filesystem::path& bin_dir, const std::filesystem::path& config,
                              const std::filesystem::path& run_dir, const std::vector<std::string>& extra,
                              std::chrono::seconds timeout) {
  const std::filesystem::path output = run_dir.string() + ".txt";
  Spawned launcher = spawn(match_command(bin_dir, config, run_dir, extra), output);
  PlayedMatch played;
  played.pid = launcher.pid;
  played.exit_code = exit_code(launcher.wait(timeout));
  played.output = read_text(output);
  played.results = read_json(run_dir / "results.json");
  return played;
}

// The processes whose command line mentions `marker` (a test's temp folder): none may outlive
// a test.
inline std::vector<pid_t> processes_mentioning(const std::string& marker) {
  std::vector<pid_t> found;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_text(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(marker) != std::string::npos) found.push_back(std::stoi(name));
  }
  return found;
}

}  // namespace fourlegs::testing
