// The paper's feedback controller (§IV-D) with this project's bounds.

#include "control/feedback.hpp"

#include <gtest/gtest.h>

namespace ropewrap::control {
namespace {

constexpr double kRod = 0.021, kRope = 0.007;

TEST(Feedback, StartsAtOneAndAHalfRodRadiiAndTwentyMillimetres) {
  const FeedbackState s = initial_feedback_state(ControllerConfig{}, kRod);
  EXPECT_NEAR(s.radius_m, 0.0315, 1e-12);
  EXPECT_NEAR(s.advance_m, 0.020, 1e-12);
  EXPECT_FALSE(s.q_a_prev.has_value());
  EXPECT_FALSE(s.advance_stopped);
}

TEST(Feedback, HeightAboveTheThresholdLowersRByKprPerMillimetre) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  // t_R = 1.5 d = 10.5 mm; h = 14.5 mm -> q_r = 4 mm -> R -= 0.001 m/mm * 4 mm
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.0145, 0.5, false});
  EXPECT_FALSE(step.radial_stop);
  EXPECT_NEAR(step.next.radius_m, 0.0315 - 0.004, 1e-12);
  // q_a = 0.5 -> a -= 0.04 m * 0.5
  EXPECT_NEAR(step.next.advance_m, 0.0, 1e-12);
  EXPECT_FALSE(step.converged);
}

TEST(Feedback, RStaysWhenTheHeightIsWithinTheThreshold) {
  const ControllerConfig c;
  const FeedbackState s = initial_feedback_state(c, kRod);
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.0105, 0.5, false});
  EXPECT_TRUE(step.radial_stop);
  EXPECT_EQ(step.next.radius_m, s.radius_m);
}

TEST(Feedback, RIsClampedToTheRodRadius) {
  const ControllerConfig c;
  const FeedbackState s = initial_feedback_state(c, kRod);
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.100, 0.0, false});  // h 100 mm
  EXPECT_NEAR(step.next.radius_m, kRod, 1e-12);
}

TEST(Feedback, OneRStepSmallerIsFiveMillimetresDownToTheRodRadius) {
  const ControllerConfig c;  // R in [1.0, 1.5] r
  EXPECT_NEAR(radius_one_step_smaller(c, kRod, 1.5 * kRod), 1.5 * kRod - 0.005, 1e-12);
  EXPECT_NEAR(radius_one_step_smaller(c, kRod, kRod + 0.0025), kRod, 1e-12);
  EXPECT_NEAR(radius_one_step_smaller(c, kRod, kRod), kRod, 1e-12);
}

TEST(Feedback, AdvanceIsLearntWhenTheGapRatioIsZeroOrSteady) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  FeedbackStep zero = feedback_step(c, kRod, kRope, s, {0.005, 0.0, false});
  EXPECT_TRUE(zero.next.advance_stopped);
  EXPECT_EQ(zero.next.advance_m, s.advance_m);
  EXPECT_TRUE(zero.converged);
  // a tight wrap measures q_a 0.01-0.06 (strands are round), and wraps up to ~1 mm open at the
  // front, tight by the truth, up to 0.13: up to q_a_zero counts as 0
  FeedbackStep tight = feedback_step(c, kRod, kRope, s, {0.005, 0.12, false});
  EXPECT_TRUE(tight.next.advance_stopped);
  EXPECT_EQ(tight.next.advance_m, s.advance_m);
  FeedbackStep open = feedback_step(c, kRod, kRope, s, {0.005, 0.16, false});
  EXPECT_FALSE(open.next.advance_stopped);

  FeedbackStep first = feedback_step(c, kRod, kRope, s, {0.005, 0.30, false});
  EXPECT_FALSE(first.next.advance_stopped);
  EXPECT_NEAR(first.next.advance_m, 0.020 - 0.012, 1e-12);
  // |0.27 - 0.30| < t_a = 0.05: steady, a is kept from here on
  FeedbackStep second = feedback_step(c, kRod, kRope, first.next, {0.005, 0.27, false});
  EXPECT_TRUE(second.next.advance_stopped);
  EXPECT_NEAR(second.next.advance_m, first.next.advance_m, 1e-12);
  EXPECT_TRUE(second.converged);
  FeedbackStep third = feedback_step(c, kRod, kRope, second.next, {0.005, 0.60, false});
  EXPECT_NEAR(third.next.advance_m, first.next.advance_m, 1e-12);
}

