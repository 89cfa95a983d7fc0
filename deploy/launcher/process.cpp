#include "process.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace fourlegs::launcher {

std::string ExitInfo::describe() const {
  if (signal != 0) return "was killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  if (code == kExecFailedCode) return "failed to start (exit code 127: the program could not be executed)";
  return "exited with code " + std::to_string(code);
}

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv, std::string log_path)
    : name_(std::move(name)), argv_(std::move(argv)), log_path_(std::move(log_path)) {}

ChildProcess::~ChildProcess() {
  if (running()) stop(std::chrono::milliseconds(2000));
  close_stdin();
}

void ChildProcess::close_stdin() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

void ChildProcess::kill_now() {
  if (!running()) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  exit_ = ExitInfo{0, SIGKILL};
}

void ChildProcess::start(bool append_log) {
  const int log_fd =
      ::open(log_path_.c_str(), O_WRONLY | O_CREAT | (append_log ? O_APPEND : O_TRUNC) | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot create " + log_path_ + ": " + std::strerror(errno));
  close_stdin();
  int stdin_pipe[2] = {-1, -1};
  if (stdin_pipe_ && ::pipe2(stdin_pipe, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw std::runtime_error("cannot make a stdin pipe for " + name_ + ": " + std::strerror(errno));
  }
  exit_.reset();
  std::vector<char*> args;
  for (auto& arg : argv_) args.push_back(arg.data());
  if (starts_ > 0) {
    for (auto& arg : restart_args_) args.push_back(arg.data());
  }
  args.push_back(nullptr);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    ::close(log_fd);
    if (stdin_pipe[0] >= 0) ::close(stdin_pipe[0]);
    if (stdin_pipe[1] >= 0) ::close(stdin_pipe[1]);
    throw std::runtime_error("cannot fork for " + name_ + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {
    // Child: stdin from /dev/null (or the launcher's pipe), output to the log, and die with the
    // launcher.
    const int in_fd = stdin_pipe[0] >= 0 ? stdin_pipe[0] : ::open("/dev/null", O_RDONLY);
    if (in_fd >= 0) dup2(in_fd, STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(kExecFailedCode);
    if (netns_fd_ >= 0 && setns(netns_fd_, CLONE_NEWNET) != 0) {
      // No allocation between fork and exec: the launcher has threads.
      static const char kMessage[] = "cannot enter this process's network namespace (match.hosts: netns)\n";
      (void)!write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
      _exit(kExecFailedCode);
    }
    execv(args[0], args.data());
    const std::string message = "cannot execute " + argv_[0] + ": " + std::strerror(errno) + "\n";
    (void)!write(STDERR_FILENO, message.data(), message.size());
    _exit(kExecFailedCode);
  }
  ++starts_;
  ::close(log_fd);
  if (stdin_pipe[0] >= 0) {
    ::close(stdin_pipe[0]);
    stdin_fd_ = stdin_pipe[1];
  }
}

bool ChildProcess::poll() {
  if (pid_ <= 0) return false;
  if (exit_) return true;
  int status = 0;
  const pid_t result = waitpid(pid_, &status, WNOHANG);
  if (result != pid_) return false;
  ExitInfo info;
  if (WIFEXITED(status)) info.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) info.signal = WTERMSIG(status);
  exit_ = info;
  return true;
}

void ChildProcess::signal(int sig) const {
  if (running()) ::kill(pid_, sig);
}

bool ChildProcess::stop(std::chrono::milliseconds grace) {
  if (!running()) return true;
  signal(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < deadline) {
    if (poll()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  signal(SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  exit_ = ExitInfo{0, SIGKILL};
  return false;
}

}  // namespace fourlegs::launcher
