#pragma once
// The roles of thesis chapter 6 and their team-message codes: one table, in league/roles.hpp,
// shared with the game controller's script conditions.

#include <fourlegs/league/roles.hpp>

namespace fourlegs::role {

using league::Role;
using league::role_from_code;
using league::role_name;

inline constexpr int kGoaliePlayer = 1;

}  // namespace fourlegs::role
