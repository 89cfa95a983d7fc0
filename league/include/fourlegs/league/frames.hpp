#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

// Teams and the frames of reference-facts ("Units and frames"):
// - team frame: x across the field (0 = left touch line when facing the target goal), y along
//   it; own goal at (W/2, 0), target goal at (W/2, L); heading CCW from +x, 90 faces the
//   target goal;
// - world frame (the simulator's) = the blue team's frame; red's frame is the world rotated by
//   180 degrees about the field centre (W/2, L/2);
// - robot-local frame: +x to the right, +y forward; a relative heading is positive to the left.

namespace fourlegs::league {

// Values are the team colours of the 2005 game-controller header (BLUE 0, RED 1), which the
// IDL's TEAM_BLUE / TEAM_RED repeat.
enum class Team : std::uint8_t { Blue = 0, Red = 1 };

std::string_view team_name(Team team);  // "blue" or "red"
// Accepts "blue" / "red" in any letter case.
std::optional<Team> parse_team(std::string_view name);
// Decodes a colour code read off the network; anything but 0 or 1 is rejected.
std::optional<Team> team_from_code(std::uint8_t code);
Team opponent(Team team);

struct Point {
  double x_cm = 0.0;
  double y_cm = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

struct Pose {
  double x_cm = 0.0;
  double y_cm = 0.0;
  double heading_deg = 0.0;
  friend bool operator==(const Pose&, const Pose&) = default;
};

double distance_cm(Point from, Point to);
// Every coordinate is a number (not NaN or infinite): what a position read off the network or
// out of a filter must be before any rule or behaviour uses it.
bool is_finite(Point point);
bool is_finite(const Pose& pose);

// World <-> team frame. Blue's frame is the world frame; red's is it rotated by 180 degrees
// about the centre, so each transform is its own inverse. Headings come out in [0, 360), the
// range of the thesis's selfH.
Point world_to_team(Point world, Team team);
Point team_to_world(Point in_team_frame, Team team);
Pose world_to_team(const Pose& world, Team team);
Pose team_to_world(const Pose& in_team_frame, Team team);

// Global <-> robot-local. "Global" is whatever frame `robot` is given in (a robot's own team
// frame on board, the world frame in the simulator); the point must be in the same frame.
Point global_to_local(const Pose& robot, Point global);
Point local_to_global(const Pose& robot, Point local);

// Relative heading of a point seen from a robot, in (-180, 180], positive to the left: the
// thesis's ballH for a ball at that point.
double relative_heading_deg(const Pose& robot, Point global);
// The same for a point already in the robot-local frame.
double local_heading_deg(Point local);

}  // namespace fourlegs::league
