// Gait timing (swing and stance durations, which legs swing when) from passed-in time;
// side-walk modes; starting, stopping and gait changes without jumps; give hand.
#include "hyperdog/controller/gait.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

using test::Driver;

// A swing interval [first, last] of sampled in_swing == true, times in us.
struct Interval {
  uint64_t begin_us, end_us;  // end = last swinging sample + 1 step
};

// Records swing intervals per leg from a 1 kHz run.
struct SwingLog {
  std::array<std::vector<Interval>, kNumLegs> swings;
  std::array<bool, kNumLegs> prev{};
  int max_simultaneous = 0;
  void add(uint64_t t_us, const std::array<bool, kNumLegs>& in_swing, uint64_t period_us) {
    int n = 0;
    for (int i = 0; i < kNumLegs; ++i) {
      n += in_swing[i] ? 1 : 0;
      if (in_swing[i] && !prev[i]) swings[i].push_back({t_us, t_us + period_us});
      if (in_swing[i]) swings[i].back().end_us = t_us + period_us;
      prev[i] = in_swing[i];
    }
    max_simultaneous = std::max(max_simultaneous, n);
  }
};

SwingLog run_gait(Driver& d, int gait_button, int ms) {
  d.start_walking(gait_button);
  SwingLog log;
  for (int i = 0; i < ms; ++i) {
    const uint64_t t = d.t_us;
    d.step_once();
    log.add(t, d.out.in_swing, d.period_us);
  }
  return log;
}

// Full intervals only (drop the first and the last, which may be cut by the window).
void expect_durations(const SwingLog& log, int leg, uint64_t swing_us, uint64_t cycle_us) {
  const auto& s = log.swings[leg];
  ASSERT_GE(s.size(), 3u) << "leg " << leg;
  for (size_t k = 1; k + 1 < s.size(); ++k) {
    EXPECT_EQ(s[k].end_us - s[k].begin_us, swing_us) << "leg " << leg << " swing " << k;
    EXPECT_EQ(s[k + 1].begin_us - s[k].begin_us, cycle_us) << "leg " << leg;
    EXPECT_EQ(s[k + 1].begin_us - s[k].end_us, cycle_us - swing_us) << "stance, leg " << leg;
  }
}

// Swing begin of leg `a` minus that of leg `b`, modulo the cycle.
uint64_t lag_us(const SwingLog& log, int a, int b, uint64_t cycle_us) {
  return (log.swings[a][1].begin_us + cycle_us - log.swings[b][1].begin_us) % cycle_us;
}

TEST(Gait, TrotTiming) {
  Driver d;
  d.pad.axes[kAxisRightY] = 0.4f;
  const SwingLog log = run_gait(d, kButtonB, 5000);
  for (int leg = 0; leg < kNumLegs; ++leg) expect_durations(log, leg, 400000, 800000);
  EXPECT_EQ(lag_us(log, kLegBL, kLegFR, 800000), 0u);       // FR + BL together
  EXPECT_EQ(lag_us(log, kLegBR, kLegFL, 800000), 0u);       // FL + BR together
  EXPECT_EQ(lag_us(log, kLegFL, kLegFR, 800000), 400000u);  // half a cycle later
  EXPECT_EQ(log.max_simultaneous, 2);
}

TEST(Gait, ShortTrotTimingWithFourLegStance) {
  Driver d;
  d.pad.axes[kAxisRightY] = 0.4f;
  const SwingLog log = run_gait(d, kButtonY, 5000);
  for (int leg = 0; leg < kNumLegs; ++leg) expect_durations(log, leg, 200000, 800000);
  EXPECT_EQ(lag_us(log, kLegBL, kLegFR, 800000), 0u);
  EXPECT_EQ(lag_us(log, kLegBR, kLegFL, 800000), 0u);
  EXPECT_EQ(lag_us(log, kLegFL, kLegFR, 800000), 400000u);
  // Four-leg stance of 200 ms between the pairs.
  const Interval fr = log.swings[kLegFR][1];
  for (const Interval& fl : log.swings[kLegFL]) {
    if (fl.begin_us > fr.end_us) {
      EXPECT_EQ(fl.begin_us - fr.end_us, 200000u);
      break;
    }
  }
}

