#pragma once
// A program run on a pseudo-terminal, as from a user's shell: for what a program shows only on a
// terminal (the launcher's and the sweep's progress lines).

#include "support/launch.hpp"

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace fourlegs::testing {

// Runs `argv` on a pseudo-terminal, as a user's shell would, and returns its exit code (-1 when it
// had to be killed at the deadline) and everything it wrote there.
inline std::pair<int, std::string> run_on_terminal(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    std::vector<char*> args;
    for (const auto& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  std::string output;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  char buffer[4096];
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd fd{master, POLLIN, 0};
    if (::poll(&fd, 1, 100) <= 0) continue;
    const ssize_t got = ::read(master, buffer, sizeof buffer);
    if (got <= 0) break;  // EIO: the child and its terminal are gone
    output.append(buffer, static_cast<size_t>(got));
  }
  // Its terminal closed as it exited: wait for the exit itself, up to the same deadline.
  int status = 0;
  pid_t done = 0;
  while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (done == 0) {
    ::kill(pid, SIGINT);
    ::waitpid(pid, &status, 0);
    ::close(master);
    return {-1, output};
  }
  ::close(master);
  return {exit_code(status), output};
}

}  // namespace fourlegs::testing
