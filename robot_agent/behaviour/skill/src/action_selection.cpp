// The decision tree of the attacker action selection (thesis 5.3, Algorithms 5.1 to 5.10).
// Each function below is one algorithm; its returns carry the pseudo-code's line numbers.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/skill/action_selection.hpp>

#include <cmath>

namespace fourlegs::skill {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;
using league::GOAL_WIDTH;
using league::GOALBOX_DEPTH;
using league::normaliseAngle_0_360;

std::string_view attacker_action_name(AttackerActionType type) {
  switch (type) {
    case AttackerActionType::Dribble: return "DRIBBLE";
    case AttackerActionType::UpennLeft: return "UPENN_LEFT";
    case AttackerActionType::UpennRight: return "UPENN_RIGHT";
    case AttackerActionType::GrabDribbleToDad: return "GRAB_DRIBBLE_DAD";
    case AttackerActionType::GrabDribbleToTargetGoal: return "GRAB_DRIBBLE_TARGET_GOAL";
    case AttackerActionType::AvoidOwnGoal: return "AVOID_OWN_GOAL";
  }
  return "UNKNOWN";
}

bool requires_grab(AttackerActionType type) {
  return type == AttackerActionType::GrabDribbleToDad || type == AttackerActionType::GrabDribbleToTargetGoal;
}

double auto_activate_distance_cm(AttackerActionType type) {
  switch (type) {
    case AttackerActionType::GrabDribbleToDad:
    case AttackerActionType::GrabDribbleToTargetGoal: return kGrabActivateDistanceCm;
    case AttackerActionType::UpennLeft:
    case AttackerActionType::UpennRight: return kUpennKickActivateDistanceCm;
    case AttackerActionType::Dribble: return kDribbleActivateDistanceCm;
    case AttackerActionType::AvoidOwnGoal: return kAvoidOwnGoalActivateDistanceCm;
  }
  return kGrabActivateDistanceCm;
}

namespace {

// The pseudo-code's `return (TYPE, dad, AUTO)`.
AttackerAction make(AttackerActionType type, double dad_deg, std::string_view selected_by) {
  AttackerAction action;
  action.type = type;
  action.dad_deg = normaliseAngle_0_360(dad_deg);
  action.activate_distance_auto = true;
  action.activate_distance_cm = auto_activate_distance_cm(type);
  action.selected_by = selected_by;
  return action;
}

// 45 <= abs(angle) < 60: the side swipe's range.
bool in_upenn_range(double angle_deg) {
  return kUpennMinDeg <= std::abs(angle_deg) && std::abs(angle_deg) < kUpennMaxDeg;
}

// "selfH >= 180": facing down the field, toward the own goal.
bool facing_down_field(const AttackerSituation& s) {
  return normaliseAngle_0_360(s.self_heading_deg) >= kFacingDownSelfHDeg;
}

// The contested branch shared by Algorithms 5.2 (lines 7-22) and 5.4 (lines 10-26): side swipe
// toward the target goal when a little off it, grab where dribbling would not go up the field
// (near an edge and not facing the goal, or facing down), dribble otherwise.
AttackerAction select_contested_up_field(const AttackerSituation& s, double selfH2TGoalH, double ballH2TGoalH,
                                         std::string_view upenn_right_line, std::string_view upenn_left_line,
                                         std::string_view grab_line, std::string_view dribble_line) {
  if (in_upenn_range(selfH2TGoalH)) {
    return selfH2TGoalH < 0 ? make(AttackerActionType::UpennRight, ballH2TGoalH, upenn_right_line)
                            : make(AttackerActionType::UpennLeft, ballH2TGoalH, upenn_left_line);
  }
  const bool not_facing_goal = std::abs(selfH2TGoalH) > kContestedEdgeFacingDeg;
  if ((ball_near_left_edge(s.ball) && not_facing_goal) || (ball_near_right_edge(s.ball) && not_facing_goal) ||
      facing_down_field(s)) {
    return make(AttackerActionType::GrabDribbleToDad, ballH2TGoalH, grab_line);
  }
  return make(AttackerActionType::Dribble, ballH2TGoalH, dribble_line);
}

}  // namespace

// Algorithm 5.1 SelectAction
AttackerAction select_action(const AttackerSituation& s) {
  switch (field_third(s.ball.y_cm)) {
    case FieldThird::Defensive: return select_in_defensive_third(s);
    case FieldThird::Middle: return select_in_middle_third(s);
    case FieldThird::Offensive: return select_in_offensive_third(s);
  }
  return select_in_offensive_third(s);
}

std::optional<AttackerAction> no_progress_alternative(const AttackerAction& stuck, league::Point ball) {
  if (requires_grab(stuck.type)) {
    if (ball_near_left_edge(ball) || ball_near_right_edge(ball)) return std::nullopt;
    return make(AttackerActionType::Dribble, stuck.dad_deg, "6.2.4 no progress: dribble instead of a grab");
  }
  return make(AttackerActionType::GrabDribbleToDad, stuck.dad_deg, "6.2.4 no progress: grab dribble instead");
}

// Algorithm 5.2 SelectInDefensiveThird
AttackerAction select_in_defensive_third(const AttackerSituation& s) {
  const DefensiveThirdAngles a = defensive_third_angles(s);
  if (s.grabbed) {
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2CenterH, "Algorithm 5.2 line 2");
  }
  // Facing the own goal: the heading to the ball roughly at the own goal, or between the own
  // goal box's edges, or the own goal in sight (5.3.2 criteria 1-3).
  if (std::abs(a.selfH2OGoalH) < kDefensiveOwnGoalDeg ||
      (a.ballH2MinOGoalBoxH < a.selfH2BallH && a.selfH2BallH < a.ballH2MaxOGoalBoxH) || s.own_goal_visible) {
    return make(AttackerActionType::AvoidOwnGoal, a.ballH2CenterH, "Algorithm 5.2 line 6");
  }
  if (s.contested) {
    return select_contested_up_field(s, a.selfH2TGoalH, a.ballH2TGoalH, "Algorithm 5.2 line 10",
                                     "Algorithm 5.2 line 12", "Algorithm 5.2 line 19", "Algorithm 5.2 line 21");
  }
  return select_in_defensive_third_continue(s);
}