TEST(Feedback, CrossedTurnsBackTheAdvanceOffByOneDiameterAndDoNotConverge) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.01;
  s.advance_stopped = true;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.0, true});
  EXPECT_NEAR(step.next.advance_m, -0.01 + kRope, 1e-12);
  EXPECT_FALSE(step.next.advance_stopped);
  EXPECT_FALSE(step.converged);
}

TEST(Feedback, ACrossingFlagBesideAnOpenGapIsReadAsAGap) {
  const ControllerConfig c;
  const FeedbackState s = initial_feedback_state(c, kRod);
  // paracord's diagonal strand: flagged crossed while a third of the face is gap
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.002, 0.5, true});
  EXPECT_NEAR(step.next.advance_m, 0.020 - 0.04 * 0.5, 1e-12);
  EXPECT_FALSE(step.converged);
  EXPECT_NE(step.note.find("read as a gap"), std::string::npos) << step.note;
}

// the paracord on the 17 mm rod (R 19 mm, a = -30 mm): the last turn lay 27 mm on the fixed
// section's side, perception saw rope on the face beyond the hanging section. The paper's
// step, K_Pa q_a (q_a 0.70: +28 mm), carried rod2_rope3's a from -17.7 mm to +10.5, where the
// turn sprang 22 mm forward
TEST(Feedback, ALastTurnThatWentBackRaisesTheAdvanceByHowFarItWentBack) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = c.a_min_m;
  s.q_a_prev = 0.39;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.002, 0.39, true, true, -0.0277});
  EXPECT_NEAR(step.next.advance_m, c.a_min_m + 0.0277, 1e-12);
  EXPECT_FALSE(step.saturated);
  EXPECT_FALSE(step.converged);
  EXPECT_FALSE(step.next.q_a_prev.has_value());
  EXPECT_NE(step.note.find("went back"), std::string::npos) << step.note;
  // a turn laid over the previous one (gap -d) or less far back still moves a by a diameter
  const FeedbackStep small = feedback_step(c, kRod, kRope, s, {0.002, 0.05, true, true, -0.005});
  EXPECT_NEAR(small.next.advance_m, c.a_min_m + kRope, 1e-12);
}

// paracord at R0 (rod1_rope3): q_a 0.933 after 0.929, a gap of ~40 mm that a did not change
TEST(Feedback, ASteadyGapWiderThanHalfTheRopeIsNotALearntAdvance) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.00942;
  s.q_a_prev = 0.929;
  const FeedbackStep wide = feedback_step(c, kRod, kRope, s, {0.005, 0.933, false});
  EXPECT_FALSE(wide.next.advance_stopped);
  EXPECT_FALSE(wide.converged);
  EXPECT_NEAR(wide.next.advance_m, c.a_min_m, 1e-12);  // the law's step, to a's bound
  // steady at most steady_max_q_a (a gap up to half the rope's width) is the paper's rule
  s.q_a_prev = 0.31;
  EXPECT_TRUE(feedback_step(c, kRod, kRope, s, {0.005, 0.30, false}).next.advance_stopped);
  // a yarn variant's 0.369 then 0.347: 3 mm open at the front, 7.9 mm on average, not learnt
  s.q_a_prev = 0.369;
  const FeedbackStep open = feedback_step(c, kRod, kRope, s, {0.005, 0.347, false});
  EXPECT_FALSE(open.next.advance_stopped);
  EXPECT_FALSE(open.converged);
  EXPECT_LT(open.next.advance_m, s.advance_m);
}

// a pinned at its bound with the gap still open (a generated variant: q_a 0.46 then 0.44 at
// a = -30 mm, true gap 5.7 mm) is not a learnt advance
TEST(Feedback, ASteadyWideGapWithTheAdvanceAtItsBoundIsSaturationNotConvergence) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = c.a_min_m;
  s.q_a_prev = 0.46;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.44, false});
  EXPECT_TRUE(step.saturated);
  EXPECT_FALSE(step.converged);
  EXPECT_FALSE(step.next.advance_stopped);
  EXPECT_NE(step.note.find("bound"), std::string::npos) << step.note;
  // inside the bounds the same steady q_a is a gap wider than d/2, and a moves on; a steady
  // q_a up to d/2 there is learnt (the paper's rule)
  s.advance_m = -0.01;
  const FeedbackStep inside = feedback_step(c, kRod, kRope, s, {0.005, 0.44, false});
  EXPECT_FALSE(inside.saturated);
  EXPECT_FALSE(inside.next.advance_stopped);
  s.q_a_prev = 0.30;
  const FeedbackStep learnt = feedback_step(c, kRod, kRope, s, {0.005, 0.29, false});
  EXPECT_FALSE(learnt.saturated);
  EXPECT_TRUE(learnt.next.advance_stopped);
  EXPECT_TRUE(learnt.converged);
}

