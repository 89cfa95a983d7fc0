#include <fourlegs/game_controller/net_plan.hpp>

#include <algorithm>
#include <chrono>
#include <string>

namespace fourlegs::game_controller {

namespace {

// 2025-01-01T00:00:00Z in seconds since the Unix epoch.
constexpr std::int64_t kRevisionEpochS = 1735689600;

std::vector<std::pair<std::uint8_t, std::uint8_t>> endpoints_of(const std::optional<script::RobotSet>& set) {
  if (!set) return {{ANY_TEAM, ANY_PLAYER}};
  std::vector<std::pair<std::uint8_t, std::uint8_t>> out;
  for (const auto& group : set->groups) {
    const auto team = static_cast<std::uint8_t>(group.team);
    if (group.players.empty()) {
      out.emplace_back(team, ANY_PLAYER);
      continue;
    }
    for (int player : group.players) out.emplace_back(team, static_cast<std::uint8_t>(player));
  }
  if (set->controller) out.emplace_back(CONTROLLER_TEAM, ANY_PLAYER);
  return out;
}

std::uint32_t milliseconds_of(const script::Duration& duration) {
  return static_cast<std::uint32_t>(std::clamp<std::int64_t>(duration.ms, 0, 4'000'000'000));
}

std::size_t links_needed(const script::LinkSelector& links) {
  return endpoints_of(links.from).size() * endpoints_of(links.to).size();
}

}  // namespace

std::uint32_t first_revision_from_clock() {
  const auto now_s =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  return static_cast<std::uint32_t>(std::max<std::int64_t>(1, now_s - kRevisionEpochS));
}

NetPlan::NetPlan(std::uint32_t first_revision, std::uint32_t seed) : revision_(first_revision), seed_(seed) {}

void NetPlan::set(Kind kind, Endpoint from, Endpoint to, const LinkFault& fault) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (kinds_[i] == kind && links_[i].from_team() == from.team && links_[i].from_player() == from.player &&
        links_[i].to_team() == to.team && links_[i].to_player() == to.player) {
      links_[i] = fault;
      return;
    }
  }
  links_.push_back(fault);
  kinds_.push_back(kind);
}

std::optional<std::string> NetPlan::check_room(std::size_t more_links) const {
  // Counted as if every link were new: a replacement needs no room, but the bound stays simple.
  if (links_.size() + more_links <= kMaxLinks) return std::nullopt;
  return "the faults in force would need " + std::to_string(links_.size() + more_links) + " links, more than the " +
         std::to_string(kMaxLinks) + " net/faults carries; name whole teams instead of players, or 'net heal' first";
}

void NetPlan::set_selected(Kind kind, const script::LinkSelector& links, const LinkFault& fault) {
  for (const auto& [from_team, from_player] : endpoints_of(links.from)) {
    for (const auto& [to_team, to_player] : endpoints_of(links.to)) {
      LinkFault link = fault;
      link.from_team(from_team);
      link.from_player(from_player);
      link.to_team(to_team);
      link.to_player(to_player);
      set(kind, {from_team, from_player}, {to_team, to_player}, link);
    }
  }
  ++revision_;
}

std::optional<std::string> NetPlan::apply(const script::NetLoss& command) {
  if (auto error = check_room(links_needed(command.links))) return error;
  LinkFault fault;
  fault.loss(static_cast<float>(command.probability));
  set_selected(Kind::Loss, command.links, fault);
  return std::nullopt;
}

std::optional<std::string> NetPlan::apply(const script::NetDuplicate& command) {
  if (auto error = check_room(links_needed(command.links))) return error;
  LinkFault fault;
  fault.duplicate(static_cast<float>(command.probability));
  set_selected(Kind::Duplicate, command.links, fault);
  return std::nullopt;
}

std::optional<std::string> NetPlan::apply(const script::NetDelay& command) {
  if (auto error = check_room(links_needed(command.links))) return error;
  LinkFault fault;
  fault.delay_ms(milliseconds_of(command.delay));
  fault.jitter_ms(milliseconds_of(command.jitter));
  set_selected(Kind::Delay, command.links, fault);
  return std::nullopt;
}

std::optional<std::string> NetPlan::apply(const script::NetPartition& command) {
  const script::LinkSelector a_to_b{command.a, command.b};
  const script::LinkSelector b_to_a{command.b, command.a};
  if (auto error = check_room(links_needed(a_to_b) + links_needed(b_to_a))) return error;
  LinkFault fault;
  fault.partitioned(true);
  set_selected(Kind::Partition, a_to_b, fault);
  set_selected(Kind::Partition, b_to_a, fault);
  --revision_;  // one command, one revision
  return std::nullopt;
}

std::optional<std::string> NetPlan::apply(const script::NetHeal&) {
  links_.clear();
  kinds_.clear();
  ++revision_;
  return std::nullopt;
}

NetFaults NetPlan::message() const {
  NetFaults faults;
  faults.revision(revision_);
  faults.seed(seed_);
  faults.links(links_);
  return faults;
}

}  // namespace fourlegs::game_controller
