#include <fourlegs/monitor/live_server.hpp>

#include <fourlegs/monitor/live_state.hpp>
#include <fourlegs/monitor/web_assets.hpp>

#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <list>
#include <thread>

#include <sys/socket.h>
#include <mutex>

namespace fourlegs::monitor {

namespace {

using namespace std::chrono_literals;

// A page that has had nothing for this long gets a comment line, so a dead one is noticed by the
// write failing.
constexpr auto kKeepAlive = 1s;
// A page that takes no bytes for this long is closed: its worker thread is freed.
constexpr time_t kWriteTimeoutS = 3;
constexpr auto kStartTimeout = 5s;
constexpr int kSendBufferBytes = 32 * 1024;

bool is_loopback(const std::string& address) {
  return address == "127.0.0.1" || address == "::1" || address.rfind("::ffff:127.", 0) == 0;
}

// The error to show for a line the page sent, or nullopt when it may go on.
std::optional<std::string> malformed_console_line(const std::string& line) {
  if (line.empty()) return "the line is empty: type a command (docs/scripts.md)";
  if (line.size() > LiveServer::kMaxConsoleLine) {
    return "the line is " + std::to_string(line.size()) + " bytes long; a console line is at most " +
           std::to_string(LiveServer::kMaxConsoleLine);
  }
  for (const unsigned char c : line) {
    if (c == '\n' || c == '\r') return "one command per line: the line holds a line break";
    if (c < 0x20 && c != '\t') return "the line holds a control character (code " + std::to_string(c) + ")";
  }
  return std::nullopt;
}

nlohmann::json error_json(const std::string& error) { return {{"ok", false}, {"error", error}}; }

}  // namespace

struct LiveServer::Impl {
  struct Client {
    std::optional<std::string> pending;  // the newest frame not yet sent
    bool field_sent = false;
  };

  LiveServerOptions options;
  httplib::Server server;
  std::thread thread;
  int port = 0;

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::list<std::shared_ptr<Client>> clients;
  bool stopping = false;
  LiveServerStats stats;

  void count(uint64_t LiveServerStats::*counter) {
    std::lock_guard lock(mutex);
    ++(stats.*counter);
  }

  std::shared_ptr<Client> open_stream() {
    auto client = std::make_shared<Client>();
    std::lock_guard lock(mutex);
    clients.push_back(client);
    ++stats.streams_opened;
    ++stats.streams_open;
    return client;
  }

  void close_stream(const std::shared_ptr<Client>& client) {
    std::lock_guard lock(mutex);
    clients.remove(client);
    --stats.streams_open;
  }

  // One event of the stream: the field first, then each frame as it comes, or a keep-alive.
  bool stream_next(Client& client, httplib::DataSink& sink) {
    std::string text;
    {
      std::unique_lock lock(mutex);
      if (!client.field_sent) {
        client.field_sent = true;
        nlohmann::json hello = {{"field", LiveState::field()}, {"replay", static_cast<bool>(options.on_control)}};
        text = "event: field\ndata: " + hello.dump() + "\n\n";
      } else {
        changed.wait_for(lock, kKeepAlive, [&] { return stopping || client.pending; });
        if (stopping) return false;
        if (client.pending) {
          text = "data: " + *client.pending + "\n\n";
          client.pending.reset();
          ++stats.frames_sent;
        } else {
          text = ": keep-alive\n\n";
        }
      }
    }
    return sink.write(text.data(), text.size());
  }