// variant_6_1 (chenille, d 10 mm, on a 17.5 mm rod): q_a 0.112 then 0.152 at a = -30 mm, a
// measured gap of 1.3 then 1.8 mm (truth 1.2 mm at the front, 0.39 d over the turn)
TEST(Feedback, ASteadyGapUpToHalfTheRopeWithTheAdvanceAtItsBoundIsLearntThere) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, 0.0175);
  s.advance_m = c.a_min_m;
  s.q_a_prev = 0.112;
  const FeedbackStep step = feedback_step(c, 0.0175, 0.010, s, {0.0055, 0.152, false});
  EXPECT_FALSE(step.saturated);
  EXPECT_TRUE(step.next.advance_stopped);
  EXPECT_TRUE(step.converged);
  EXPECT_NEAR(step.next.advance_m, c.a_min_m, 1e-12);
  EXPECT_NE(step.note.find("a learnt at its bound -30 mm"), std::string::npos) << step.note;
  // not steady (the first wrap at the bound): a stays at the bound and the next wrap decides
  s.q_a_prev = 0.419;
  const FeedbackStep first = feedback_step(c, 0.0175, 0.010, s, {0.0055, 0.2, false});
  EXPECT_FALSE(first.saturated);
  EXPECT_FALSE(first.next.advance_stopped);
  EXPECT_NEAR(first.next.advance_m, c.a_min_m, 1e-12);
}

// rod1_rope3 with κ_y 30: a = 20 mm left q_a 0.92, the law's step to -16.8 mm made a turn that
// went back, and its own step (+34.7 mm) went back up to 17.9 mm, where the turn sprang again.
// Here at R = r, the tightest helix: a turn that goes back on a looser one sends R there (below)
TEST(Feedback, ATurnThatWentBackBetweenAGapAndItsAdvanceBisectsTheBracket) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.radius_m = kRod;
  const FeedbackStep gap = feedback_step(c, kRod, kRope, s, {0.002, 0.92, false});
  EXPECT_NEAR(gap.next.advance_m, 0.020 - 0.04 * 0.92, 1e-12);  // the paper's step: no bracket yet
  ASSERT_TRUE(gap.next.advance_open_m.has_value());
  EXPECT_NEAR(*gap.next.advance_open_m, 0.020, 1e-12);
  EXPECT_FALSE(gap.next.advance_back_m.has_value());

  const FeedbackStep back = feedback_step(c, kRod, kRope, gap.next, {0.005, 0.87, true, true});
  ASSERT_TRUE(back.next.advance_back_m.has_value());
  EXPECT_NEAR(*back.next.advance_back_m, 0.020 - 0.04 * 0.92, 1e-12);
  EXPECT_NEAR(back.next.advance_m, 0.5 * (0.020 + 0.020 - 0.04 * 0.92), 1e-12);
  EXPECT_NE(back.note.find("between"), std::string::npos) << back.note;
}

