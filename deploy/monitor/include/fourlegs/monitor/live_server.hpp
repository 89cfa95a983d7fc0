#pragma once
// The live monitor's web server (docs/monitor.md): serves the page (plain HTML and JavaScript
// from this repository, nothing from the internet) on 127.0.0.1 only, streams frames to every
// open page as Server-Sent Events, and takes console lines (and, in a replay, play, pause, speed
// and seek) as POSTs. A slow or dead browser never slows the match: each page has a mailbox
// holding only the newest frame, a frame it had no time to take is dropped and counted, and a
// page that stops reading is closed by the socket's write timeout.

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace fourlegs::monitor {

struct LiveServerOptions {
  int port = 0;  // 0: any free port (port() says which)
  // A console line from the page; returns the error to show there, or nullopt when it was sent
  // to the controller (whose answer comes back in the frames' "console").
  std::function<std::optional<std::string>(const std::string& line)> on_console;
  // Replay only: {"action": "play"|"pause"|"speed"|"seek", "value": ...}; returns the error or
  // nullopt. Without it the page hides the replay controls.
  std::function<std::optional<std::string>(const nlohmann::json& control)> on_control;
};

struct LiveServerStats {
  uint64_t pages_served = 0;
  uint64_t streams_opened = 0;
  uint64_t streams_open = 0;
  uint64_t frames_published = 0;
  uint64_t frames_sent = 0;
  uint64_t frames_dropped = 0;  // a page had not taken the previous one yet
  uint64_t refused = 0;         // requests from anything but loopback
  uint64_t console_lines = 0;
  uint64_t console_refused = 0;  // malformed, or refused by on_console
};

class LiveServer {
 public:
  // The longest console line the page may send (the controller's console takes the same).
  static constexpr size_t kMaxConsoleLine = 256;

  // Binds 127.0.0.1:port and starts serving; throws std::runtime_error naming the port when it
  // cannot (in use, or not allowed).
  explicit LiveServer(LiveServerOptions options);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  int port() const;
  std::string url() const;
  // Hands a frame (LiveState::frame) to every open page; never waits for one.
  void publish(const nlohmann::json& frame);
  LiveServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fourlegs::monitor
