#pragma once
// Who may write what (docs/security.md, "Identity checks"). Every participant is named after its
// process ("robot_agent/blue/2", "world_sim", ...), and every sample claims a writer: a team
// message or a command the robot of its key, gc/state the game controller, the sensors the
// simulator. A reader of a match takes a sample only from the participant of that name that
// first announced it (or, in a match the launcher runs, the process the launcher started under
// that name), so a second participant calling itself blue 2 is refused, whatever it sends.

#include <fourlegs/idl/actuator_command.h>
#include <fourlegs/idl/game_event.h>
#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/net_faults.h>
#include <fourlegs/idl/sensors.h>
#include <fourlegs/idl/sim_control.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/idl/world_state.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace fourlegs::comms {

// Participant names, which are also the identities in logs.
inline constexpr std::string_view kWorldSimName = "world_sim";
inline constexpr std::string_view kGameControllerName = "game_controller";
// The controller's second participant, its instrument (runtime/shell.hpp says what it does).
inline constexpr std::string_view kGameControllerMonitorName = "game_controller/monitor";
inline constexpr std::string_view kLauncherName = "fourlegs";
inline constexpr std::string_view kRobotAgentPrefix = "robot_agent/";
// The identity of tools that only read a secure match (the Cyclone interop reader, a monitor on
// another host): it has a certificate and read grants, but no process of the match uses it.
inline constexpr std::string_view kToolReaderName = "tool/reader";
// "robot_agent/blue/2"; team 0 blue, 1 red.
std::string robot_agent_name(unsigned team, unsigned player);

// The participants a sample may come from: `writer`, or `also` when it is not empty.
struct SenderClaim {
  std::string writer;
  std::string_view also;
  bool allows(std::string_view name) const { return name == writer || (!also.empty() && name == also); }
};

// Call on a valid sample only (its team and player are in range).
SenderClaim sender_claim(const TeamMessage& msg);
SenderClaim sender_claim(const ActuatorCommand& msg);
SenderClaim sender_claim(const SensorFrame& msg);
SenderClaim sender_claim(const WorldState& msg);
SenderClaim sender_claim(const GameState& msg);
SenderClaim sender_claim(const GameEvent& msg);
SenderClaim sender_claim(const NetFaults& msg);
SenderClaim sender_claim(const SimControl& msg);

// The launcher's processes.json: each process of the match it started, by name, with its pid
// (written again on every restart). A participant's GUID prefix carries the low 16 bits of its
// process id (Fast DDS's GuidUtils), which is how a reader tells the launcher's process from
// another participant of the same name. Reads the file again at most every kRereadPeriod, so
// a restart is known at once and a flood of forged samples costs at most 100 reads a second.
class ProcessTable {
 public:
  static constexpr std::chrono::milliseconds kRereadPeriod{10};
  explicit ProcessTable(std::filesystem::path path) : path_(std::move(path)) {}
  // The pid the launcher gave `name`, if the table names it.
  std::optional<std::uint32_t> pid_of(const std::string& name);
  const std::filesystem::path& path() const { return path_; }

 private:
  void reread();
  std::filesystem::path path_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_read_{};
  bool read_once_ = false;
  std::map<std::string, std::uint32_t> pids_;
};

// Parses processes.json's text: {"name": pid, ...}. Nullopt when it is not that.
std::optional<std::map<std::string, std::uint32_t>> parse_process_table(std::string_view text);
// Writes the table atomically (temp file and rename); the error, naming the file, on a failure.
std::optional<std::string> write_process_table(const std::filesystem::path& path,
                                               const std::map<std::string, std::uint32_t>& pids);

}  // namespace fourlegs::comms
