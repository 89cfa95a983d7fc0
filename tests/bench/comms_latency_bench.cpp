// comms_latency_bench: how long a team message takes from one robot process to another on
// loopback, beside Cyclone DDS's own ddsperf with the same payload (docs/performance.md, issue 19:
// "p50 at most 1.5 times Cyclone's").
//
//   build/bin/comms_latency_bench [--round-trips N] [--no-cyclone]
//
// Ours: this program starts a copy of itself as a second process. The first, "robot_agent/blue/1",
// sends a real TeamMessage (team/message, its QoS and partition, best effort) and waits for the
// answer; the second, "robot_agent/blue/2", answers each one from its reader's callback with its
// own message carrying the same frame number. Both participants are made as in a match with the
// fault layer on and no fault (match.fault_injection), and once more with the plain UDP transport
// (fault layer off). A latency is half a round trip, as ddsperf counts it.
//
// Cyclone: `ddsperf -u pong` and `ddsperf -u ping size S` (best effort, keep-last 1, listener on
// both sides, the next ping sent when the pong arrives), S the serialised size of our message, on
// a domain of its own, bound to 127.0.0.1 with no multicast (CYCLONEDDS_URI). ddsperf prints a
// p50 and a p99 per second; the figures are the medians of those over the run, the first second
// left out.

#include "support/accuracy_harness.hpp"

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/participant.hpp>
#include <fourlegs/comms/topics.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using fourlegs::testing::percentile;
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fourlegs::TeamMessage;
namespace comms = fourlegs::comms;

constexpr const char* kPingName = "robot_agent/blue/1";
constexpr const char* kPongName = "robot_agent/blue/2";
constexpr int kWarmUpRoundTrips = 200;
constexpr auto kAnswerTimeout = 200ms;  // a lost best-effort sample: send the next
constexpr auto kPongLifetime = 300s;    // the answering process ends by itself after this
constexpr int kCycloneSeconds = 6;

std::atomic<bool> stop_requested{false};
void on_signal(int /*signal*/) { stop_requested = true; }

struct Latency {
  double p50_us = 0;
  double p99_us = 0;
  size_t samples = 0;
  size_t lost = 0;
};

TeamMessage message_of(std::uint8_t player, std::uint32_t frame) {
  TeamMessage message;
  message.team(0);
  message.player(player);
  message.header().frame(frame);
  message.header().sender().kind(fourlegs::PROCESS_ROBOT_AGENT);
  message.header().sender().team(0);
  message.header().sender().player(player);
  message.self().pose().x_cm(-120);
  message.self().pose().y_cm(40);
  message.self().pose().heading_deg(15);
  message.self().position_variance(90);
  message.self().heading_variance(40);
  message.time_to_reach_ball_ms(2400);
  message.role(1);
  message.game_state(3);
  message.ball().valid(true);
  message.ball().x_cm(30);
  message.ball().y_cm(-20);
  message.ball().variance(25);
  message.activity("attacker: grab dribble");  // a typical activity, as a match's messages carry
  return message;
}

// The serialised size of a message, with its 4-byte encapsulation header, as it goes on the wire.
uint32_t serialised_size(const TeamMessage& message) {
  comms::TopicTraits<TeamMessage>::PubSubType type;
  return type.getSerializedSizeProvider(const_cast<TeamMessage*>(&message))();
}

comms::ParticipantOptions options_of(const char* name, int domain, bool fault_layer) {
  return {.domain_id = domain, .name = name, .fault_injection = fault_layer};
}

// The answering process: every message of blue 1 is answered with blue 2's, same frame.
int run_pong(int domain, bool fault_layer) {
  ::signal(SIGTERM, on_signal);
  ::signal(SIGINT, on_signal);
  comms::Participant participant(options_of(kPongName, domain, fault_layer));
  comms::Writer<TeamMessage> out(participant, {.clock = comms::ClockMode::Realtime, .team = 0});
  TeamMessage answer = message_of(2, 0);
  comms::Reader<TeamMessage> in(participant, {.clock = comms::ClockMode::Realtime, .team = 0},
                                [&](const TeamMessage& message) {
                                  if (message.player() != 1) return;
                                  answer.header().frame(message.header().frame());
                                  out.write(answer);
                                });
  const auto deadline = std::chrono::steady_clock::now() + kPongLifetime;
  while (!stop_requested && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(50ms);
  return 0;
}

// A child process; stopped (SIGTERM, then SIGKILL) and reaped when this goes.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv, const char* stdout_path = nullptr) {
    std::fflush(stdout);  // or the child's stdout would write this process's buffer again
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      if (stdout_path) {
        if (std::freopen(stdout_path, "w", stdout) == nullptr) _exit(126);
      } else {
        if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
      }
      std::vector<char*> raw;
      raw.reserve(argv.size() + 1);
      for (const auto& arg : argv) raw.push_back(const_cast<char*>(arg.c_str()));
      raw.push_back(nullptr);
      ::execvp(raw[0], raw.data());
      _exit(127);
    }
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool started() const { return pid_ > 0; }
  // Waits up to `timeout` for it to end by itself; then stops it. Its exit status, or -1.
  int finish(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0 && std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(20ms);
    }
    stop();
    return -1;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(20ms);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