  void routes() {
    // httplib's default also sets SO_REUSEPORT, with which a second program could listen on the
    // same port and take half the connections: SO_REUSEADDR alone (a restart may rebind at once).
    // A small send buffer (inherited by every accepted socket): only the newest frame matters,
    // and loopback's megabytes of buffer would show a slow page frames from long ago.
    server.set_socket_options([](socket_t sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      ::setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &kSendBufferBytes, sizeof kSendBufferBytes);
    });
    server.set_write_timeout(kWriteTimeoutS, 0);
    // Bound to 127.0.0.1, no other host can connect; a request that still comes from elsewhere
    // (a proxy on this host, say) is refused.
    server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
      if (is_loopback(request.remote_addr)) return httplib::Server::HandlerResponse::Unhandled;
      count(&LiveServerStats::refused);
      response.status = 403;
      response.set_content("the fourlegs monitor answers 127.0.0.1 only\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    });
    for (const auto& asset : web_assets()) {
      const std::string path = asset.path == "index.html" ? "/" : "/" + std::string(asset.path);
      server.Get(path, [this, asset](const httplib::Request&, httplib::Response& response) {
        count(&LiveServerStats::pages_served);
        response.set_header("Cache-Control", "no-store");
        response.set_content(std::string(asset.content), std::string(asset.content_type));
      });
    }
    server.Get("/events", [this](const httplib::Request&, httplib::Response& response) {
      auto client = open_stream();
      response.set_header("Cache-Control", "no-store");
      response.set_chunked_content_provider(
          "text/event-stream", [this, client](size_t, httplib::DataSink& sink) { return stream_next(*client, sink); },
          [this, client](bool) { close_stream(client); });
    });
    server.Post("/console", [this](const httplib::Request& request, httplib::Response& response) {
      count(&LiveServerStats::console_lines);
      std::string line = request.body;
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      auto error = malformed_console_line(line);
      if (!error && options.on_console) error = options.on_console(line);
      if (!options.on_console && !error) error = "this monitor has no console (a replay)";
      if (error) {
        count(&LiveServerStats::console_refused);
        response.status = 400;
        response.set_content(error_json(*error).dump(), "application/json");
        return;
      }
      response.set_content(nlohmann::json{{"ok", true}}.dump(), "application/json");
    });
    server.Post("/control", [this](const httplib::Request& request, httplib::Response& response) {
      const auto control = nlohmann::json::parse(request.body, nullptr, false);
      std::optional<std::string> error;
      if (!options.on_control) {
        error = "this is a live match: play, pause, speed and seek are for a replay";
      } else if (!control.is_object() || !control.contains("action") || !control["action"].is_string()) {
        error = "a control is a JSON object with an \"action\" (play, pause, speed, seek)";
      } else {
        error = options.on_control(control);
      }
      if (error) {
        response.status = 400;
        response.set_content(error_json(*error).dump(), "application/json");
        return;
      }
      response.set_content(nlohmann::json{{"ok", true}}.dump(), "application/json");
    });
  }
};

LiveServer::LiveServer(LiveServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->routes();
  const int wanted = impl_->options.port;
  if (wanted == 0) {
    impl_->port = impl_->server.bind_to_any_port("127.0.0.1");
  } else if (impl_->server.bind_to_port("127.0.0.1", wanted)) {
    impl_->port = wanted;
  } else {
    impl_->port = -1;
  }
  if (impl_->port <= 0) {
    throw std::runtime_error("the monitor cannot listen on 127.0.0.1:" + std::to_string(wanted) +
                             " (in use by another program?); give another port, or 0 for any free one");
  }
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
  // Until it serves: a stop() before the thread listens would be lost, and its join would hang.
  const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
  while (!impl_->server.is_running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
  }
}

LiveServer::~LiveServer() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int LiveServer::port() const { return impl_->port; }

std::string LiveServer::url() const { return "http://127.0.0.1:" + std::to_string(impl_->port) + "/"; }

void LiveServer::publish(const nlohmann::json& frame) {
  const std::string text = frame.dump();
  {
    std::lock_guard lock(impl_->mutex);
    ++impl_->stats.frames_published;
    for (auto& client : impl_->clients) {
      if (client->pending) ++impl_->stats.frames_dropped;
      client->pending = text;
    }
  }
  impl_->changed.notify_all();
}

LiveServerStats LiveServer::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace fourlegs::monitor
