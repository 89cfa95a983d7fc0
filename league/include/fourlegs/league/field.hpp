#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "fourlegs/league/frames.hpp"

// The Osaka 2005 field as measured (reference-facts, "Field"), in cm, in the team frame:
// x across the field from the left touch line, y along it from the own goal line. Line
// coordinates are the centres of the painted lines, so a renderer draws each line
// kLineWidthCm wide about them. In 2005 no walls surround the field.

namespace fourlegs::league {

inline constexpr double kFieldWidthCm = 363.0;   // x, touch line to touch line
inline constexpr double kFieldLengthCm = 542.0;  // y, goal line to goal line
inline constexpr double kGoalWidthCm = 80.0;     // between the posts
inline constexpr double kGoalDepthCm = 30.0;     // behind the goal line
inline constexpr double kGoalHeightCm = 30.0;
inline constexpr double kGoalBoxWidthCm = 128.0;
inline constexpr double kGoalBoxDepthCm = 65.0;
inline constexpr double kCentreCircleDiameterCm = 36.0;
inline constexpr double kCentreCircleRadiusCm = kCentreCircleDiameterCm / 2.0;
inline constexpr double kLineWidthCm = 2.5;
inline constexpr double kCarpetSideMarginCm = 19.0;  // beyond each touch line
inline constexpr double kCarpetEndMarginCm = 29.0;   // beyond each goal line
inline constexpr double kBallRadiusCm = 4.2;
inline constexpr double kBeaconRadiusCm = 5.0;
inline constexpr double kBeaconHeightCm = 30.0;
inline constexpr double kBeaconLeftXCm = -13.0;
inline constexpr double kBeaconRightXCm = 376.0;
inline constexpr double kBeaconOwnHalfYCm = 136.0;
inline constexpr double kBeaconTargetHalfYCm = 406.0;

inline constexpr Point kFieldCentre{kFieldWidthCm / 2.0, kFieldLengthCm / 2.0};

// The thesis's names (chapters 5-6 pseudo-code), so its formulas read directly. They are
// doubles: FIELD_WIDTH / 2 is 181.5, not an integer division.
inline constexpr double FIELD_WIDTH = kFieldWidthCm;
inline constexpr double FIELD_LENGTH = kFieldLengthCm;
inline constexpr double GOAL_WIDTH = kGoalWidthCm;
inline constexpr double GOAL_DEPTH = kGoalDepthCm;
inline constexpr double GOAL_HEIGHT = kGoalHeightCm;
inline constexpr double GOALBOX_WIDTH = kGoalBoxWidthCm;
inline constexpr double GOALBOX_DEPTH = kGoalBoxDepthCm;
inline constexpr double OWN_GOAL_X = kFieldWidthCm / 2.0;
inline constexpr double OWN_GOAL_Y = 0.0;
inline constexpr double TARGET_GOAL_X = kFieldWidthCm / 2.0;
inline constexpr double TARGET_GOAL_Y = kFieldLengthCm;
// The left and right edges of the goal boxes (Algorithm 5.2's ballH2MinOGoalBoxH and
// ballH2MaxOGoalBoxH aim at (MIN/MAX_GOALBOX_EDGE_X, OWN_GOAL_Y)).
inline constexpr double MIN_GOALBOX_EDGE_X = kFieldWidthCm / 2.0 - kGoalBoxWidthCm / 2.0;
inline constexpr double MAX_GOALBOX_EDGE_X = kFieldWidthCm / 2.0 + kGoalBoxWidthCm / 2.0;

// Axis-aligned rectangle; contains() includes the border.
struct Rect {
  double min_x_cm = 0.0;
  double min_y_cm = 0.0;
  double max_x_cm = 0.0;
  double max_y_cm = 0.0;

