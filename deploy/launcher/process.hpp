#pragma once
// Child processes of a match: started with their output filed in the run folder, watched,
// and stopped (SIGTERM, then SIGKILL after a grace period) so nothing is left behind.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::launcher {

struct ExitInfo {
  int code = 0;    // exit code, when it exited
  int signal = 0;  // the signal that ended it, or 0
  std::string describe() const;
  bool clean() const { return signal == 0 && code == 0; }
};

// Exit code of a child whose exec failed: the program could not be started at all.
inline constexpr int kExecFailedCode = 127;

class ChildProcess {
 public:
  ChildProcess(std::string name, std::vector<std::string> argv, std::string log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Forks and execs; throws std::runtime_error if fork fails. Starting a process that has
  // ended starts it again with the same arguments; append_log keeps the log of the earlier run.
  void start(bool append_log = false);
  // kill -9 and reap at once (a scripted kill, not a crash: exit_info() says signal 9).
  void kill_now();
  // Arguments added on every start after the first (a restart), e.g. the controller's --resume.
  void set_restart_args(std::vector<std::string> args) { restart_args_ = std::move(args); }
  // Before start(): give the child a pipe as stdin instead of /dev/null.
  void set_stdin_pipe(bool pipe) { stdin_pipe_ = pipe; }
  // Before start(): run the child (and every restart) in the network namespace this fd opens
  // (match.hosts: netns). The fd stays the caller's; -1, the default, keeps the launcher's.
  void set_netns(int netns_fd) { netns_fd_ = netns_fd; }
  // The write end of the child's stdin pipe, -1 without one; close_stdin() sends end of input.
  int stdin_fd() const { return stdin_fd_; }
  void close_stdin();
  // Non-blocking: has it exited? Reaps it if so.
  bool poll();
  void signal(int sig) const;
  // SIGTERM, wait up to `grace`, then SIGKILL. Returns true when it stopped within grace.
  bool stop(std::chrono::milliseconds grace);

  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_path_; }
  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !exit_; }
  const std::optional<ExitInfo>& exit_info() const { return exit_; }

 private:
  std::string name_;
  std::vector<std::string> argv_;
  std::vector<std::string> restart_args_;
  int starts_ = 0;
  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<ExitInfo> exit_;
  bool stdin_pipe_ = false;
  int stdin_fd_ = -1;
  int netns_fd_ = -1;
};

}  // namespace fourlegs::launcher
