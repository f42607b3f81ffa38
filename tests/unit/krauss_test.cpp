#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/krauss.h"

namespace sasim::sim {
namespace {

// The vType of the SUMO reference cases: default passenger car without dawdling.
KraussParams sumo_default() {
  KraussParams p;
  p.max_accel_mps2 = 2.6;
  p.decel_mps2 = 4.5;
  p.emergency_decel_mps2 = 9.0;
  p.apparent_decel_mps2 = 4.5;
  p.sigma = 0.5;
  p.tau_s = 1.0;
  p.max_speed_mps = 55.56;
  return p;
}

constexpr double kDt = 1.0;

// --------------------------------------------------------------------------- SUMO's numbers

TEST(Krauss, BrakeGapMatchesSumo) {
  // brakeGapEuler(13.89, 4.5, 0) = 14.67 m: three whole braking steps (13.89 - 4.5 k).
  EXPECT_NEAR(brake_gap_m(13.89, 4.5, 0.0, kDt), 14.67, 1e-2);
  EXPECT_NEAR(brake_gap_m(13.89, 4.5, 0.0, kDt), 3 * 13.89 - 4.5 * 6, 1e-12);
  // The headway adds v * tau of travel.
  EXPECT_NEAR(brake_gap_m(13.89, 4.5, 1.0, kDt), 14.67 + 13.89, 1e-9);
  // Below one step's worth of braking there is no whole braking step.
  EXPECT_EQ(brake_gap_m(4.0, 4.5, 0.0, kDt), 0.0);
  EXPECT_EQ(brake_gap_m(0.0, 4.5, 1.0, kDt), 0.0);
}

TEST(Krauss, MaxSafeStopSpeedMatchesSumoYellowStop) {
  // Yellow onset 25.31 m before the line: SUMO's next speed was 12.603000 (fcd, precision 6)
  // = maximumSafeStopSpeedEuler(24.31, 4.5, 1).
  EXPECT_NEAR(max_safe_stop_speed_mps(24.31, 4.5, 1.0, kDt), 12.603, 1e-6);
  // n = 2 braking steps, remainder (24.309 - 13.5) / 3 spread over them and the headway.
  EXPECT_NEAR(max_safe_stop_speed_mps(24.31, 4.5, 1.0, kDt), 9.0 + (24.31 - 0.001 - 13.5) / 3.0, 1e-12);
}

TEST(Krauss, MaxSafeStopSpeedIsZeroWithinTheSlack) {
  // g = gap - NUMERICAL_EPS < 0: stand still.
  EXPECT_EQ(max_safe_stop_speed_mps(0.0, 4.5, 1.0, kDt), 0.0);
  EXPECT_EQ(max_safe_stop_speed_mps(0.0009, 4.5, 1.0, kDt), 0.0);
  EXPECT_EQ(max_safe_stop_speed_mps(-3.0, 4.5, 1.0, kDt), 0.0);
}

TEST(Krauss, RedOnsetEmergencyStopMatchesSumo) {
  // Red onset 11.42 m before the line at 13.89 m/s: SUMO went to 7.459500 (decel 6.43), the
  // stop speed for the 10.42 m left before the 1 m stop-line gap.
  const KraussParams p = sumo_default();
  EXPECT_NEAR(stop_speed_mps(p, 13.89, 10.42, kDt), 7.4595, 1e-6);
  // More than comfortable braking but within the emergency deceleration.
  const double decel = 13.89 - stop_speed_mps(p, 13.89, 10.42, kDt);
  EXPECT_GT(decel, p.decel_mps2);
  EXPECT_LE(decel, p.emergency_decel_mps2);
  // finalize_speed lets the vehicle brake that hard because the safe speed demands it.
  const double v = finalize_speed_mps(p, 13.89, stop_speed_mps(p, 13.89, 10.42, kDt), 13.89, 0.0, kDt);
  EXPECT_NEAR(v, 7.4595, 1e-6);
}

TEST(Krauss, StopSpeedUsesTheStepNotTauAsHeadway) {
  KraussParams p = sumo_default();
  p.tau_s = 2.0;
  // tau does not enter stopSpeed: same value as with tau = 1.
  EXPECT_NEAR(stop_speed_mps(p, 13.89, 10.42, kDt), 7.4595, 1e-6);
  // ... but it does enter the follow speed.
  EXPECT_LT(follow_speed_mps(p, 13.89, 10.42, 0.0, 4.5, kDt),
            follow_speed_mps(sumo_default(), 13.89, 10.42, 0.0, 4.5, kDt));
}

TEST(Krauss, StopSpeedIsCappedByAcceleration) {
  const KraussParams p = sumo_default();
  // Far from any obstacle only the acceleration bound remains.
  EXPECT_DOUBLE_EQ(stop_speed_mps(p, 5.0, 1000.0, kDt), 5.0 + 2.6);
}

TEST(Krauss, FollowingAStandingLeaderEqualsStoppingWithTau) {
  // A standing leader has no braking distance: followSpeed = maximumSafeStopSpeed(gap, tau).
  const KraussParams p = sumo_default();
  EXPECT_NEAR(follow_speed_mps(p, 13.89, 24.31, 0.0, 4.5, kDt), 12.603, 1e-6);
}

TEST(Krauss, EmergencyDecelerationCases) {
  const KraussParams p = sumo_default();
  // b1 = v^2 / 2 / (gap + v_pred^2 / 2 / predDecel) when it does not exceed predDecel.
  EXPECT_NEAR(emergency_decel_needed_mps2(p, 20.0, 10.0, 5.0, 4.5, kDt), 0.5 * 100.0 / (20.0 + 0.5 * 25.0 / 4.5),
              1e-12);
  // Otherwise b2 = (v^2 - v_pred^2) / 2 / gap.
  EXPECT_NEAR(emergency_decel_needed_mps2(p, 2.0, 13.0, 1.0, 4.5, kDt), 0.5 * (169.0 - 1.0) / 2.0, 1e-12);
  // No gap left: the full emergency step (SUMO's negative sentinel).
  EXPECT_EQ(emergency_decel_needed_mps2(p, 0.0, 13.0, 1.0, 4.5, kDt), -9.0);
}

// --------------------------------------------------------------------------- invariants

// SUMO's own car-following tests sweep ego and leader speeds: with enough room to brake
// comfortably behind a leader, the model must never ask for more than decel.
TEST(Krauss, FollowSpeedAtAGenerousGapNeverBrakesHarderThanDecel) {
  const KraussParams p = sumo_default();
  int checked = 0;
  for (double v = 0.0; v <= 15.0 + 1e-9; v += 0.25) {
    for (double u = 0.0; u <= 25.0 + 1e-9; u += 0.25) {
      // Room for a full stop from v with a one-step reaction, whatever the leader does.
      const double gap = brake_gap_m(v, p.decel_mps2, p.tau_s, kDt) + v * kDt + 1.0;
      const double f = follow_speed_mps(p, v, gap, u, p.apparent_decel_mps2, kDt);
      ASSERT_GE(f, std::max(0.0, v - p.decel_mps2 * kDt) - 1e-9) << "v=" << v << " u=" << u << " gap=" << gap;
      ASSERT_LE(f, v + p.max_accel_mps2 * kDt + 1e-12) << "v=" << v << " u=" << u;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 61 * 101);
}

// More room or a faster leader never lowers the follow speed. A gap of exactly 0 is left out:
// there SUMO's calculateEmergencyDeceleration returns its negative sentinel
// (-emergencyDecel * dt), which the correction clamps to decel, so bumper-to-minGap SUMO brakes
// only comfortably; the simulator reproduces that quirk (see the next test).
TEST(Krauss, FollowSpeedIsMonotoneInGapAndLeaderSpeed) {
  const KraussParams p = sumo_default();
  for (double v = 0.0; v <= 15.0; v += 1.0) {
    double prev = -1.0;
    for (double gap = 0.25; gap <= 100.0; gap += 0.25) {
      const double f = follow_speed_mps(p, v, gap, 5.0, 4.5, kDt);
      ASSERT_GE(f, prev - 1e-12) << "v=" << v << " gap=" << gap;
      ASSERT_GE(f, 0.0);
      prev = f;
    }
    prev = -1.0;
    for (double u = 0.0; u <= 25.0; u += 0.5) {
      const double f = follow_speed_mps(p, v, 10.0, u, 4.5, kDt);
      ASSERT_GE(f, prev - 1e-12) << "v=" << v << " u=" << u;
      prev = f;
    }
  }
}

TEST(Krauss, ZeroGapUsesSumosEmergencySentinel) {
  // v = 6 behind a leader at 5 with no gap: maximumSafeStopSpeed gives 0.499, the emergency
  // estimate is the sentinel -9, so safeDecel = max(1.2 * -9, decel) = 4.5 and x = 6 - 4.5.
  const KraussParams p = sumo_default();
  EXPECT_NEAR(max_safe_follow_speed_mps(p, 0.0, 6.0, 5.0, 4.5, kDt), 1.5, 1e-12);
  // With a little room the b2 branch applies and the vehicle brakes to the stop speed.
  EXPECT_NEAR(max_safe_follow_speed_mps(p, 0.5, 6.0, 5.0, 4.5, kDt), 0.999, 1e-9);
}

TEST(Krauss, SafeStopSpeedStopsWithinTheGap) {
  // Driving v this step and then braking decel per step must fit in the gap (Euler update,
  // the position advances by the new speed).
  for (double gap = 0.0; gap <= 200.0; gap += 0.37) {
    const double v = max_safe_stop_speed_mps(gap, 4.5, 1.0, kDt);
    double travelled = 0.0;
    for (double s = v; s > 0.0; s -= 4.5) travelled += s * kDt;
    ASSERT_LE(travelled, gap + 1e-9) << "gap=" << gap << " v=" << v;
  }
}

TEST(Krauss, DawdleNeverNegativeNeverAboveInput) {
  const KraussParams p = sumo_default();
  for (double v = 0.0; v <= 20.0; v += 0.1) {
    for (double r = 0.0; r < 1.0; r += 0.05) {
      const double d = dawdle_mps(p, v, r, kDt);
      ASSERT_GE(d, 0.0) << "v=" << v << " r=" << r;
      ASSERT_LE(d, v) << "v=" << v << " r=" << r;
      // At most sigma * accel lost per step (sigma * v when slower than accel).
      ASSERT_GE(d, v - p.sigma * std::min(v, p.max_accel_mps2) - 1e-12);
    }
    EXPECT_EQ(dawdle_mps(p, v, 0.0, kDt), v);
  }
  KraussParams calm = p;
  calm.sigma = 0.0;
  EXPECT_EQ(dawdle_mps(calm, 7.3, 0.999, kDt), 7.3);
}

TEST(Krauss, DawdleBranchesAtAccel) {
  const KraussParams p = sumo_default();
  // Below accel the loss is a share of the speed itself, above it a share of accel.
  EXPECT_NEAR(dawdle_mps(p, 2.0, 0.5, kDt), 2.0 - 0.5 * 2.0 * 0.5, 1e-12);
  EXPECT_NEAR(dawdle_mps(p, 10.0, 0.5, kDt), 10.0 - 0.5 * 2.6 * 0.5, 1e-12);
}

TEST(Krauss, FinalizeSpeedStaysWithinEmergencyBrakingAndAcceleration) {
  const KraussParams p = sumo_default();
  for (double v = 0.0; v <= 20.0; v += 0.5) {
    for (double safe = 0.0; safe <= 30.0; safe += 0.75) {
      for (double r : {0.0, 0.3, 0.999}) {
        const double f = finalize_speed_mps(p, v, safe, 13.89, r, kDt);
        ASSERT_GE(f, std::max(v - p.emergency_decel_mps2 * kDt, 0.0) - 1e-12) << "v=" << v << " safe=" << safe;
        ASSERT_LE(f, v + p.max_accel_mps2 * kDt + 1e-12) << "v=" << v << " safe=" << safe;
        // Never above the lane limit from below it, nor above the safe speed unless braking to
        // it would exceed the comfortable rate.
        if (v <= 13.89) {
          ASSERT_LE(f, 13.89 + 1e-12);
        }
        if (safe >= v - p.decel_mps2 * kDt) {
          ASSERT_LE(f, safe + 1e-12) << "v=" << v << " safe=" << safe;
        }
      }
    }
  }
}

TEST(Krauss, SpeedBoundsAllowEmergencyBrakingOnlyWhenNeeded) {
  const KraussParams p = sumo_default();
  // A safe speed above the comfortable minimum keeps the lower bound at v - decel.
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 8.0, 13.89, kDt).min_mps, 10.0 - 4.5);
  // A safe speed below it lowers the bound to the safe speed ...
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 3.0, 13.89, kDt).min_mps, 3.0);
  // ... but never below emergency braking.
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 0.0, 13.89, kDt).min_mps, 1.0);
  // The upper bound is the least of lane limit, acceleration and safe speed.
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 30.0, 11.0, kDt).max_mps, 11.0);
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 30.0, 30.0, kDt).max_mps, 12.6);
  EXPECT_DOUBLE_EQ(speed_bounds(p, 10.0, 9.0, 30.0, kDt).max_mps, 9.0);
}

TEST(Krauss, FreeSpeedReachesTheTargetAtTheDistance) {
  // Far enough away the vehicle may be faster than the target and still slow down in time;
  // within one step of travel it must already drive the target speed.
  EXPECT_DOUBLE_EQ(free_speed_mps(4.5, 5.0, 10.0, false, kDt), 10.0);
  const double far = free_speed_mps(4.5, 100.0, 10.0, false, kDt);
  EXPECT_GT(far, 10.0);
  EXPECT_GT(free_speed_mps(4.5, 200.0, 10.0, false, kDt), far);
}

}  // namespace
}  // namespace sasim::sim