// variant_11_3 (light yarn, r 20.6 mm, R 25.9 mm): 4.4 mm open at a = -15.7 mm, 0.1 mm at
// -16.6 and gone back 14 mm at -17.5; bisecting that cliff took the session 8 wraps. A turn
// that went back on a helix looser than R_min sends R there, and the bracket seen on the loose
// helix goes with it (at R = r the same session's turns went back at -16.6 mm too)
TEST(Feedback, ATurnThatWentBackOnALooseHelixSendsRToItsLowerBoundAndDropsTheBracket) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.030;
  s.advance_open_m = -0.0157;
  const FeedbackStep back = feedback_step(c, kRod, kRope, s, {0.0035, 0.13, true, true, -0.0236});
  EXPECT_NEAR(back.next.radius_m, kRod, 1e-12);
  EXPECT_TRUE(back.next.radius_min_asked);
  EXPECT_FALSE(back.next.advance_open_m || back.next.advance_back_m ||
               back.next.advance_bracket_radius_m);
  EXPECT_NEAR(back.next.advance_m, -0.030 + 0.0236, 1e-12);  // the went-back step, not bisected
  EXPECT_FALSE(back.converged);
  EXPECT_NE(back.note.find("the turn went back at R 31.5 mm: R -> 21 mm"), std::string::npos)
      << back.note;
  // once R_min was asked, a turn that goes back on the R the search laid for it (2 mm above)
  // leaves R to the search and keeps the bracket: it is bisected
  FeedbackState laid = back.next;
  laid.radius_m = kRod + 0.002;
  laid.advance_open_m = 0.010;
  laid.advance_m = -0.010;
  const FeedbackStep again =
      feedback_step(c, kRod, kRope, laid, {0.0035, 0.13, true, true, -0.014});
  EXPECT_NEAR(again.next.radius_m, kRod + 0.002, 1e-12);
  EXPECT_NEAR(again.next.advance_m, 0.5 * (-0.010 + 0.010), 1e-12) << again.note;
  EXPECT_EQ(again.note.find("the turn went back at R"), std::string::npos) << again.note;
}

// the controller at advance a with a bracket (too small, a gap) from earlier wraps at this R
FeedbackState bracketed(const ControllerConfig& c, double a, double back, double open) {
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = a;
  s.advance_back_m = back;
  s.advance_open_m = open;
  return s;
}

TEST(Feedback, TheGapRulesStepStaysInsideTheBracket) {
  const ControllerConfig c;
  const FeedbackState s = bracketed(c, 0.002, -0.015, 0.020);
  // a small step lands inside: the paper's law as it is
  const FeedbackStep small = feedback_step(c, kRod, kRope, s, {0.005, 0.2, false});
  EXPECT_NEAR(small.next.advance_m, 0.002 - 0.04 * 0.2, 1e-12);
  EXPECT_NEAR(*small.next.advance_open_m, 0.002, 1e-12);
  // the law's step to -18 mm passes the too-small -15 mm: the middle of (-15, 2) instead
  const FeedbackStep big = feedback_step(c, kRod, kRope, s, {0.005, 0.5, false});
  EXPECT_NEAR(big.next.advance_m, 0.5 * (-0.015 + 0.002), 1e-12);
  EXPECT_FALSE(big.converged);
}

// variant_1_3 (light yarn, d 6.8 mm) on an AVX-512 host: a = -2.84 mm, 3.3 mm above a = -6.11
// mm, whose turn went back, left a small gap (q_a 0.117, which q_a_zero has counted as none
// since; here a gap of 0.2); the law and the bracket went on bisecting past the fifth wrap
TEST(Feedback, ASmallGapJustAboveAnAdvanceThatWentBackIsLearnt) {
  const ControllerConfig c;
  const double d = 0.0068;
  ASSERT_GT(0.2, c.q_a_zero);
  const FeedbackStep near =
      feedback_step(c, kRod, d, bracketed(c, -0.00284, -0.00611, 0.00042), {0.003, 0.2, false});
  EXPECT_TRUE(near.next.advance_stopped) << near.note;
  EXPECT_NEAR(near.next.advance_m, -0.00284, 1e-12);
  EXPECT_TRUE(near.converged) << near.note;
  // farther above the too-small a than d/2, or a gap wider than half the rope: not yet
  const FeedbackStep far =
      feedback_step(c, kRod, d, bracketed(c, -0.00284, -0.0070, 0.00042), {0.003, 0.2, false});
  EXPECT_FALSE(far.next.advance_stopped) << far.note;
  const FeedbackStep wide =
      feedback_step(c, kRod, d, bracketed(c, -0.00284, -0.00611, 0.00042), {0.003, 0.4, false});
  EXPECT_FALSE(wide.next.advance_stopped) << wide.note;
}

TEST(Feedback, EvidenceAgainstABracketBoundReplacesIt) {
  const ControllerConfig c;
  // an earlier wrap went back at -10 mm; this one, at -20 mm, left a gap
  const FeedbackState s = bracketed(c, -0.020, -0.010, 0.020);
  const FeedbackStep gap = feedback_step(c, kRod, kRope, s, {0.005, 0.15, false});
  EXPECT_FALSE(gap.next.advance_back_m.has_value());
  EXPECT_NEAR(*gap.next.advance_open_m, -0.020, 1e-12);
  EXPECT_NEAR(gap.next.advance_m, -0.020 - 0.04 * 0.15, 1e-12);  // one bound left: the law alone
}

