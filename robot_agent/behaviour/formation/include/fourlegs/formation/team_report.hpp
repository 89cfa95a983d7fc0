#pragma once

#include "fourlegs/league/frames.hpp"
#include "fourlegs/role/role.hpp"

// What the formation layer reads of a teammate's last team message (reference-facts, "Team
// wireless message of 2005"), already in this robot's team frame. The lead fills it from the
// world model's TeammateReport.

namespace fourlegs::formation {

struct TeammateReport {
  int player = 0;                          // 1..4; 1 is the goalie
  league::Pose pose;                       // global
  double time_to_reach_ball_ms = 32767.0;  // 7.4.1
  bool has_grabbed_ball = false;
  bool has_lost_ball = true;  // 7.6: lost for more than 66 frames
  role::Role role = role::Role::None;
  bool penalised = false;  // a penalised robot is off the field
  bool valid = false;      // its data is still valid (45 frames, reference-facts)
};

inline constexpr int kMinPlayer = 1;
inline constexpr int kMaxPlayer = 4;

}  // namespace fourlegs::formation