// Algorithm 5.3 SelectInDefensiveThird-Continue
AttackerAction select_in_defensive_third_continue(const AttackerSituation& s) {
  if (ball_near_edge(s.ball)) return select_in_edge(s);
  const DefensiveThirdAngles a = defensive_third_angles(s);
  if (in_upenn_range(a.selfH2CenterH)) {
    return a.selfH2CenterH < 0 ? make(AttackerActionType::UpennRight, a.ballH2CenterH, "Algorithm 5.3 line 6")
                               : make(AttackerActionType::UpennLeft, a.ballH2CenterH, "Algorithm 5.3 line 8");
  }
  if (std::abs(a.selfH2CenterH) < kGrabRangeDeg) {
    if (std::abs(a.selfH2CenterH) < kDefensiveDribbleDeg) {
      return make(AttackerActionType::Dribble, a.ballH2CenterH, "Algorithm 5.3 line 12");
    }
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2CenterH, "Algorithm 5.3 line 14");
  }
  return make(AttackerActionType::GrabDribbleToDad, a.ballH2CenterH, "Algorithm 5.3 line 17");
}

// Algorithm 5.4 SelectInMiddleThird
AttackerAction select_in_middle_third(const AttackerSituation& s) {
  const MiddleThirdAngles a = middle_third_angles(s);
  if (s.grabbed) {
    if (ball_near_edge(s.ball)) {
      return make(AttackerActionType::GrabDribbleToDad, a.ballH2CenterH, "Algorithm 5.4 line 3");
    }
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.4 line 5");
  }
  // The weaker own goal test of the middle third (5.3.3).
  if (std::abs(a.selfH2OGoalH) < kMiddleOwnGoalDeg || s.own_goal_visible) {
    return make(AttackerActionType::AvoidOwnGoal, a.ballH2TGoalH, "Algorithm 5.4 line 9");
  }
  if (s.contested) {
    return select_contested_up_field(s, a.selfH2TGoalH, a.ballH2TGoalH, "Algorithm 5.4 line 13",
                                     "Algorithm 5.4 line 15", "Algorithm 5.4 line 22", "Algorithm 5.4 line 24");
  }
  return select_in_middle_third_continue(s);
}