// rod2_rope3: a crossing read as a gap at a = -17.8 mm with R 25.5 mm kept a below it after the
// radial rule had moved R to 19 mm, where every turn at -30 to -21 mm went back
TEST(Feedback, TheBracketIsDroppedWhenTheRadialRuleMovesR) {
  const ControllerConfig c;
  const FeedbackState s = bracketed(c, 0.0, -0.005, 0.020);
  const FeedbackStep moved = feedback_step(c, kRod, kRope, s, {0.020, 0.3, false});  // h 20 mm
  EXPECT_LT(moved.next.radius_m, s.radius_m - kRope);
  // the law's step to -12 mm, outside the bracket, is not bisected: the bracket is another R's
  EXPECT_NEAR(moved.next.advance_m, -0.04 * 0.3, 1e-12);
  ASSERT_TRUE(moved.next.advance_bracket_radius_m.has_value());
  EXPECT_DOUBLE_EQ(*moved.next.advance_bracket_radius_m, s.radius_m);
  const FeedbackState laid = on_radius_used(moved.next, moved.next.radius_m, kRope);
  EXPECT_FALSE(laid.advance_open_m.has_value());
  EXPECT_FALSE(laid.advance_back_m.has_value());
  EXPECT_FALSE(laid.advance_bracket_radius_m.has_value());
  // R moves by 3.5 mm, half a rope diameter: the same helix within a strand, the bracket holds
  const FeedbackStep near = feedback_step(c, kRod, kRope, s, {0.014, 0.3, false});
  EXPECT_NEAR(near.next.radius_m, s.radius_m - 0.0035, 1e-12);
  EXPECT_NEAR(near.next.advance_m, 0.5 * (-0.005 + 0.0), 1e-12);  // -12 mm bisected
  const FeedbackState near_laid = on_radius_used(near.next, near.next.radius_m, kRope);
  EXPECT_TRUE(near_laid.advance_back_m.has_value());
  EXPECT_NEAR(*near_laid.advance_open_m, 0.0, 1e-12);
}

// the right arm's hold 60 mm deep, rod2_rope3 (17 mm rod, d 3.2 mm): a turn sprang at R 20.5 mm,
// R 17 mm was asked, the search climbing in 2 mm steps laid 21 mm, and with the bracket dropped
// each time a swung between -13 and +24.5 mm for 8 wraps
TEST(Feedback, ABracketIsKeptWhenTheSearchLaysTheRItWasSeenAtAgain) {
  const ControllerConfig c;
  constexpr double rod = 0.017, d = 0.0032;
  FeedbackState s = initial_feedback_state(c, rod);
  s.radius_m = 0.0205;
  s.advance_m = 0.0245;
  s.advance_back_m = -0.013;
  const FeedbackStep sprung = feedback_step(c, rod, d, s, {0.004, 0.9, false, false, 0.040});
  ASSERT_TRUE(sprung.sprung) << sprung.note;
  EXPECT_NEAR(sprung.next.radius_m, rod, 1e-12);  // R's lower bound
  EXPECT_NE(sprung.note.find("holds only where R 20.5 mm is laid again"), std::string::npos)
      << sprung.note;
  const FeedbackState again = on_radius_used(sprung.next, 0.021, d);
  EXPECT_DOUBLE_EQ(again.radius_m, 0.021);
  ASSERT_TRUE(again.advance_back_m && again.advance_open_m);
  EXPECT_NEAR(*again.advance_open_m, 0.0245, 1e-12);
  // the next turn goes back at the law's a: a goes to the bracket's middle, where with the bracket
  // dropped it would have stepped forward by how far the turn went back (13 mm)
  const FeedbackStep back = feedback_step(c, rod, d, again, {0.004, 0.6, true, true, -0.013});
  EXPECT_NEAR(back.next.advance_m, 0.5 * (sprung.next.advance_m + 0.0245), 1e-12) << back.note;
  // laid at the R asked instead, or more than half a rope from 20.5 mm, the bracket is gone
  EXPECT_FALSE(on_radius_used(sprung.next, rod, d).advance_open_m.has_value());
  EXPECT_FALSE(on_radius_used(sprung.next, 0.0225, d).advance_open_m.has_value());
}

