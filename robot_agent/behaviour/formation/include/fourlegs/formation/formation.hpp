#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include <fourlegs/league/formations.hpp>

#include "fourlegs/role/role.hpp"

// The two formations of thesis chapter 7, switched at run time by the controller's formation
// signal (7.1). The values are the signal numbers (gc/state, team/message `formation`).

namespace fourlegs::formation {

// The formation names and signal numbers are one table, league/formations.hpp, shared with
// the game controller's script parser.
using league::Formation;
using league::formation_from_name;
using league::formation_from_signal;
using league::formation_name;

// The role between attacker and defender in the formation's priority order (7.4.3):
// Supporter for Supporter/Defender, Striker for Striker/Defender.
role::Role second_role(Formation formation);

}  // namespace fourlegs::formation
