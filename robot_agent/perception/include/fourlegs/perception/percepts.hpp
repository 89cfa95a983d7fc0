#pragma once
// What the robot's vision makes of one camera frame (thesis 1.4.2; DESIGN.md, "The onboard
// stack"). Perception fills a Percepts from the YUV image and the head joints; localisation
// and the world model read it. Everything is in the robot-local frame of reference-facts:
// +x to the right, +y forward, cm, origin at the body centre on the ground; a relative
// heading is in degrees, positive to the left (league::local_heading_deg).

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace fourlegs::perception {

struct ImagePoint {
  double x_px = 0.0;  // OpenCV convention: pixel centres at integers, x right, y down
  double y_px = 0.0;
};

// The ball (thesis 2.1, 2.2.1, 3.2.5).
struct BallPercept {
  bool seen = false;
  ImagePoint centre;       // fitted circle centre in the image (Algorithm 2.1 uses it)
  double radius_px = 0.0;  // fitted circle radius
  int edge_points = 0;     // edge points the circle was fitted to
  bool touches_image_edge = false;
  // Distance from the fitted radius and from projecting the ball's top (its centre raised by
  // the radius) onto the plane at ball height; `distance_cm` is the one the robot uses (the
  // ground projection far away, the radius up close, where the ball fills the image).
  double distance_from_radius_cm = 0.0;
  double distance_from_ground_cm = 0.0;
  double distance_cm = 0.0;
  double heading_deg = 0.0;  // relative heading, positive left
  league::Point local;       // ball centre on the ground, robot-local
  // The close-ball verification of 3.2.5: far balls must pass the edge check (enough edge
  // points on a circle, not a blob of orange noise); close balls switch it off, because a
  // ball under the chin fills the image and has no edge to find.
  bool edge_verified = false;
  bool close_ball = false;
};

enum class GoalColour : std::uint8_t { Blue, Yellow };

// The gap between obstacles in the goal mouth the robot should aim for (4.2.3, 4.2.4, 4.3.5).
struct GoalGap {
  double left_heading_deg = 0.0;  // relative headings of the gap's edges, positive left
  double right_heading_deg = 0.0;
  double width_deg() const { return left_heading_deg - right_heading_deg; }
  double centre_heading_deg() const { return (left_heading_deg + right_heading_deg) / 2.0; }
};

struct GoalPercept {
  bool seen = false;
  GoalColour colour = GoalColour::Blue;
  double left_edge_heading_deg = 0.0;  // the goal's left and right edges as seen
  double right_edge_heading_deg = 0.0;
  double centre_heading_deg = 0.0;
  double distance_cm = 0.0;        // to the middle of the goal mouth, from its bottom edge
  bool left_post_visible = false;  // an edge that is a post, not the image border
  bool right_post_visible = false;
  std::optional<GoalGap> best_gap;  // the widest unobstructed part of the mouth
  int pixel_count = 0;
  league::Point local;  // the middle of the mouth (or the visible post), robot-local
};

// A beacon identified by its two bands; index into league::kBeaconsWorld (the band colours
// are the same in both teams' frames; the positions differ).
struct BeaconPercept {
  int beacon_index = -1;
  double distance_cm = 0.0;
  double heading_deg = 0.0;
  ImagePoint image_centre;
  double height_px = 0.0;
  bool touches_image_edge = false;  // partly outside the image: its distance is a lower bound
  league::Point local;              // the beacon's axis on the ground, robot-local
};

// A point on the ground where an obstacle (another robot) meets the field, robot-local: the
// features of the dodge box (4.2.4) and the dodgy dog (6.2.5).
struct ObstaclePoint {
  league::Point local;
  bool teammate_colour = false;  // the uniform patch above it is the robot's own team's
  bool opponent_colour = false;
};

// The horizon in the image (Algorithm 2.1): the points where it crosses the left and right
// image borders (they may lie above or below the image).
struct Horizon {
  ImagePoint left;
  ImagePoint right;
  bool valid = false;
};

// A point on a painted field line (thesis 1.4.2: localisation may use field lines besides the
// beacons and goals): the middle of a thin white run with field green on both sides, found by
// scanning columns and rows below the horizon, projected onto the ground, robot-local. Which
// line it belongs to is not known; localisation matches it to the nearest line of its pose.
struct FieldLinePoint {
  league::Point local;
  double distance_cm() const { return std::hypot(local.x_cm, local.y_cm); }  // from the body centre
};

struct Percepts {
  std::uint64_t frame = 0;
  BallPercept ball;
  GoalPercept blue_goal;
  GoalPercept yellow_goal;
  std::vector<BeaconPercept> beacons;
  std::vector<ObstaclePoint> obstacles;
  std::vector<FieldLinePoint> field_line_points;
  int green_feature_count = 0;  // green classified cells below the horizon (2.2.5, 6.3.2)
  Horizon horizon;
  bool image_valid = false;  // false when the frame was dropped (wrong size or format)
};

}  // namespace fourlegs::perception