TEST(Gait, WalkTimingOrderAndLean) {
  Driver d;
  d.pad.axes[kAxisRightY] = 0.3f;
  d.start_walking(kButtonX);
  SwingLog log;
  float min_lean_right_swing = 1, max_lean_left_swing = -1;
  for (int i = 0; i < 10000; ++i) {
    const uint64_t t = d.t_us;
    d.step_once();
    log.add(t, d.out.in_swing, d.period_us);
    if (i < 2000) continue;  // after the first cycle
    if (d.out.in_swing[kLegBR] || d.out.in_swing[kLegFR])
      min_lean_right_swing = std::min(min_lean_right_swing, d.out.shift_y_m);
    if (d.out.in_swing[kLegBL] || d.out.in_swing[kLegFL])
      max_lean_left_swing = std::max(max_lean_left_swing, d.out.shift_y_m);
  }
  const uint64_t cycle = 2500000;  // 1.5 s + 2 x 0.5 s lean
  for (int leg = 0; leg < kNumLegs; ++leg) expect_durations(log, leg, 300000, cycle);
  EXPECT_EQ(log.max_simultaneous, 1);
  // Order BR, FR, (lean), BL, FL; a 375 ms slot per leg, 500 ms per lean.
  EXPECT_EQ(lag_us(log, kLegFR, kLegBR, cycle), 375000u);
  EXPECT_EQ(lag_us(log, kLegBL, kLegBR, cycle), 375000u * 2 + 500000u);
  EXPECT_EQ(lag_us(log, kLegFL, kLegBR, cycle), 375000u * 3 + 500000u);
  // The body leans 50 mm toward the side that stays on the ground.
  EXPECT_NEAR(min_lean_right_swing, 0.050f, 1e-4f);
  EXPECT_NEAR(max_lean_left_swing, -0.050f, 1e-4f);
}

// The schedule follows the passed-in time, even with irregular steps and a large time base.
TEST(Gait, TimingFromPassedInTimeWithJitter) {
  const GaitParams p;
  const ControllerParams cp = test::model_params();
  std::array<std::array<float, 2>, kNumLegs> neutral{};
  for (int i = 0; i < kNumLegs; ++i) neutral[i] = {cp.leg[i].hip_pos_body_m[0], cp.leg[i].hip_pos_body_m[1]};
  for (GaitType type : {GaitType::kTrot, GaitType::kWalk, GaitType::kShortTrot}) {
    GaitState s;
    gait_init(s);
    GaitCommand cmd;
    cmd.walk = true;
    cmd.gait_type = type;
    cmd.step_x_m = 0.1f;
    cmd.swing_height_m = 0.04f;
    GaitOutput out;
    const uint64_t t_start = 7777777777777ull;  // ~90 days of run time
    s.last_us = t_start;
    gait_step(p, s, cmd, neutral, t_start, out);
    const GaitSchedule sch = gait_schedule(p, type);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> jitter(100, 3000);
    uint64_t t = t_start;
    int checked = 0;
    while (t < t_start + 3 * static_cast<uint64_t>(sch.cycle_us)) {
      t += jitter(rng);
      gait_step(p, s, cmd, neutral, t, out);
      const uint64_t phase = (t - t_start + sch.start_phase_us) % sch.cycle_us;
      for (int i = 0; i < kNumLegs; ++i) {
        const uint64_t rel = (phase + sch.cycle_us - sch.swing_start_us[i]) % sch.cycle_us;
        EXPECT_EQ(out.in_swing[i], rel < sch.swing_us) << "type " << static_cast<int>(type) << " leg " << i;
      }
      ++checked;
    }
    EXPECT_GT(checked, 1000);
  }
}

// Sideways: all stance paws move the same way in y; turning: tangentially about the centre.
TEST(Gait, SideWalkModes) {
  for (bool rotation : {false, true}) {
    Driver d;
    d.pad.axes[kAxisRightX] = -1.0f / 3.0f;  // step_y = +50 mm
    d.tap(kButtonStart);
    if (rotation) d.tap(kButtonRightStick);
    d.tap(kButtonB);
    d.tap(kButtonBack);
    d.run_ms(1000);
    // Stance paw displacement over 100 ms, per leg.
    std::array<Vec3f, kNumLegs> before{};
    std::array<bool, kNumLegs> stance{};
    for (int i = 0; i < kNumLegs; ++i) {
      before[i] = d.out.paw_target_body_m[i];
      stance[i] = !d.out.in_swing[i];
    }
    d.run_ms(100);
    for (int i = 0; i < kNumLegs; ++i) {
      if (!stance[i] || d.out.in_swing[i]) continue;
      const float dx = d.out.paw_target_body_m[i][0] - before[i][0];
      const float dy = d.out.paw_target_body_m[i][1] - before[i][1];
      // Ground-frame paw point (the body is shifted over it by the gait's shift).
      const Vec3f p = {before[i][0] + d.out.shift_x_m, before[i][1] + d.out.shift_y_m, before[i][2]};
      if (!rotation) {
        EXPECT_LT(dy, -0.005f) << "leg " << i;  // body moves +y, paws -y
        EXPECT_NEAR(dx, 0.0f, 1e-4f);
      } else {
        // CCW body yaw: a fixed paw moves by -w x p = (w p_y, -w p_x) in the body frame.
        EXPECT_GT(dx * p[1], 0.0f) << "leg " << i;
        EXPECT_LT(dy * p[0], 0.0f) << "leg " << i;
        EXPECT_NEAR(dx * p[0] + dy * p[1], 0.0f, 2e-4f);  // tangential
      }
    }
    if (!rotation) {
      EXPECT_NEAR(d.out.vy_mps, 0.05f / 0.4f, 1e-5f);
      EXPECT_FLOAT_EQ(d.out.yaw_rate_radps, 0.0f);
    } else {
      EXPECT_FLOAT_EQ(d.out.vy_mps, 0.0f);
      EXPECT_GT(d.out.yaw_rate_radps, 0.1f);
    }
  }
}