// The ping side's state: the frame in flight, when it was sent, the half round trips so far.
// The reader's callback (a DDS thread) takes the answer and sends the next ping at once, as
// ddsperf does; the main thread only starts the run and sends again after a lost sample.
class Pinger {
 public:
  Pinger(comms::Writer<TeamMessage>& out, int warm_up, int round_trips)
      : out_(out), warm_up_(warm_up), round_trips_(round_trips), ping_(message_of(1, 0)) {
    half_round_trips_us_.reserve(static_cast<size_t>(round_trips));
  }
  void on_message(const TeamMessage& message) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    if (message.player() != 2 || message.header().frame() != frame_ || frame_ == 0) return;
    if (static_cast<int>(frame_) > warm_up_) {
      const std::chrono::duration<double, std::micro> round_trip = now - sent_;
      half_round_trips_us_.push_back(round_trip.count() / 2);
    }
    send_next_locked();
  }
  // Sends the first ping, and the next one whenever an answer is overdue (a lost sample).
  // False when the run did not end in time.
  bool run(std::chrono::seconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    {
      std::lock_guard lock(mutex_);
      send_next_locked();
    }
    while (!stop_requested && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(5ms);
      std::lock_guard lock(mutex_);
      if (done_locked()) return true;
      if (std::chrono::steady_clock::now() - sent_ > kAnswerTimeout) {
        if (static_cast<int>(frame_) > warm_up_) ++lost_;
        send_next_locked();
      }
    }
    return false;
  }
  Latency latency() const {
    std::lock_guard lock(mutex_);
    return {.p50_us = percentile(half_round_trips_us_, 0.5),
            .p99_us = percentile(half_round_trips_us_, 0.99),
            .samples = half_round_trips_us_.size(),
            .lost = lost_};
  }

 private:
  bool done_locked() const { return half_round_trips_us_.size() + lost_ >= static_cast<size_t>(round_trips_); }
  void send_next_locked() {
    if (done_locked()) {
      frame_ = 0;
      return;
    }
    ping_.header().frame(++frame_);
    sent_ = std::chrono::steady_clock::now();
    out_.write(ping_);
  }

  comms::Writer<TeamMessage>& out_;
  const int warm_up_;
  const int round_trips_;
  TeamMessage ping_;
  mutable std::mutex mutex_;
  std::uint32_t frame_ = 0;
  std::chrono::steady_clock::time_point sent_;
  std::vector<double> half_round_trips_us_;
  size_t lost_ = 0;
};

// One measurement of ours: this process pings, a second one answers.
std::optional<Latency> measure_ours(int round_trips, bool fault_layer, uint32_t seed) {
  const int domain = comms::pick_free_domain(seed);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  Child pong({self, "--pong", std::to_string(domain), fault_layer ? "on" : "off"});
  if (!pong.started()) return std::nullopt;
  comms::Participant participant(options_of(kPingName, domain, fault_layer));
  comms::Writer<TeamMessage> out(participant, {.clock = comms::ClockMode::Realtime, .team = 0});
  Pinger pinger(out, kWarmUpRoundTrips, round_trips);
  comms::Reader<TeamMessage> in(participant, {.clock = comms::ClockMode::Realtime, .team = 0},
                                [&](const TeamMessage& message) { pinger.on_message(message); });
  // Each side's reader also hears its own writer, as a robot hears its own messages in a match.
  const auto matched_by = std::chrono::steady_clock::now() + 20s;
  while (out.matched_readers() < 2 || in.matched_writers() < 2) {
    if (stop_requested || std::chrono::steady_clock::now() > matched_by) {
      std::fprintf(stderr, "comms_latency_bench: the answering process was not discovered within 20 s\n");
      return std::nullopt;
    }
    std::this_thread::sleep_for(10ms);
  }
  if (!pinger.run(120s)) {
    std::fprintf(stderr, "comms_latency_bench: the round trips did not end within 120 s\n");
    return std::nullopt;
  }
  return pinger.latency();
}

// The first number after `key` in `line` ("50% 12.488us" -> 12.488), or nullopt.
std::optional<double> number_after(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  if (at == std::string::npos) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(line.c_str() + at + key.size(), &end);
  if (end == line.c_str() + at + key.size()) return std::nullopt;
  return value;
}

