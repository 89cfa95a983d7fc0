// The script language's quantity table (script.hpp); the lexer, parser and printer are in
// script_lexer.cpp, script_parser.cpp and script_printer.cpp.

#include <fourlegs/game_controller/script.hpp>

#include <array>

namespace fourlegs::game_controller::script {

namespace {

// One row per QuantityKind, in its order: a kind without its row does not compile.
constexpr std::array<QuantityInfo, kQuantityKinds> kQuantities = [] {
  using enum QuantityKind;  // within the table only: the kinds' names are common words
  return std::array<QuantityInfo, kQuantityKinds>{{
      {Role, "role", QuantityArgs::Robot, ValueType::Role, "the role a robot announces in its team messages"},
      {Attackers, "attackers", QuantityArgs::Team, ValueType::Number,
       "how many robots of a team announce the attacker role"},
      {Supporters, "supporters", QuantityArgs::Team, ValueType::Number, "how many announce the supporter role"},
      {Strikers, "strikers", QuantityArgs::Team, ValueType::Number, "how many announce the striker role"},
      {Defenders, "defenders", QuantityArgs::Team, ValueType::Number, "how many announce the defender role"},
      {Goalies, "goalies", QuantityArgs::Team, ValueType::Number, "how many announce the goalie role"},
      {Score, "score", QuantityArgs::Team, ValueType::Number,
       "a team's goals (without a team: the score line blue-red)"},
      {Penalty, "penalty", QuantityArgs::Robot, ValueType::Penalty, "a robot's current penalty, or none"},
      {LostBall, "lost_ball", QuantityArgs::Robot, ValueType::Bool, "a robot's lost-ball flag"},
      {WirelessDown, "wireless_down", QuantityArgs::Robot, ValueType::Bool, "a robot has taken its wireless-down role"},
      {Alive, "alive", QuantityArgs::Robot, ValueType::Bool, "a robot is publishing team messages"},
      {Missing, "missing", QuantityArgs::Robot, ValueType::Robots, "the teammates a robot counts as missing"},
      {State, "state", QuantityArgs::OptionalRobot, ValueType::State,
       "the game state (of a robot: as it last heard it)"},
      {Half, "half", QuantityArgs::None, ValueType::Half, "the half being played"},
      {SecondsRemaining, "seconds_remaining", QuantityArgs::None, ValueType::Number, "seconds left in the half"},
      {Kickoff, "kickoff", QuantityArgs::None, ValueType::Team, "the team to kick off"},
  }};
}();

constexpr bool rows_in_kind_order() {
  for (int i = 0; i < kQuantityKinds; ++i) {
    if (static_cast<int>(kQuantities[static_cast<std::size_t>(i)].kind) != i ||
        kQuantities[static_cast<std::size_t>(i)].name.empty()) {
      return false;
    }
  }
  return true;
}
static_assert(rows_in_kind_order(), "kQuantities: one row per QuantityKind, in its order");

}  // namespace

const QuantityInfo& quantity_info(QuantityKind kind) { return kQuantities.at(static_cast<std::size_t>(kind)); }

const std::vector<QuantityInfo>& quantities() {
  static const std::vector<QuantityInfo> table(kQuantities.begin(), kQuantities.end());
  return table;
}

const QuantityInfo* find_quantity(std::string_view name) {
  for (const auto& info : quantities()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

int line_of(const Command& command) {
  return std::visit([](const auto& c) { return c.line; }, command);
}

}  // namespace fourlegs::game_controller::script