  constexpr bool contains(Point p) const {
    return p.x_cm >= min_x_cm && p.x_cm <= max_x_cm && p.y_cm >= min_y_cm && p.y_cm <= max_y_cm;
  }
  friend bool operator==(const Rect&, const Rect&) = default;
};

struct LineSegment {
  Point from;
  Point to;
  friend bool operator==(const LineSegment&, const LineSegment&) = default;
};

struct Circle {
  Point centre;
  double radius_cm = 0.0;
};

// Which end of the field, in the frame the point is given in (in the world frame the own end
// is blue's).
enum class FieldEnd : std::uint8_t { Own, Target };

// A goal mouth: the posts' x and the goal line's y. Left is the smaller x.
struct GoalMouth {
  double left_post_x_cm = 0.0;
  double right_post_x_cm = 0.0;
  double goal_line_y_cm = 0.0;
};

inline constexpr double kLeftPostXCm = kFieldWidthCm / 2.0 - kGoalWidthCm / 2.0;
inline constexpr double kRightPostXCm = kFieldWidthCm / 2.0 + kGoalWidthCm / 2.0;

inline constexpr GoalMouth kOwnGoalMouth{kLeftPostXCm, kRightPostXCm, 0.0};
inline constexpr GoalMouth kTargetGoalMouth{kLeftPostXCm, kRightPostXCm, kFieldLengthCm};

inline constexpr Rect kFieldRect{0.0, 0.0, kFieldWidthCm, kFieldLengthCm};
inline constexpr Rect kCarpetRect{-kCarpetSideMarginCm, -kCarpetEndMarginCm, kFieldWidthCm + kCarpetSideMarginCm,
                                  kFieldLengthCm + kCarpetEndMarginCm};
// Where a pose or a ball position that a message states may lie: the carpet and a margin, as far
// as the simulator lets a ball roll before it puts it back (its ball guard). Further out is a
// broken estimate or a forged sample, and every reader drops it.
inline constexpr double kStatedAreaMarginCm = 300.0;
inline constexpr Rect kStatedArea{
    kCarpetRect.min_x_cm - kStatedAreaMarginCm, kCarpetRect.min_y_cm - kStatedAreaMarginCm,
    kCarpetRect.max_x_cm + kStatedAreaMarginCm, kCarpetRect.max_y_cm + kStatedAreaMarginCm};
inline constexpr Rect kOwnGoalInterior{kLeftPostXCm, -kGoalDepthCm, kRightPostXCm, 0.0};
inline constexpr Rect kTargetGoalInterior{kLeftPostXCm, kFieldLengthCm, kRightPostXCm, kFieldLengthCm + kGoalDepthCm};
inline constexpr Rect kOwnGoalBox{MIN_GOALBOX_EDGE_X, 0.0, MAX_GOALBOX_EDGE_X, kGoalBoxDepthCm};
inline constexpr Rect kTargetGoalBox{MIN_GOALBOX_EDGE_X, kFieldLengthCm - kGoalBoxDepthCm, MAX_GOALBOX_EDGE_X,
                                     kFieldLengthCm};

// The straight field lines: touch lines, goal lines, halfway line, and three lines per goal
// box (its two sides and its front). The field is symmetric under the half turn, so the list
// holds in both team frames. The centre circle is kCentreCircle.
inline constexpr std::array<LineSegment, 11> kFieldLines{{
    {{0.0, 0.0}, {0.0, kFieldLengthCm}},                             // left touch line
    {{kFieldWidthCm, 0.0}, {kFieldWidthCm, kFieldLengthCm}},         // right touch line
    {{0.0, 0.0}, {kFieldWidthCm, 0.0}},                              // own goal line
    {{0.0, kFieldLengthCm}, {kFieldWidthCm, kFieldLengthCm}},        // target goal line
    {{0.0, kFieldCentre.y_cm}, {kFieldWidthCm, kFieldCentre.y_cm}},  // halfway line
    {{MIN_GOALBOX_EDGE_X, 0.0}, {MIN_GOALBOX_EDGE_X, kGoalBoxDepthCm}},
    {{MAX_GOALBOX_EDGE_X, 0.0}, {MAX_GOALBOX_EDGE_X, kGoalBoxDepthCm}},
    {{MIN_GOALBOX_EDGE_X, kGoalBoxDepthCm}, {MAX_GOALBOX_EDGE_X, kGoalBoxDepthCm}},
    {{MIN_GOALBOX_EDGE_X, kFieldLengthCm}, {MIN_GOALBOX_EDGE_X, kFieldLengthCm - kGoalBoxDepthCm}},
    {{MAX_GOALBOX_EDGE_X, kFieldLengthCm}, {MAX_GOALBOX_EDGE_X, kFieldLengthCm - kGoalBoxDepthCm}},
    {{MIN_GOALBOX_EDGE_X, kFieldLengthCm - kGoalBoxDepthCm}, {MAX_GOALBOX_EDGE_X, kFieldLengthCm - kGoalBoxDepthCm}},
}};

inline constexpr Circle kCentreCircle{kFieldCentre, kCentreCircleRadiusCm};

// The painted line nearest to a point (kFieldLines and the centre circle, by their centre
// lines): how far the point is from it and the unit normal from the line toward the point,
// so that moving the point by e along the normal changes the distance by e. Beyond a line's
// end the nearest place is the end, and the normal points from it to the point. The same in
// both team frames.
struct FieldLineMatch {
  double distance_cm = 0.0;
  Point normal{1.0, 0.0};
};
FieldLineMatch nearest_field_line(Point p);

// Colours of the field's objects, as the robots' colour classes see them.
enum class Colour : std::uint8_t { Pink, Blue, Yellow, White, Green, Orange };

struct Beacon {
  Point position;
  Colour top;  // the upper band; both bands sit on a white base
  Colour bottom;
  friend bool operator==(const Beacon&, const Beacon&) = default;
};

// The four beacons in the blue team's (= world) frame, as reference-facts lists them.
inline constexpr std::array<Beacon, 4> kBeaconsWorld{{
    {{kBeaconLeftXCm, kBeaconOwnHalfYCm}, Colour::Pink, Colour::Blue},
    {{kBeaconRightXCm, kBeaconOwnHalfYCm}, Colour::Blue, Colour::Pink},
    {{kBeaconLeftXCm, kBeaconTargetHalfYCm}, Colour::Pink, Colour::Yellow},
    {{kBeaconRightXCm, kBeaconTargetHalfYCm}, Colour::Yellow, Colour::Pink},
}};

// The beacons with their positions in `team`'s frame (same order as kBeaconsWorld).
std::array<Beacon, 4> beacons_in_team_frame(Team team);

// Blue defends the blue goal, which sits at world y = 0; the other goal is yellow.
Colour own_goal_colour(Team team);
Colour target_goal_colour(Team team);
// The team that defends a goal given by its end in the world frame.
Team defending_team(FieldEnd world_end);

// How far the ball's centre must be beyond a line's centre for the ball to have wholly
// crossed it: the ball's radius plus half the painted line.
inline constexpr double kBallWhollyOverLineCm = kBallRadiusCm + kLineWidthCm / 2.0;

// On or inside the field lines (their centres), borders included.
bool is_inside_field(Point p);

// The 2005 ball-out rule: the ball is out once it has wholly crossed a touch line or a goal
// line. A ball wholly inside a goal has crossed a goal line too, so referees ask
// ball_in_goal() first.
bool is_ball_out_of_field(Point ball_centre);

// The end whose goal the ball is wholly inside, if any: wholly over that goal line, with its
// centre between the posts and not deeper than the goal. The goal's walls and back keep the
// ball in, so the centre's position decides; no inset for the radius is needed.
std::optional<FieldEnd> ball_in_goal(Point ball_centre);

bool is_in_own_goal_box(Point p);
bool is_in_target_goal_box(Point p);

}  // namespace fourlegs::league