// Start and stop at many moments in every gait: no jump; every swing runs its full time
// (a swinging leg finishes its swing); all paws end down; a gait change goes through a stop.
TEST(Gait, StartStopAndGaitChangeWithoutJumps) {
  const std::array<uint64_t, 4> swing_us = {0, 400000, 300000, 200000};  // by gait type
  for (const bool matching : {false, true}) {
    for (int gait_button : {kButtonA, kButtonB, kButtonX, kButtonY}) {
      ControllerParams p = test::model_params();
      p.gait.touchdown_matching = matching;
      Driver d(p);
      d.pad.axes[kAxisRightY] = 0.4f;   // step x 100 mm
      d.pad.axes[kAxisRightX] = -0.2f;  // step y 30 mm
      d.tap(kButtonStart);
      d.tap(gait_button);
      ControllerOutput prev = d.out;
      float max_jump_m = 0, max_joint_jump_rad = 0;
      SwingLog log;
      bool logging = true;
      const auto watch = [&](const ControllerOutput& o) {
        for (int i = 0; i < kNumLegs; ++i) {
          for (int k = 0; k < 3; ++k) {
            max_jump_m = std::max(max_jump_m, std::fabs(o.paw_target_body_m[i][k] - prev.paw_target_body_m[i][k]));
          }
        }
        for (int c = 0; c < kNumJoints; ++c) {
          max_joint_jump_rad = std::max(max_joint_jump_rad, std::fabs(o.joint_angle_rad[c] - prev.joint_angle_rad[c]));
        }
        if (logging) log.add(d.in.time_us, o.in_swing, d.period_us);
        prev = o;
      };
      // Holds a button over one gamepad message, watching every step.
      const auto press = [&](int button) {
        d.pad.buttons[button] = 1;
        do {
          d.step_once();
          watch(d.out);
        } while (!d.in.gamepad_message);
        d.pad.buttons[button] = 0;
      };
      std::mt19937 rng(gait_button);
      std::uniform_int_distribution<int> walk_ms(310, 3000);  // > toggle debounce
      for (int round = 0; round < 8; ++round) {
        press(kButtonBack);  // walk on
        d.run_ms(walk_ms(rng), watch);
        press(kButtonBack);  // walk off
        d.run_ms(1500, watch);
        for (int i = 0; i < kNumLegs; ++i) {
          EXPECT_FALSE(d.out.in_swing[i]);
          EXPECT_NEAR(d.out.paw_target_body_m[i][2], -d.out.body_pose.height_m, 1e-5f) << "paw not down";
        }
        EXPECT_FALSE(d.out.walking);
      }
      if (gait_button != kButtonA) {
        int swings = 0;
        for (const auto& leg_swings : log.swings) {
          for (const Interval& iv : leg_swings) {
            EXPECT_EQ(iv.end_us - iv.begin_us, swing_us[gait_button]) << "swing cut short";
            ++swings;
          }
        }
        EXPECT_GT(swings, 16);
      }
      // Gait change while walking goes through a stop.
      logging = false;
      d.run_ms(400, watch);
      press(kButtonBack);
      d.run_ms(1000, watch);
      press(gait_button == kButtonX ? kButtonB : kButtonX);
      d.run_ms(4000, watch);
      EXPECT_TRUE(d.out.walking);
      EXPECT_EQ(d.out.gait_type, gait_button == kButtonX ? GaitType::kTrot : GaitType::kWalk);
      // Per 1 ms step: the linear swings move at most 1.5 mm; the matched swing's flight peaks
      // at about 2 m/s (a longer first stride after a stop, in 0.22 s of the walk's 0.3 s
      // swing); a jump would be far more.
      EXPECT_LT(max_jump_m, matching ? 0.0025f : 0.0015f) << "gait button " << gait_button << " matching " << matching;
      EXPECT_LT(max_joint_jump_rad, 0.03f) << "gait button " << gait_button << " matching " << matching;
    }
  }
}

