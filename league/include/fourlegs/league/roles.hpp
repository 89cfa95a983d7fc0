#pragma once
// The roles of thesis chapter 6 (6.1: attacker, supporter, striker, defender) and the goalie,
// which player 1 always plays (7.5), with the code each has in the `role` octet of
// team/message. One table for the robots, the game controller's script conditions and the docs.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::league {

enum class Role : std::uint8_t {
  None = 0,  // not decided yet (a robot that has just started)
  Attacker = 1,
  Supporter = 2,
  Striker = 3,
  Defender = 4,
  Goalie = 5,
};

struct RoleName {
  Role role;
  std::string_view name;
};

inline constexpr std::array<RoleName, 6> kRoleNames{{
    {Role::None, "none"},
    {Role::Attacker, "attacker"},
    {Role::Supporter, "supporter"},
    {Role::Striker, "striker"},
    {Role::Defender, "defender"},
    {Role::Goalie, "goalie"},
}};

inline constexpr std::string_view role_name(Role role) {
  for (const auto& entry : kRoleNames) {
    if (entry.role == role) return entry.name;
  }
  return "none";
}

inline constexpr std::optional<Role> role_from_name(std::string_view name) {
  for (const auto& entry : kRoleNames) {
    if (entry.name == name) return entry.role;
  }
  return std::nullopt;
}

// Decodes the role octet of a team message; anything but 0..5 is rejected.
inline constexpr std::optional<Role> role_from_code(std::uint8_t code) {
  if (code > static_cast<std::uint8_t>(Role::Goalie)) return std::nullopt;
  return static_cast<Role>(code);
}

}  // namespace fourlegs::league