// rod1_rope3 with κ_y 30: every wrap at a = 40 mm went back and a stayed at its bound
TEST(Feedback, ATurnThatWentBackWithTheAdvanceAtItsUpperBoundIsSaturation) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = c.a_max_m;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.88, true, true});
  EXPECT_TRUE(step.saturated);
  EXPECT_FALSE(step.converged);
  EXPECT_NEAR(step.next.advance_m, c.a_max_m, 1e-12);
  // one below the bound still raises a
  s.advance_m = c.a_max_m - 0.010;
  EXPECT_FALSE(feedback_step(c, kRod, kRope, s, {0.005, 0.88, true, true}).saturated);
}

// rod2_rope1 with the right arm's hold: a asked -30 mm, the spiral's end met the right fingers,
// -25 mm was laid; a gap wider than half the rope that stays there is the arm's limit, not a
// learnt advance
TEST(Feedback, ASteadyWideGapWithTheAdvanceAtTheArmsReachIsSaturation) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.025;
  s.advance_reach_m = -0.025;
  s.q_a_prev = 0.40;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.41, false});
  EXPECT_TRUE(step.saturated);
  EXPECT_TRUE(step.at_reach);
  EXPECT_FALSE(step.converged);
  EXPECT_NE(step.note.find("the arm's reach -25"), std::string::npos) << step.note;
  // a steady gap up to half the rope there is learnt at the reach, as away from it
  s.q_a_prev = 0.20;
  const FeedbackStep learnt = feedback_step(c, kRod, kRope, s, {0.005, 0.21, false});
  EXPECT_FALSE(learnt.saturated);
  EXPECT_TRUE(learnt.next.advance_stopped);
  EXPECT_NE(learnt.note.find("a learnt at the arm's reach -25 mm"), std::string::npos)
      << learnt.note;
  // a reach above zero does not stop a falling
  s.advance_m = 0.015;
  s.advance_reach_m = 0.015;
  s.q_a_prev = 0.40;
  EXPECT_FALSE(feedback_step(c, kRod, kRope, s, {0.005, 0.41, false}).saturated);
}

TEST(Feedback, ATurnThatWentBackWithTheAdvanceAtTheArmsReachAboveZeroIsSaturation) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = 0.015;
  s.advance_reach_m = 0.015;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.88, true, true});
  EXPECT_TRUE(step.saturated);
  EXPECT_TRUE(step.at_reach);
  // a reach below zero does not stop a rising
  s.advance_m = -0.015;
  s.advance_reach_m = -0.015;
  const FeedbackStep rises = feedback_step(c, kRod, kRope, s, {0.005, 0.88, true, true});
  EXPECT_FALSE(rises.saturated);
  EXPECT_GT(rises.next.advance_m, s.advance_m);
}

TEST(Feedback, TheArmsReachIsDroppedWithTheBracketWhenRMoves) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.025;
  s.advance_reach_m = -0.025;
  const FeedbackStep moved =
      feedback_step(c, kRod, kRope, s, {0.020, 0.3, false});  // h 20 mm: R -9.5 mm
  EXPECT_FALSE(on_radius_used(moved.next, moved.next.radius_m, kRope).advance_reach_m);
  const FeedbackStep kept = feedback_step(c, kRod, kRope, s, {0.005, 0.3, false});
  const FeedbackState laid = on_radius_used(kept.next, kept.next.radius_m, kRope);
  ASSERT_TRUE(laid.advance_reach_m.has_value());
  EXPECT_NEAR(*laid.advance_reach_m, -0.025, 1e-12);
}