// Algorithm 5.5 SelectInMiddleThird-Continue. Its selfH2GoalH is selfH2TGoalH of 5.4
// (reference-facts). The side swipes aim at ballH2CenterH as printed, though they are chosen
// by the angle to the target goal.
AttackerAction select_in_middle_third_continue(const AttackerSituation& s) {
  if (ball_near_edge(s.ball)) return select_in_edge(s);
  const MiddleThirdAngles a = middle_third_angles(s);
  if (in_upenn_range(a.selfH2TGoalH)) {
    return a.selfH2TGoalH < 0 ? make(AttackerActionType::UpennRight, a.ballH2CenterH, "Algorithm 5.5 line 6")
                              : make(AttackerActionType::UpennLeft, a.ballH2CenterH, "Algorithm 5.5 line 8");
  }
  if (std::abs(a.selfH2TGoalH) < kGrabRangeDeg) {
    if (std::abs(a.selfH2TGoalH) < kMiddleDribbleDeg) {
      return make(AttackerActionType::Dribble, a.ballH2TGoalH, "Algorithm 5.5 line 12");
    }
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.5 line 14");
  }
  return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.5 line 17");
}

// Algorithms 5.6 to 5.9: SelectInOffensiveThird, its four parts in order.
AttackerAction select_in_offensive_third(const AttackerSituation& s) {
  if (auto action = select_in_offensive_third_grabbed(s)) return *action;
  if (auto action = select_in_offensive_third_contested(s)) return *action;
  if (auto action = select_in_offensive_third_corner_and_edge(s)) return *action;
  return select_in_offensive_third_other(s);
}

// Algorithm 5.6 SelectInOffensiveThird-Grabbed
std::optional<AttackerAction> select_in_offensive_third_grabbed(const AttackerSituation& s) {
  if (!s.grabbed) return std::nullopt;
  const OffensiveThirdAngles a = offensive_third_angles(s);
  if (ball_in_top_corner(s.ball)) {
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2CrossingH, "Algorithm 5.6 line 3");
  }
  if (ball_near_edge(s.ball)) {
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2CenterH, "Algorithm 5.6 line 5");
  }
  return make(AttackerActionType::GrabDribbleToTargetGoal, a.ballH2TGoalH, "Algorithm 5.6 line 7");
}

// Algorithm 5.7 SelectInOffensiveThird-Contested. Every return carries `dad`: the text says
// "the only difference is the DAD changes" in the corners, where the printed returns keep
// ballH2TGoalH.
std::optional<AttackerAction> select_in_offensive_third_contested(const AttackerSituation& s) {
  if (!s.contested) return std::nullopt;
  const OffensiveThirdAngles a = offensive_third_angles(s);
  const bool in_corner = ball_in_top_corner(s.ball);
  const double dad = in_corner ? a.ballH2CrossingH : a.ballH2TGoalH;
  const double selfH2dad = selfH2(a.selfH2BallH, dad);
  if (in_upenn_range(selfH2dad)) {
    return selfH2dad < 0 ? make(AttackerActionType::UpennRight, dad, "Algorithm 5.7 line 9")
                         : make(AttackerActionType::UpennLeft, dad, "Algorithm 5.7 line 11");
  }
  if (in_corner || ball_near_edge(s.ball) || facing_down_field(s)) {
    return make(AttackerActionType::GrabDribbleToDad, dad, "Algorithm 5.7 line 16");
  }
  return make(AttackerActionType::Dribble, dad, "Algorithm 5.7 line 18");
}