// A matched stance ends at its lift-off point however the stick moves: reversing the stick
// every 650 ms (mid swing and mid stance) keeps every stance paw within half the largest
// stride of its neutral point (a stance integrating on from a swing that landed on the
// other side ends 1.5 strides away).
TEST(Gait, MatchedStanceStaysWithinTheStrideWhenTheStickReverses) {
  ControllerParams p = test::model_params();
  p.gait.touchdown_matching = true;
  Driver d(p);
  d.start_walking(kButtonB);
  float max_step_m = 0.0f, max_stance_m = 0.0f;
  for (int k = 0; k < 30; ++k) {
    d.pad.axes[kAxisRightY] = k % 2 == 0 ? 1.0f : -1.0f;
    for (int i = 0; i < 650; ++i) {
      d.step_once();
      ASSERT_TRUE(d.out.walking);
      max_step_m = std::max(max_step_m, std::fabs(d.out.command.step_x_m));
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!d.out.in_swing[leg]) {
          max_stance_m = std::max(max_stance_m, std::fabs(d.state.gait.leg[leg].offset_m[0]));
        }
      }
    }
  }
  EXPECT_GT(max_step_m, 0.1f);
  EXPECT_LE(max_stance_m, 0.5f * max_step_m + kTouchdownMaxStanceGap_m + 1e-3f);
}

// Climbing touchdowns switch the trot between matched and linear touchdowns while it runs:
// the paws go on from where they are (no jump), and once a cycle has passed no leg is left on
// a matched segment.
TEST(Gait, TouchdownsSwitchedWhileTrottingContinueWithoutJumps) {
  ControllerParams p = test::model_params();
  p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
  p.gait.touchdown_matching = true;
  Driver d(p);
  d.start_walking(kButtonB);
  d.pad.axes[kAxisRightY] = 0.4f;
  d.run_ms(2000);
  for (const bool matching : {false, true, false}) {
    d.params.gait.touchdown_matching = matching;
    std::array<Vec3f, kNumLegs> prev{};
    for (int leg = 0; leg < kNumLegs; ++leg) prev[leg] = d.state.gait.leg[leg].offset_m;
    const std::array<Vec3f, kNumLegs> at_switch = prev;
    std::array<bool, kNumLegs> stance_since_switch{};
    for (int leg = 0; leg < kNumLegs; ++leg) stance_since_switch[leg] = !d.state.gait.leg[leg].in_swing;
    float max_jump_m = 0.0f;
    for (int i = 0; i < 1000; ++i) {
      d.step_once();
      ASSERT_TRUE(d.out.walking);
      // Stance paws keep moving with the body from the switch on (none is frozen).
      for (int leg = 0; leg < kNumLegs; ++leg) {
        stance_since_switch[leg] = stance_since_switch[leg] && !d.state.gait.leg[leg].in_swing;
        if (i == 50 && stance_since_switch[leg]) {
          EXPECT_LT(d.state.gait.leg[leg].offset_m[0], at_switch[leg][0] - 5e-3f) << "leg " << leg << " frozen";
        }
      }
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Vec3f& o = d.state.gait.leg[leg].offset_m;
        for (int a = 0; a < 3; ++a) max_jump_m = std::max(max_jump_m, std::fabs(o[a] - prev[leg][a]));
        prev[leg] = o;
      }
    }
    // At most a swing's speed over one 1 ms step (0.1 m stride in a 0.2 s swing, and the lift).
    EXPECT_LT(max_jump_m, 2e-3f) << "switched to matching " << matching;
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(d.state.gait.leg[leg].matched, matching) << "leg " << leg;
  }
}

// Touchdowns switched to matched late in a linear swing (trotting in place, a slope switch):
// the swing ends as it began, on the path and at the time of a swing never switched, and the
// paw lands on a matched stance. Restarted mid-air, it rose again and came down in what was
// left of the swing.
TEST(Gait, LinearSwingUnderWayWhenTouchdownsTurnMatchedEndsAsItBegan) {
  for (int button : {kButtonB, kButtonY}) {
    SCOPED_TRACE(::testing::Message() << "button " << button);
    ControllerParams p = test::model_params();
    p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
    Driver switched(p), reference(p);
    for (Driver* d : {&switched, &reference}) {
      d->start_walking(button);
      d->pad.axes[kAxisRightY] = 0.4f;
      d->run_ms(2000);
    }
    // On to 70 % of a front-right swing.
    const auto late_in_swing = [](const GaitLegState& l, uint64_t t_us) {
      return l.in_swing && !l.matched && t_us >= l.begin_us + 7 * (l.end_us - l.begin_us) / 10;
    };
    int guard = 0;
    while (!late_in_swing(switched.state.gait.leg[kLegFR], switched.t_us) && guard++ < 2000) {
      switched.step_once();
      reference.step_once();
    }
    ASSERT_TRUE(late_in_swing(switched.state.gait.leg[kLegFR], switched.t_us));
    const uint64_t end_us = switched.state.gait.leg[kLegFR].end_us;
    switched.params.gait.touchdown_matching = true;
    float max_off_path_m = 0.0f;
    while (switched.t_us < end_us) {
      switched.step_once();
      reference.step_once();
      if (!reference.state.gait.leg[kLegFR].in_swing) break;
      ASSERT_TRUE(switched.state.gait.leg[kLegFR].in_swing);
      EXPECT_FALSE(switched.state.gait.leg[kLegFR].matched);
      for (int a = 0; a < 3; ++a) {
        const float off_m =
            std::fabs(switched.state.gait.leg[kLegFR].offset_m[a] - reference.state.gait.leg[kLegFR].offset_m[a]);
        max_off_path_m = std::max(max_off_path_m, off_m);
      }
    }
    EXPECT_LT(max_off_path_m, 1e-6f);
    switched.run_ms(5);
    EXPECT_FALSE(switched.state.gait.leg[kLegFR].in_swing);
    EXPECT_TRUE(switched.state.gait.leg[kLegFR].matched);
  }
}

