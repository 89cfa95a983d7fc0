#include <fourlegs/comms/identity.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fourlegs::comms {

std::string robot_agent_name(unsigned team, unsigned player) {
  return std::string(kRobotAgentPrefix) + std::string(league::team_name(static_cast<league::Team>(team))) + "/" +
         std::to_string(player);
}

SenderClaim sender_claim(const TeamMessage& msg) { return {robot_agent_name(msg.team(), msg.player()), {}}; }
SenderClaim sender_claim(const ActuatorCommand& msg) { return {robot_agent_name(msg.team(), msg.player()), {}}; }
SenderClaim sender_claim(const SensorFrame&) { return {std::string(kWorldSimName), {}}; }
SenderClaim sender_claim(const WorldState&) { return {std::string(kWorldSimName), {}}; }
SenderClaim sender_claim(const GameState&) { return {std::string(kGameControllerName), {}}; }
SenderClaim sender_claim(const GameEvent&) { return {std::string(kGameControllerName), {}}; }
// The controller's instrument publishes the fault plan (runtime/shell.hpp).
SenderClaim sender_claim(const NetFaults&) { return {std::string(kGameControllerMonitorName), {}}; }
// The controller answers frames and places the ball; the launcher pauses the world for a stall.
SenderClaim sender_claim(const SimControl&) { return {std::string(kGameControllerName), kLauncherName}; }

std::optional<std::map<std::string, std::uint32_t>> parse_process_table(std::string_view text) {
  const auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) return std::nullopt;
  std::map<std::string, std::uint32_t> pids;
  for (const auto& [name, pid] : json.items()) {
    if (!pid.is_number_unsigned()) return std::nullopt;
    pids[name] = pid.get<std::uint32_t>();
  }
  return pids;
}

std::optional<std::string> write_process_table(const std::filesystem::path& path,
                                               const std::map<std::string, std::uint32_t>& pids) {
  const nlohmann::json json(pids);
  const std::filesystem::path temp = path.string() + ".tmp";
  {
    std::ofstream out(temp, std::ios::trunc);
    out << json.dump(2) << '\n';
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      return "cannot write " + temp.string() + ": " + std::strerror(errno);
    }
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::filesystem::remove(temp, error);
    return "cannot rename " + temp.string() + " to " + path.string() + ": " + error.message();
  }
  return std::nullopt;
}

std::optional<std::uint32_t> ProcessTable::pid_of(const std::string& name) {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (!read_once_ || now - last_read_ >= kRereadPeriod) {
    last_read_ = now;
    read_once_ = true;
    reread();
  }
  if (auto it = pids_.find(name); it != pids_.end()) return it->second;
  return std::nullopt;
}

void ProcessTable::reread() {
  std::ifstream in(path_);
  if (!in) return;  // not written yet: keep what was read
  std::stringstream text;
  text << in.rdbuf();
  if (auto pids = parse_process_table(text.str())) pids_ = std::move(*pids);
}

}  // namespace fourlegs::comms
