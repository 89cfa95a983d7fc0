// The ERS-7 facts robot and simulator both read (ers7/walk.hpp, kicks.hpp, body.hpp), pinned to
// reference-facts and the thesis, so a change to one table shows here and nowhere else.

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/ers7/kicks.hpp>
#include <fourlegs/ers7/walk.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

namespace fourlegs::ers7 {
namespace {

// --- walk -------------------------------------------------------------------------------------

TEST(Walk, SpeedTableIsReferenceFacts) {
  // Reference-facts, "Walk types": fwd, back, left, right cm/s; turn ccw / cw deg/s.
  EXPECT_EQ(kSkellipticalFastLimits.forward_cm_s, 40.6);
  EXPECT_EQ(kSkellipticalFastLimits.back_cm_s, 29.0);
  EXPECT_EQ(kSkellipticalFastLimits.left_cm_s, 19.9);
  EXPECT_EQ(kSkellipticalFastLimits.right_cm_s, 19.5);
  EXPECT_EQ(kSkellipticalFastLimits.turn_ccw_deg_s, 212.0);
  EXPECT_EQ(kSkellipticalFastLimits.turn_cw_deg_s, 221.0);
  EXPECT_EQ(kGrabDribbleLimits.forward_cm_s, 33.2);
  EXPECT_EQ(kGrabDribbleLimits.back_cm_s, 0.0);
  EXPECT_EQ(kGrabDribbleLimits.left_cm_s, 21.2);
  EXPECT_EQ(kGrabDribbleLimits.right_cm_s, 22.3);
  EXPECT_EQ(kGrabDribbleLimits.turn_ccw_deg_s, 209.0);
  EXPECT_EQ(kGrabDribbleLimits.turn_cw_deg_s, 222.0);
  EXPECT_EQ(kTurnWhileWalkingFastDegS, 85.0);
}

TEST(Walk, EachWalkTypeHasItsLimits) {
  EXPECT_EQ(&walk_speed_limits(WalkType::SkellipticalFast), &kSkellipticalFastLimits);
  EXPECT_EQ(&walk_speed_limits(WalkType::GrabDribble), &kGrabDribbleLimits);
  // Thesis 3.2.1: the short step walk is the default walk in smaller steps.
  EXPECT_EQ(&walk_speed_limits(WalkType::ShortStep), &kSkellipticalFastLimits);
}

TEST(Walk, PeriodsAndFullSteps) {
  // Reference-facts: periods 22 and 18, full step = period x 16 ms; the short step halves 22.
  EXPECT_EQ(kJointFrameMs, 8.0);
  EXPECT_EQ(half_step_period_joint_frames(WalkType::SkellipticalFast), 22);
  EXPECT_EQ(half_step_period_joint_frames(WalkType::GrabDribble), 18);
  EXPECT_EQ(half_step_period_joint_frames(WalkType::ShortStep), 11);
  EXPECT_EQ(full_step_ms(WalkType::SkellipticalFast), 352.0);
  EXPECT_EQ(full_step_ms(WalkType::GrabDribble), 288.0);
  EXPECT_EQ(full_step_ms(WalkType::ShortStep), 176.0);
}

TEST(Walk, CodesAreTheIdls) {
  for (int code = 0; code <= 2; ++code) {
    ASSERT_TRUE(walk_type_from_code(code));
    EXPECT_EQ(static_cast<int>(*walk_type_from_code(code)), code);
  }
  EXPECT_FALSE(walk_type_from_code(3));
  EXPECT_FALSE(walk_type_from_code(-1));
  EXPECT_FALSE(walk_type_from_code(255));
}

TEST(Walk, TurnBlendFallsFromTheFullTurnTo85AtFullSpeed) {
  const TurnLimits standing = turn_limits_while_walking(kSkellipticalFastLimits, 0.0);
  EXPECT_EQ(standing.ccw_deg_s, 212.0);
  EXPECT_EQ(standing.cw_deg_s, 221.0);
  const TurnLimits full_forward = turn_limits_while_walking(kSkellipticalFastLimits, 40.6);
  EXPECT_DOUBLE_EQ(full_forward.ccw_deg_s, 85.0);
  EXPECT_DOUBLE_EQ(full_forward.cw_deg_s, 85.0);
  // Backward, the fraction is of the backward limit (29 cm/s).
  const TurnLimits full_back = turn_limits_while_walking(kSkellipticalFastLimits, -29.0);
  EXPECT_DOUBLE_EQ(full_back.ccw_deg_s, 85.0);
  const TurnLimits half_forward = turn_limits_while_walking(kSkellipticalFastLimits, 20.3);
  EXPECT_DOUBLE_EQ(half_forward.ccw_deg_s, 212.0 + (85.0 - 212.0) * 0.5);  // 148.5
  EXPECT_DOUBLE_EQ(half_forward.cw_deg_s, 221.0 + (85.0 - 221.0) * 0.5);   // 153
  const TurnLimits dribbling = turn_limits_while_walking(kGrabDribbleLimits, 33.2);
  EXPECT_DOUBLE_EQ(dribbling.ccw_deg_s, 85.0);
  // The grab dribble cannot walk backwards (limit 0): no fraction, the full turn.
  const TurnLimits dribble_back = turn_limits_while_walking(kGrabDribbleLimits, -0.0);
  EXPECT_EQ(dribble_back.cw_deg_s, 222.0);
}

TEST(Walk, TurnBlendNeverRaisesALimitAboveTheFullTurn) {
  // A standing limit below 85 (none in the table) stays where it is.
  const WalkSpeedLimits slow_turn{40.0, 20.0, 10.0, 10.0, 60.0, 50.0};
  const TurnLimits limits = turn_limits_while_walking(slow_turn, 40.0);
  EXPECT_EQ(limits.ccw_deg_s, 60.0);
  EXPECT_EQ(limits.cw_deg_s, 50.0);
}

// --- kicks ------------------------------------------------------------------------------------

TEST(Kicks, LengthsAreReferenceFactsAndTheSimulatorsOwn) {
  // Reference-facts, "Grab, approach and dribble constants".
  EXPECT_EQ(kick_motion(Kick::HeadTap).length_frames, 28);
  EXPECT_EQ(kick_motion(Kick::NubotForward).length_frames, 24);
  EXPECT_EQ(kick_motion(Kick::SoftTap).length_frames, 22);
  EXPECT_EQ(kick_motion(Kick::UpennLeft).length_frames, 15);
  EXPECT_EQ(kick_motion(Kick::UpennRight).length_frames, 15);
  EXPECT_EQ(kick_motion(Kick::Release).length_frames, 90);
  // Not in reference-facts: one full step of the default walk (352 ms), and the gap kick's 20.
  EXPECT_EQ(kick_motion(Kick::PawKick).length_frames, 11);
  EXPECT_EQ(kick_motion(Kick::GapKick).length_frames, 20);
  EXPECT_EQ(kick_motion(Kick::None).length_frames, 0);
}

TEST(Kicks, StrikeFramesLieInsideTheMotion) {
  EXPECT_EQ(kick_motion(Kick::PawKick).strike_frame, 6);
  EXPECT_EQ(kick_motion(Kick::UpennLeft).strike_frame, 8);
  EXPECT_EQ(kick_motion(Kick::UpennRight).strike_frame, 8);
  EXPECT_EQ(kick_motion(Kick::HeadTap).strike_frame, 12);
  EXPECT_EQ(kick_motion(Kick::NubotForward).strike_frame, 14);
  EXPECT_EQ(kick_motion(Kick::SoftTap).strike_frame, 10);
  EXPECT_EQ(kick_motion(Kick::GapKick).strike_frame, 10);
  EXPECT_EQ(kick_motion(Kick::Release).strike_frame, 3);
  for (const KickMotion& motion : kKickMotions) {
    if (motion.kick == Kick::None) continue;
    EXPECT_GE(motion.strike_frame, 1) << motion.name;
    EXPECT_LE(motion.strike_frame, motion.length_frames) << motion.name;
  }
}

TEST(Kicks, SideSwipesTurnTheBallByUpennOffsetAngleTheRestGoAhead) {
  EXPECT_EQ(UPENN_OFFSET_ANGLE, 50.0);
  EXPECT_EQ(kick_motion(Kick::UpennLeft).direction_deg, -50.0);  // the left leg: to the right
  EXPECT_EQ(kick_motion(Kick::UpennRight).direction_deg, 50.0);
  for (Kick kick : {Kick::PawKick, Kick::HeadTap, Kick::NubotForward, Kick::SoftTap, Kick::GapKick, Kick::Release}) {
    EXPECT_EQ(kick_motion(kick).direction_deg, 0.0) << kick_motion(kick).name;
  }
}

TEST(Kicks, CodesAreTheIdlsAndIndexTheCatalogue) {
  EXPECT_EQ(kLastKickCode, 8);
  for (int code = 0; code <= kLastKickCode; ++code) {
    ASSERT_TRUE(kick_from_code(code));
    EXPECT_EQ(static_cast<int>(*kick_from_code(code)), code);
    EXPECT_EQ(kick_motion(*kick_from_code(code)).kick, *kick_from_code(code));
    EXPECT_FALSE(std::string_view(kick_motion(*kick_from_code(code)).name).empty());
  }
  EXPECT_FALSE(kick_from_code(kLastKickCode + 1));
  EXPECT_FALSE(kick_from_code(-1));
  EXPECT_FALSE(kick_from_code(255));
  EXPECT_EQ(std::string_view(kick_motion(Kick::HeadTap).name), "head tap");
  // A code beyond the catalogue reads as no kick.
  EXPECT_EQ(kick_motion(static_cast<Kick>(200)).kick, Kick::None);
  EXPECT_EQ(kick_motion(static_cast<Kick>(200)).length_frames, 0);
}

// --- body and grab reach ----------------------------------------------------------------------

TEST(Body, FootprintAndChest) {
  EXPECT_EQ(kBodyLengthCm, 30.0);
  EXPECT_EQ(kBodyWidthCm, 18.0);
  EXPECT_EQ(kChestFrontForwardCm, 15.0);
  // The neck base stands 1.5 cm behind the chest plate (head_kinematics.hpp).
  EXPECT_EQ(kNeckBaseForwardOfCentreCm, 13.5);
}

TEST(Body, GrabReachIsGrabDistFromTheGrabOrigin) {
  // Reference-facts: GRAB_DIST 17; sGrab.py: BALL_AGAINST_CHEST_DIST 5.6.
  EXPECT_EQ(GRAB_DIST, 17.0);
  EXPECT_EQ(BALL_AGAINST_CHEST_DIST, 5.6);
  EXPECT_NEAR(kGrabOriginForwardCm, 13.6, 1e-12);  // 15 + 4.2 (ball radius) - 5.6
  EXPECT_NEAR(kHeldBallForwardCm, 19.2, 1e-12);    // against the chest: 15 + a ball radius
  EXPECT_NEAR(kHeldBallForwardCm, kChestFrontForwardCm + league::kBallRadiusCm, 1e-12);
  EXPECT_EQ(kGrabReachMinForwardCm, 4.5);
  EXPECT_EQ(kGrabReachMaxForwardCm, GRAB_DIST);
  EXPECT_EQ(kGrabReachMaxSideCm, 5.0);
  EXPECT_NEAR(kGrabReachMaxHeightCm, 7.2, 1e-12);
  EXPECT_LT(kGrabReachMinForwardCm, BALL_AGAINST_CHEST_DIST);  // a ball at the chest is in reach
}

}  // namespace
}  // namespace fourlegs::ers7
