#pragma once

#include "fourlegs/league/frames.hpp"

// Bird of prey with dodgy dog, thesis 6.3.3: how the supporter and the defender get back to
// their positions. rUNSWift 2003's BOP swooped back around the ball so the robot never runs
// through it towards its own goal; 2005's version takes any destination. Team frame, cm.

namespace fourlegs::role {

// A path that passes the ball closer than this swoops around it.
inline constexpr double kBirdOfPreyClearanceCm = 50.0;

struct BirdOfPreyTarget {
  league::Point target;   // the point to walk to now (and dodgy dog's destination point)
  bool swooping = false;  // true when target is the waypoint beside the ball
};

// Bird of prey target: the destination itself, or, when the straight path to it would pass the
// ball within kBirdOfPreyClearanceCm, the waypoint beside the ball on the robot's side.
BirdOfPreyTarget bird_of_prey_target(league::Point self, league::Point destination, league::Point ball);

}  // namespace fourlegs::role