// Algorithm 5.8 SelectInOffensiveThird-CornerAndEdge
std::optional<AttackerAction> select_in_offensive_third_corner_and_edge(const AttackerSituation& s) {
  const OffensiveThirdAngles a = offensive_third_angles(s);
  if (ball_in_top_corner(s.ball)) {
    if (std::abs(a.selfH2CrossingH) < kCrossingDribbleDeg) {
      return make(AttackerActionType::Dribble, a.ballH2CrossingH, "Algorithm 5.8 line 3");
    }
    if (in_upenn_range(a.selfH2CrossingH)) {
      return a.selfH2CrossingH < 0 ? make(AttackerActionType::UpennRight, a.ballH2CrossingH, "Algorithm 5.8 line 6")
                                   : make(AttackerActionType::UpennLeft, a.ballH2CrossingH, "Algorithm 5.8 line 8");
    }
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2CrossingH, "Algorithm 5.8 line 11");
  }
  if (ball_near_edge(s.ball)) {
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.8 line 14");
  }
  return std::nullopt;
}

// Algorithm 5.9 SelectInOffensiveThird-Other
AttackerAction select_in_offensive_third_other(const AttackerSituation& s) {
  const OffensiveThirdAngles a = offensive_third_angles(s);
  const double x = s.ball.x_cm;
  const double y = s.ball.y_cm;
  // On the goal line between the posts: push it in.
  if (!s.grabbed && y > FIELD_LENGTH - kGoalMouthDepthCm &&
      x > FIELD_WIDTH / 2 - GOAL_WIDTH / 2 + kGoalMouthPostInsetCm &&
      x < FIELD_WIDTH / 2 + GOAL_WIDTH / 2 - kGoalMouthPostInsetCm && std::abs(a.selfH2TGoalH) < kGoalMouthDribbleDeg) {
    return make(AttackerActionType::Dribble, a.ballH2TGoalH, "Algorithm 5.9 line 6");
  }
  if (y > FIELD_LENGTH - GOALBOX_DEPTH && x > FIELD_WIDTH / 2 - GOAL_WIDTH / 2 - kNearGoalBoxPostOutsetCm &&
      x < FIELD_WIDTH / 2 + GOAL_WIDTH / 2 + kNearGoalBoxPostOutsetCm) {
    return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.9 line 8");
  }
  if (y < FIELD_LENGTH * kFarDribbleEndFraction && std::abs(a.selfH2TGoalH) < kFarDribbleDeg) {
    return make(AttackerActionType::Dribble, a.ballH2TGoalH, "Algorithm 5.9 line 11");
  }
  return make(AttackerActionType::GrabDribbleToTargetGoal, a.ballH2TGoalH, "Algorithm 5.9 line 13");
}

// Algorithm 5.10 SelectInEdge. Its selfH2GoalH is read as selfH2TGoalH built from the
// ballH2TGoalH of its own angle list, as reference-facts reads 5.5's.
AttackerAction select_in_edge(const AttackerSituation& s) {
  const EdgeAngles a = edge_angles(s);
  if (in_upenn_range(a.selfH2TGoalH)) {
    return a.selfH2TGoalH < 0 ? make(AttackerActionType::UpennRight, a.ballH2TGoalH, "Algorithm 5.10 line 3")
                              : make(AttackerActionType::UpennLeft, a.ballH2TGoalH, "Algorithm 5.10 line 5");
  }
  return make(AttackerActionType::GrabDribbleToDad, a.ballH2TGoalH, "Algorithm 5.10 line 8");
}

std::optional<AttackerAction> AttackerActionSelector::select(const AttackerSituation& situation) {
  if (auto error = validate(situation)) {
    ++rejected_inputs_;
    last_error_ = *error;
    return std::nullopt;
  }
  return select_action(situation);
}

ContestedBall AttackerActionSelector::contested(const ContestedBallInputs& inputs) {
  if (auto error = validate(inputs)) {
    ++rejected_inputs_;
    last_error_ = *error;
  }
  return is_ball_contested(inputs);
}

}  // namespace fourlegs::skill
