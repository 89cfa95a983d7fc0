#include "fourlegs/league/frames.hpp"

#include <cmath>

#include "ascii.hpp"
#include "fourlegs/league/angles.hpp"
#include "fourlegs/league/field.hpp"

namespace fourlegs::league {
namespace {

// The half-turn about the field centre that maps world to red's frame and back.
Point rotate_half_turn_about_centre(Point p) { return Point{kFieldWidthCm - p.x_cm, kFieldLengthCm - p.y_cm}; }

}  // namespace

std::string_view team_name(Team team) { return team == Team::Blue ? "blue" : "red"; }

std::optional<Team> parse_team(std::string_view name) {
  if (detail::equals_ignoring_case(name, "blue")) {
    return Team::Blue;
  }
  if (detail::equals_ignoring_case(name, "red")) {
    return Team::Red;
  }
  return std::nullopt;
}

std::optional<Team> team_from_code(std::uint8_t code) {
  switch (code) {
    case static_cast<std::uint8_t>(Team::Blue): return Team::Blue;
    case static_cast<std::uint8_t>(Team::Red): return Team::Red;
    default: return std::nullopt;
  }
}

Team opponent(Team team) { return team == Team::Blue ? Team::Red : Team::Blue; }

double distance_cm(Point from, Point to) { return std::hypot(to.x_cm - from.x_cm, to.y_cm - from.y_cm); }

bool is_finite(Point point) { return std::isfinite(point.x_cm) && std::isfinite(point.y_cm); }

bool is_finite(const Pose& pose) {
  return std::isfinite(pose.x_cm) && std::isfinite(pose.y_cm) && std::isfinite(pose.heading_deg);
}

Point world_to_team(Point world, Team team) {
  return team == Team::Blue ? world : rotate_half_turn_about_centre(world);
}

Point team_to_world(Point in_team_frame, Team team) {
  return world_to_team(in_team_frame, team);  // a half turn is its own inverse
}

Pose world_to_team(const Pose& world, Team team) {
  const Point position = world_to_team(Point{world.x_cm, world.y_cm}, team);
  const double turn_deg = team == Team::Blue ? 0.0 : 180.0;
  return Pose{position.x_cm, position.y_cm, normaliseAngle_0_360(world.heading_deg + turn_deg)};
}

Pose team_to_world(const Pose& in_team_frame, Team team) { return world_to_team(in_team_frame, team); }

// Local +y is the robot's heading, local +x is 90 degrees clockwise of it (to the right).
Point global_to_local(const Pose& robot, Point global) {
  const double heading_rad = deg_to_rad(robot.heading_deg);
  const double dx_cm = global.x_cm - robot.x_cm;
  const double dy_cm = global.y_cm - robot.y_cm;
  const double sin_h = std::sin(heading_rad);
  const double cos_h = std::cos(heading_rad);
  return Point{dx_cm * sin_h - dy_cm * cos_h, dx_cm * cos_h + dy_cm * sin_h};
}

Point local_to_global(const Pose& robot, Point local) {
  const double heading_rad = deg_to_rad(robot.heading_deg);
  const double sin_h = std::sin(heading_rad);
  const double cos_h = std::cos(heading_rad);
  return Point{robot.x_cm + local.x_cm * sin_h + local.y_cm * cos_h,
               robot.y_cm - local.x_cm * cos_h + local.y_cm * sin_h};
}

double relative_heading_deg(const Pose& robot, Point global) {
  return local_heading_deg(global_to_local(robot, global));
}

// Straight ahead (+y) is 0 and the left (-x) is +90.
double local_heading_deg(Point local) { return normaliseAngle_180(rad_to_deg(std::atan2(-local.x_cm, local.y_cm))); }

}  // namespace fourlegs::league