// Trot balance shift: a trot holds gait.trot_balance_shift x balance_shift_x_m once the shift
// has ramped in, and none without it (the matched classic trot's own share of the shift off).
TEST(Gait, TrotHoldsTheBalanceShiftOnlyWhenSwitchedOn) {
  for (const int button : {kButtonB, kButtonY}) {
    for (float fraction : {0.0f, 0.5f, 1.0f}) {
      SCOPED_TRACE(std::to_string(button) + " " + std::to_string(fraction));
      ControllerParams p = test::model_params();
      p.gait.trot_balance_shift = fraction;
      p.gait.trot_matching_balance_shift = 0.0f;
      p.gait.rest_touchdowns = false;  // trotting in place holds the whole shift
      Driver d(p);
      d.start_walking(button);
      d.run_ms(2000);
      ASSERT_TRUE(d.out.walking);
      ASSERT_NE(p.gait.balance_shift_x_m, 0.0f);
      EXPECT_NEAR(d.out.shift_x_m, fraction * p.gait.balance_shift_x_m, 1e-5f);
      EXPECT_EQ(d.out.shift_y_m, 0.0f);
    }
  }
}

// Swing ease: a linear swing's progress along the stride against its lift (the sine of the
// swing time) is linear in time with gait.swing_ease 0 and a smoothstep with 1: the paw has
// moved less than 8 % of the stride when it has reached half its lift (16.7 % linear), and
// as little before it lands.
TEST(Gait, EasedSwingLiftsBeforeItMovesForward) {
  for (float ease : {0.0f, 1.0f}) {
    SCOPED_TRACE(ease);
    ControllerParams p = test::model_params();
    p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
    p.gait.swing_ease = ease;
    Driver d(p);
    d.start_walking(kButtonB);
    d.pad.axes[kAxisRightY] = 0.6f;
    int checked = 0;
    float worst_at_half_lift = 0.0f;
    for (int i = 0; i < 4000; ++i) {
      d.step_once();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const GaitLegState& l = d.state.gait.leg[leg];
        const float run_m = l.target_m[0] - l.start_m[0];
        if (!l.in_swing || l.matched || std::fabs(run_m) < 0.02f || l.lift_m <= 0.0f) continue;
        const float progress = (l.offset_m[0] - l.start_m[0]) / run_m;
        const float lift = l.offset_m[2] / l.lift_m;
        if (lift > 0.9f) continue;  // the lift's top says little about the time
        const float half = std::asin(std::fmin(std::fmax(lift, 0.0f), 1.0f)) / 3.14159265f;
        const float u = progress < 0.5f ? half : 1.0f - half;
        const float expected = u + ease * (u * u * (3.0f - 2.0f * u) - u);
        EXPECT_NEAR(progress, expected, 0.02f) << "leg " << leg << " lift " << lift;
        if (lift <= 0.5f) worst_at_half_lift = std::fmax(worst_at_half_lift, std::fmin(progress, 1.0f - progress));
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
    if (ease == 1.0f) {
      EXPECT_LT(worst_at_half_lift, 0.08f);
    } else {
      EXPECT_GT(worst_at_half_lift, 0.15f);
    }
  }
}

TEST(Gait, GiveHand) {
  Driver d;
  d.start_walking(kButtonA);  // active, give hand, walk on
  bool lifted_before_shift = false;
  const ControllerParams& p = d.params;
  for (int i = 0; i < 1500; ++i) {
    d.step_once();
    const bool shifted = std::fabs(d.out.shift_y_m - p.gait.give_hand_shift_y_m) < 1e-4f;
    const float fr_z = d.out.paw_target_body_m[kLegFR][2] + d.out.body_pose.height_m;
    if (!shifted && fr_z > 1e-4f) lifted_before_shift = true;
    EXPECT_FALSE(d.out.in_swing[kLegFL] || d.out.in_swing[kLegBR] || d.out.in_swing[kLegBL]);
  }
  EXPECT_FALSE(lifted_before_shift);
  EXPECT_TRUE(d.out.in_swing[kLegFR]);
  EXPECT_NEAR(d.out.paw_target_body_m[kLegFR][2] + d.out.body_pose.height_m, p.gait.give_hand_lift_m, 1e-4f);
  // The paw follows the right stick.
  const float x0 = d.out.paw_target_body_m[kLegFR][0];
  d.pad.axes[kAxisRightY] = 0.4f;  // step x 100 mm -> paw +50 mm
  d.run_ms(1000);
  EXPECT_NEAR(d.out.paw_target_body_m[kLegFR][0] - x0, 0.5f * 0.1f, 1e-4f);
  // Walk off: paw down, body back, stopped.
  d.pad.axes[kAxisRightY] = 0.0f;
  d.tap(kButtonBack);
  d.run_ms(2000);
  EXPECT_FALSE(d.out.in_swing[kLegFR]);
  EXPECT_NEAR(d.out.shift_y_m, 0.0f, 1e-6f);
  EXPECT_NEAR(d.out.paw_target_body_m[kLegFR][2], -d.out.body_pose.height_m, 1e-5f);
}

// Classic-trot touchdowns: matched in the classic trot while the stick's strides are within the
// on stride, kept up to the off stride (hysteresis), never in the other gaits or with the switch off.
TEST(Gait, TheClassicTrotLandsMatchedAtShortStridesWithHysteresis) {
  GaitParams p = test::model_params().gait;
  ASSERT_TRUE(p.trot_matching);
  ASSERT_LT(p.trot_matching_on_stride_m, p.trot_matching_off_stride_m);
  const float on_m = p.trot_matching_on_stride_m, off_m = p.trot_matching_off_stride_m;
  GaitCommand c;
  c.walk = true;
  c.gait_type = GaitType::kTrot;
  EXPECT_TRUE(trot_matching_step(p, c, false));
  c.step_x_m = on_m;
  EXPECT_TRUE(trot_matching_step(p, c, false));
  c.step_x_m = -on_m;
  EXPECT_TRUE(trot_matching_step(p, c, false));
  // Between the two strides the last answer holds.
  c.step_x_m = 0.5f * (on_m + off_m);
  EXPECT_FALSE(trot_matching_step(p, c, false));
  EXPECT_TRUE(trot_matching_step(p, c, true));
  c.step_x_m = off_m;
  EXPECT_TRUE(trot_matching_step(p, c, true));
  c.step_x_m = 1.01f * off_m;
  EXPECT_FALSE(trot_matching_step(p, c, true));
  // The sideways stride counts as well.
  c.step_x_m = 0.0f;
  c.step_y_m = -1.01f * off_m;
  EXPECT_FALSE(trot_matching_step(p, c, true));
  c.step_y_m = 0.5f * on_m;
  EXPECT_TRUE(trot_matching_step(p, c, false));
  // Not in the other gaits, not without a gait, not switched off.
  for (GaitType t : {GaitType::kShortTrot, GaitType::kWalk, GaitType::kGiveHand}) {
    c.gait_type = t;
    EXPECT_FALSE(trot_matching_step(p, c, true));
  }
  c.gait_type = GaitType::kTrot;
  c.walk = false;
  EXPECT_FALSE(trot_matching_step(p, c, true));
  c.walk = true;
  p.trot_matching = false;
  EXPECT_FALSE(trot_matching_step(p, c, true));
}

// Landing matched, the classic trot also holds gait.trot_matching_balance_shift of the balance
// shift and lifts its swings at most gait.trot_matching_swing_height_m; at the long strides
// (linear touchdowns) the shift goes back to the configured one and the swings to the command's
// height. Both off (0): the shift stays 0 and the swings lift to the command.
TEST(Gait, TheMatchedClassicTrotHoldsItsBalanceShiftAndLowerSwings) {
  struct Window {
    float shift_x_m = 0.0f, max_lift_m = 0.0f;
  };
  const auto window = [](Driver& d, int ms) {
    Window w;
    d.run_ms(ms, [&](const ControllerOutput& o) {
      for (int leg = 0; leg < kNumLegs; ++leg)
        w.max_lift_m = std::max(w.max_lift_m, o.paw_target_body_m[leg][2] + o.body_pose.height_m);
      w.shift_x_m = o.shift_x_m;
    });
    return w;
  };
  for (const bool caps : {true, false}) {
    SCOPED_TRACE(caps ? "the matched trot's shift and swing cap" : "both off");
    ControllerParams p = test::model_params();
    ASSERT_EQ(p.gait.trot_balance_shift, 0.0f);
    if (!caps) {
      p.gait.trot_matching_balance_shift = 0.0f;
      p.gait.trot_matching_swing_height_m = 0.0f;
    }
    const float command_lift_m = p.teleop.default_swing_height_m;
    ASSERT_GT(command_lift_m, p.gait.trot_matching_swing_height_m + 0.01f);
    Driver d(p);
    d.start_walking(kButtonB);
    d.pad.axes[kAxisRightY] = 0.4f;  // 100 mm strides: matched
    d.run_ms(3000);
    ASSERT_TRUE(d.out.trot_matched);
    const Window matched = window(d, 1600);
    const float shift_m = caps ? p.gait.trot_matching_balance_shift * p.gait.balance_shift_x_m : 0.0f;
    EXPECT_NEAR(matched.shift_x_m, shift_m, 1e-5f);
    EXPECT_NEAR(matched.max_lift_m, caps ? p.gait.trot_matching_swing_height_m : command_lift_m, 1e-3f);
    d.pad.axes[kAxisRightY] = 1.0f;  // 250 mm strides: linear touchdowns
    d.run_ms(2000);
    ASSERT_FALSE(d.out.trot_matched);
    const Window linear = window(d, 1600);
    EXPECT_NEAR(linear.shift_x_m, 0.0f, 1e-6f);
    EXPECT_NEAR(linear.max_lift_m, command_lift_m, 1e-3f);
  }
}

// Short-swing-trot touchdowns (gait.short_trot_matching): switched on, the short-swing trot lands
// matched and holds the whole balance shift; with eased linear swings configured (they clear a
// riser) or the switch off (the default) it keeps its linear touchdowns and no shift.
TEST(Gait, TheShortSwingTrotLandsMatchedWithTheShiftOnlyWhenSwitchedOnAndNotEased) {
  struct Case {
    const char* name;
    bool on;
    float ease;
    bool matched;
  };
  for (const Case& c : {Case{"on", true, 0.0f, true}, Case{"on, eased swings", true, 1.0f, false},
                        Case{"off (the default)", false, 0.0f, false}}) {
    SCOPED_TRACE(c.name);
    ControllerParams p = test::model_params();
    ASSERT_FALSE(p.gait.short_trot_matching);
    ASSERT_EQ(p.gait.trot_balance_shift, 0.0f);
    p.gait.short_trot_matching = c.on;
    p.gait.swing_ease = c.ease;
    Driver d(p);
    d.start_walking(kButtonY);
    d.pad.axes[kAxisRightY] = 0.4f;
    d.run_ms(3000);
    EXPECT_EQ(d.out.short_trot_matched, c.matched);
    const float shift_m = c.matched ? p.gait.short_trot_matching_balance_shift * p.gait.balance_shift_x_m : 0.0f;
    EXPECT_NEAR(d.out.shift_x_m, shift_m, 1e-5f);
  }
}

// Trotting in place: the stick's strides within gait.rest_max_stride_m for gait.rest_delay_us
// count as rest, in the trots only and only with gait.rest_touchdowns on; a stride ends it at once.
TEST(Gait, RestIsATrotWithTheStickCentredForTheDelay) {
  GaitParams p = test::model_params().gait;
  p.rest_touchdowns = true;
  p.rest_delay_us = 1000000;
  const uint64_t d_us = p.rest_delay_us;
  const auto at_rest_after = [&](const GaitCommand& c, uint64_t t_us) {
    GaitRestState s;
    gait_rest_step(p, s, c, 1000);
    return gait_rest_step(p, s, c, 1000 + t_us);
  };
  GaitCommand c;
  c.walk = true;
  for (GaitType t : {GaitType::kTrot, GaitType::kShortTrot}) {
    c.gait_type = t;
    c.step_x_m = c.step_y_m = 0.0f;
    EXPECT_FALSE(at_rest_after(c, d_us - 1));
    EXPECT_TRUE(at_rest_after(c, d_us));
    c.step_x_m = 0.9f * p.rest_max_stride_m;
    c.step_y_m = -0.9f * p.rest_max_stride_m;
    EXPECT_TRUE(at_rest_after(c, d_us));
    c.step_x_m = 1.1f * p.rest_max_stride_m;
    EXPECT_FALSE(at_rest_after(c, d_us));
    c.step_x_m = 0.0f;
    c.step_y_m = -1.1f * p.rest_max_stride_m;
    EXPECT_FALSE(at_rest_after(c, d_us));
  }
  c.step_x_m = c.step_y_m = 0.0f;
  c.gait_type = GaitType::kWalk;
  EXPECT_FALSE(at_rest_after(c, d_us));
  c.gait_type = GaitType::kGiveHand;
  EXPECT_FALSE(at_rest_after(c, d_us));
  c.gait_type = GaitType::kTrot;
  c.walk = false;
  EXPECT_FALSE(at_rest_after(c, d_us));
  c.walk = true;

  // A stride ends it at once, and the delay starts again once the stick is centred.
  GaitRestState s;
  EXPECT_FALSE(gait_rest_step(p, s, c, 0));
  EXPECT_TRUE(gait_rest_step(p, s, c, d_us));
  GaitCommand moving = c;
  moving.step_x_m = 0.05f;
  EXPECT_FALSE(gait_rest_step(p, s, moving, d_us + 1));
  EXPECT_FALSE(gait_rest_step(p, s, c, d_us + 2));
  EXPECT_TRUE(gait_rest_step(p, s, c, 2 * d_us + 2));
  p.rest_touchdowns = false;
  EXPECT_FALSE(at_rest_after(c, d_us));
  p.rest_touchdowns = true;

  // At rest: matched touchdowns with the rest settle (its fraction of each trot's swing: 150 of
  // the trot's 400 ms, 75 of the short-swing trot's 200 ms), at least the rest balance shift.
  p.trot_balance_shift = 0.25f;
  for (GaitType t : {GaitType::kTrot, GaitType::kShortTrot}) {
    const GaitParams r = rest_gait_params(p, t);
    EXPECT_TRUE(r.touchdown_matching);
    const uint32_t swing_us = t == GaitType::kTrot ? p.trot_swing_us : p.short_trot_swing_us;
    EXPECT_EQ(r.touchdown_settle_us, static_cast<uint32_t>(p.rest_settle * static_cast<float>(swing_us) + 0.5f));
    EXPECT_EQ(r.trot_balance_shift, p.rest_balance_shift);
  }
  EXPECT_EQ(rest_gait_params(p, GaitType::kTrot).touchdown_settle_us, 150000u);
  EXPECT_EQ(rest_gait_params(p, GaitType::kShortTrot).touchdown_settle_us, 75000u);
  p.rest_balance_shift = 0.1f;
  EXPECT_EQ(rest_gait_params(p, GaitType::kTrot).trot_balance_shift, 0.25f);
}

// Trotting in place through the controller, both trots: with the stick centred the swings are
// matched with the rest settle (its fraction of the swing) once the rest delay is over and the
// body holds the whole balance shift; with a stride the configured linear touchdowns and no shift come back, and with
// gait.rest_touchdowns off the trot in place is the linear one without a shift.
TEST(Gait, TrotInPlaceLandsSlowlyWithTheCentreOfMassOnTheDiagonal) {
  for (int button : {kButtonB, kButtonY}) {
    for (bool rest : {true, false}) {
      SCOPED_TRACE(::testing::Message() << "button " << button << " rest " << rest);
      ControllerParams p = test::model_params();
      p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
      p.gait.rest_touchdowns = rest;
      Driver d(p);
      d.start_walking(button);
      d.run_ms(static_cast<int>(p.gait.rest_delay_us / 1000));
      bool swung = false, all_matched = true, any_matched = false;
      uint32_t settle_us = 0;
      d.run_ms(2000, [&](const ControllerOutput&) {
        for (const GaitLegState& l : d.state.gait.leg) {
          if (!l.in_swing) continue;
          swung = true;
          all_matched = all_matched && l.matched;
          any_matched = any_matched || l.matched;
          settle_us = std::max(settle_us, l.settle_us);
        }
      });
      ASSERT_TRUE(d.out.walking);
      ASSERT_TRUE(swung);
      ASSERT_NE(p.gait.balance_shift_x_m, 0.0f);
      const GaitSchedule sch = gait_schedule(p.gait, d.state.gait.gait_type);
      if (rest) {
        EXPECT_NEAR(d.out.shift_x_m, p.gait.balance_shift_x_m, 1e-5f);
        EXPECT_EQ(settle_us, static_cast<uint32_t>(p.gait.rest_settle * static_cast<float>(sch.swing_us) + 0.5f));
        EXPECT_TRUE(all_matched);
      } else {
        EXPECT_EQ(d.out.shift_x_m, 0.0f);
        EXPECT_FALSE(any_matched);
      }
      // A stride: the linear touchdowns and the trots' own shift (none) come back.
      d.pad.axes[kAxisRightY] = 0.6f;
      d.run_ms(2000);
      EXPECT_EQ(d.out.shift_x_m, 0.0f);
      for (const GaitLegState& l : d.state.gait.leg) EXPECT_FALSE(l.matched && l.in_swing);
    }
  }
}

}  // namespace
}  // namespace hyperdog::controller