std::optional<Latency> measure_cyclone(uint32_t payload_bytes, uint32_t seed) {
  if (std::system("command -v ddsperf > /dev/null 2>&1") != 0) {
    std::fprintf(stderr,
                 "comms_latency_bench: ddsperf is missing (Debian's cyclonedds-tools; deploy/setup.sh "
                 "installs it)\n");
    return std::nullopt;
  }
  const int domain = comms::pick_free_domain(seed);
  // Loopback only, no multicast, unicast discovery to 127.0.0.1, as every participant of ours.
  ::setenv("CYCLONEDDS_URI",
           "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
           "<AllowMulticast>false</AllowMulticast></General>"
           "<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
           "</Discovery>",
           1);
  const fs::path output = fs::temp_directory_path() / ("comms_latency_bench_" + std::to_string(::getpid()) + ".txt");
  const std::string domain_text = std::to_string(domain);
  Child pong({"ddsperf", "-i", domain_text, "-u", "-D", std::to_string(kCycloneSeconds + 3), "pong"});
  std::this_thread::sleep_for(300ms);
  Child ping({"ddsperf", "-i", domain_text, "-u", "-D", std::to_string(kCycloneSeconds), "ping", "size",
              std::to_string(payload_bytes)},
             output.c_str());
  ping.finish(std::chrono::seconds(kCycloneSeconds + 10));
  pong.stop();
  ::unsetenv("CYCLONEDDS_URI");
  std::vector<double> p50, p99;
  {
    FILE* file = std::fopen(output.c_str(), "r");
    if (file) {
      char buffer[1024];
      while (std::fgets(buffer, sizeof buffer, file)) {
        const std::string line(buffer);
        const auto at = number_after(line, "] ");
        const auto median = number_after(line, " 50% ");
        const auto tail = number_after(line, " 99% ");
        if (at && *at >= 1.5 && median && tail) {  // the first second is discovery and warm-up
          p50.push_back(*median);
          p99.push_back(*tail);
        }
      }
      std::fclose(file);
    }
  }
  std::error_code ignored;
  fs::remove(output, ignored);
  if (p50.empty()) {
    std::fprintf(stderr, "comms_latency_bench: ddsperf printed no latencies (did ping and pong match?)\n");
    return std::nullopt;
  }
  return Latency{.p50_us = percentile(p50, 0.5), .p99_us = percentile(p99, 0.5), .samples = p50.size()};
}

void print_row(const char* name, const Latency& latency, const char* unit_of_samples) {
  std::printf("%-44s p50 %8.1f us  p99 %8.1f us  (%zu %s", name, latency.p50_us, latency.p99_us, latency.samples,
              unit_of_samples);
  if (latency.lost > 0) std::printf(", %zu lost", latency.lost);
  std::printf(")\n");
}

int usage() {
  std::fprintf(stderr, "usage: comms_latency_bench [--round-trips N (100-1000000, default 5000)] [--no-cyclone]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--pong") == 0) {
    return run_pong(std::atoi(argv[2]), std::strcmp(argv[3], "on") == 0);
  }
  int round_trips = 5000;
  bool cyclone = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--no-cyclone") {
      cyclone = false;
    } else if (arg == "--round-trips" && i + 1 < argc) {
      char* end = nullptr;
      const long value = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || value < 100 || value > 1000000) return usage();
      round_trips = static_cast<int>(value);
    } else {
      return usage();
    }
  }
  ::signal(SIGINT, on_signal);
  ::signal(SIGTERM, on_signal);
  const TeamMessage sample = message_of(1, 1);
  const uint32_t payload = serialised_size(sample);
  std::printf("team/message, %u bytes serialised, %d round trips after %d to warm up, two processes on loopback\n",
              payload, round_trips, kWarmUpRoundTrips);
  const auto seed = static_cast<uint32_t>(::getpid());
  const auto with_layer = measure_ours(round_trips, true, seed);
  if (!with_layer) return 1;
  print_row("fourlegs (Fast DDS 2.9.1, fault layer, no fault)", *with_layer, "round trips");
  const auto plain = measure_ours(round_trips, false, seed + 1);
  if (!plain) return 1;
  print_row("fourlegs (Fast DDS 2.9.1, plain UDP)", *plain, "round trips");
  if (!cyclone || stop_requested) return 0;
  const auto theirs = measure_cyclone(payload, seed + 2);
  if (!theirs) return 1;
  print_row("Cyclone DDS 0.10 ddsperf ping/pong, best effort", *theirs, "seconds");
  const double ratio = theirs->p50_us > 0 ? with_layer->p50_us / theirs->p50_us : 0;
  std::printf("p50 ratio, fourlegs with the fault layer / Cyclone: %.2f (target at most 1.5)\n", ratio);
  std::printf("p99 ratio, fourlegs with the fault layer / Cyclone: %.2f\n",
              theirs->p99_us > 0 ? with_layer->p99_us / theirs->p99_us : 0);
  return 0;
}