// the session's next try after a spiral it could not lay: the reach an earlier wrap found when
// it lies between the ask and 0, else one a_unreachable_step toward 0
TEST(Feedback, AnUnreachableAdvanceTriesTheKnownReachThenStepsTowardZero) {
  EXPECT_NEAR(advance_toward_reach(-0.0289, -0.025, 0.005), -0.025, 1e-12);
  EXPECT_NEAR(advance_toward_reach(-0.025, -0.025, 0.005), -0.020, 1e-12);  // the reach failed too
  EXPECT_NEAR(advance_toward_reach(-0.0289, std::nullopt, 0.005), -0.0239, 1e-12);
  EXPECT_NEAR(advance_toward_reach(-0.020, -0.025, 0.005), -0.015, 1e-12);  // the reach lies beyond
  EXPECT_NEAR(advance_toward_reach(0.030, -0.025, 0.005), 0.025, 1e-12);  // on the other side of 0
  EXPECT_NEAR(advance_toward_reach(-0.003, std::nullopt, 0.005), 0.0, 1e-12);
  // the session drops a reach once an a is laid past it
  EXPECT_TRUE(reach_short_of(-0.0289, -0.025));
  EXPECT_FALSE(reach_short_of(-0.025, -0.025));
  EXPECT_FALSE(reach_short_of(-0.020, -0.025));
  EXPECT_FALSE(reach_short_of(0.030, -0.025));
  EXPECT_FALSE(reach_short_of(-0.030, std::nullopt));
}

// rod1_rope3 at R 26.5 mm (1.26 r): a = 20 mm laid the turn 47 mm from the previous one; at R = r
// the same a leaves 6.5 mm (docs/simulation.md's sweep). Stepped down 5 mm, 25 of 30 paracord
// sessions sprang again there.
TEST(Feedback, ATurnFartherOutThanTheAdvanceCanLayItSendsRToItsLowerBound) {
  const ControllerConfig c;
  const double paracord = 0.0032;
  const FeedbackState s = initial_feedback_state(c, kRod);
  const FeedbackStep sprung =
      feedback_step(c, kRod, paracord, s, {0.004, 0.94, false, false, 0.047});
  EXPECT_TRUE(sprung.radial_stop);  // h 4 mm is radially tight: the paper's rule keeps R
  EXPECT_NEAR(sprung.next.radius_m, c.R_min_rod_radii * kRod, 1e-12);  // from R₀ = 31.5 mm
  EXPECT_NEAR(sprung.next.advance_m, 0.020 - 0.04 * 0.94, 1e-12);      // the gap rule still acts
  EXPECT_NE(sprung.note.find("sprang"), std::string::npos) << sprung.note;
  EXPECT_TRUE(sprung.sprung);  // the session unwraps it before the next wrap
  // 2 d beyond the advance is the limit: 26.3 mm at a = 20 mm is a gap the helix laid
  const FeedbackStep laid =
      feedback_step(c, kRod, paracord, s, {0.004, 0.89, false, false, 0.0263});
  EXPECT_NEAR(laid.next.radius_m, s.radius_m, 1e-12);
  EXPECT_FALSE(laid.sprung);
  // at a negative advance the limit is 2 d itself
  FeedbackState low = s;
  low.advance_m = -0.008;
  low.radius_m = kRod + 0.002;
  const FeedbackStep floor =
      feedback_step(c, kRod, paracord, low, {0.004, 0.88, false, false, 0.0236});
  EXPECT_NEAR(floor.next.radius_m, kRod, 1e-12);
  EXPECT_FALSE(floor.converged);
}

TEST(Feedback, AdvanceIsClampedToItsBounds) {
  ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, kRod);
  s.advance_m = -0.025;
  const FeedbackStep step = feedback_step(c, kRod, kRope, s, {0.005, 0.9, false});
  EXPECT_NEAR(step.next.advance_m, c.a_min_m, 1e-12);
}

// variant_1_0: the search laid R 18.8 mm where the feedback had asked 23.8 mm; the bracket seen
// at 23.8 mm (a gap at -13.7 mm) does not hold there. The same R keeps it.
TEST(Feedback, ABracketSeenAtAnotherRThanTheSearchLaidIsDropped) {
  const ControllerConfig c;
  FeedbackState s = initial_feedback_state(c, 0.0159);
  s.radius_m = 0.0238;
  s.advance_open_m = -0.0137;
  s.advance_back_m = -0.0201;
  s.advance_reach_m = -0.025;
  const FeedbackState moved = on_radius_used(s, 0.0188, 0.0069);
  EXPECT_DOUBLE_EQ(moved.radius_m, 0.0188);
  EXPECT_FALSE(moved.advance_open_m);
  EXPECT_FALSE(moved.advance_back_m);
  EXPECT_FALSE(moved.advance_reach_m);
  const FeedbackState same = on_radius_used(s, 0.0238, 0.0069);
  EXPECT_TRUE(same.advance_open_m && same.advance_back_m && same.advance_reach_m);
}

}  // namespace
}  // namespace ropewrap::control
