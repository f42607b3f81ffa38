#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "sas/advisor.h"

namespace sasim::sas {
namespace {

constexpr double kLimit_mps = 13.89;
constexpr double kInf = std::numeric_limits<double>::infinity();

VehicleState view(double t_s, double d_m, double v_mps) {
  VehicleState v;
  v.time_s = t_s;
  v.distance_to_stopline_m = d_m;
  v.speed_mps = v_mps;
  v.speed_limit_mps = kLimit_mps;
  v.max_accel_mps2 = 2.5;
  v.decel_mps2 = 4.5;
  return v;
}

// What the host sees from one approach driven with the advisor in 1 s semi-implicit Euler steps.
struct Approach {
  double crossing_s = kInf;
  std::vector<int> replans_by_step;  // advisor.replans() after each step
  std::vector<double> caps_mps;
};

struct Scenario {
  std::function<Advice(double)> label = [](double) { return Advice::wait; };
  std::function<std::vector<GreenWindow>(double)> greens;
  std::function<double(double)> leader_speed_mps = [](double) { return kInf; };  // car-following bound
};

Approach drive(Advisor& adv, VehicleState v, const Scenario& s, double until_s) {
  Approach out;
  while (v.time_s < until_s) {
    const double cap_mps = adv.step(v, s.label(v.time_s), s.greens(v.time_s), 1.0);
    out.caps_mps.push_back(cap_mps);
    double v_new = std::min({cap_mps, v.speed_mps + v.max_accel_mps2, v.speed_limit_mps, s.leader_speed_mps(v.time_s)});
    v_new = std::max(v_new, v.speed_mps - v.decel_mps2);
    adv.report_driven_speed(v_new);
    out.replans_by_step.push_back(adv.replans());
    const double d_next_m = v.distance_to_stopline_m - v_new;
    if (d_next_m <= 0.0) {
      out.crossing_s = v.time_s + v.distance_to_stopline_m / v_new;
      break;
    }
    v.distance_to_stopline_m = d_next_m;
    v.speed_mps = v_new;
    v.time_s += 1.0;
  }
  return out;
}

Scenario fixed_greens(std::vector<GreenWindow> w) {
  Scenario s;
  s.greens = [w](double) { return w; };
  return s;
}

TEST(SasAdvisor, FreeUnchangedApproachPlansOnceAndArrivesAtGreenStart) {
  for (double d_m : {150.0, 300.0, 500.0}) {
    for (double v_mps : {5.0, 10.0, kLimit_mps}) {
      Advisor adv;
      const Scenario s = fixed_greens({{60.0, 90.0}, {150.0, 180.0}});
      const Approach a = drive(adv, view(0.0, d_m, v_mps), s, 200.0);
      SCOPED_TRACE(testing::Message() << "d=" << d_m << " v=" << v_mps);
      EXPECT_EQ(adv.replans(), 1);
      EXPECT_GE(a.crossing_s, 60.0 - 0.5);
      EXPECT_NEAR(a.crossing_s, 60.0, 0.5);
      for (double c : a.caps_mps) EXPECT_LE(c, kLimit_mps);
    }
  }
}

TEST(SasAdvisor, PassGoesAsFastAsAllowed) {
  Advisor adv;
  Scenario s = fixed_greens({{0.0, 40.0}});
  s.label = [](double) { return Advice::pass; };
  const Approach a = drive(adv, view(0.0, 200.0, 8.0), s, 100.0);
  EXPECT_EQ(adv.replans(), 1);
  ASSERT_NE(adv.plan(), nullptr);
  EXPECT_EQ(adv.plan()->shape, Shape::free_flow);
  for (double c : a.caps_mps) EXPECT_EQ(c, kLimit_mps);
}

TEST(SasAdvisor, ReplansOnLabelChangeOnly) {
  Advisor adv;
  Scenario s = fixed_greens({{70.0, 100.0}});
  // No label, then WAIT (the same advice: no replan), then PASS, then WAIT again.
  s.label = [](double t) {
    if (t < 5.0) return Advice::none;
    if (t < 10.0) return Advice::wait;
    if (t < 15.0) return Advice::pass;
    return Advice::wait;
  };
  const Approach a = drive(adv, view(0.0, 600.0, kLimit_mps), s, 200.0);
  EXPECT_EQ(a.replans_by_step.at(4), 1);
  EXPECT_EQ(a.replans_by_step.at(9), 1);
  EXPECT_EQ(a.replans_by_step.at(10), 2);
  EXPECT_EQ(a.replans_by_step.at(15), 3);
  EXPECT_EQ(adv.replans(), 3);
  EXPECT_NEAR(a.crossing_s, 70.0, 0.5);
}

TEST(SasAdvisor, WindowShiftReplansJitterDoesNot) {
  Advisor adv;
  Scenario s;
  // The predicted start jitters by 0.2 s each step, then moves 4 s later at t = 20.
  s.greens = [](double t) {
    const double jitter_s = (static_cast<int>(t) % 2 == 0) ? 0.2 : -0.2;
    const double start_s = (t < 20.0 ? 60.0 : 64.0) + jitter_s;
    return std::vector<GreenWindow>{{start_s, start_s + 30.0}};
  };
  const Approach a = drive(adv, view(0.0, 500.0, kLimit_mps), s, 200.0);
  EXPECT_EQ(a.replans_by_step.at(19), 1);
  EXPECT_EQ(adv.replans(), 2);
  EXPECT_NEAR(a.crossing_s, 64.0, 0.7);
}

TEST(SasAdvisor, NewGreenEndEstimateAloneDoesNotReplan) {
  Advisor adv;
  Scenario s;
  // Algorithm A revises the end of the green every time it counts a vehicle; the start is known.
  s.greens = [](double t) { return std::vector<GreenWindow>{{60.0, 99.0 + (t < 10.0 ? 0.0 : t < 20.0 ? 5.0 : kInf)}}; };
  const Approach a = drive(adv, view(0.0, 450.0, kLimit_mps), s, 200.0);
  EXPECT_EQ(adv.replans(), 1);
  EXPECT_NEAR(a.crossing_s, 60.0, 0.5);
}

TEST(SasAdvisor, ReplansOnceAfterReleaseFromLeader) {
  Advisor adv;
  Scenario s = fixed_greens({{80.0, 110.0}});
  // A slow leader holds the vehicle at 3 m/s from t = 5 to t = 25, then gets out of the way.
  s.leader_speed_mps = [](double t) { return (t >= 5.0 && t < 25.0) ? 3.0 : kInf; };
  const Approach a = drive(adv, view(0.0, 600.0, 10.0), s, 200.0);
  // Held back: no replans however far the vehicle falls behind its plan.
  EXPECT_EQ(a.replans_by_step.at(24), 1);
  // The first step driven free again (t = 25) is followed by exactly one replan.
  EXPECT_EQ(a.replans_by_step.at(26), 2);
  EXPECT_EQ(adv.replans(), 2);
  EXPECT_GE(a.crossing_s, 80.0 - 0.5);
  EXPECT_NEAR(a.crossing_s, 80.0, 0.5);
}

TEST(SasAdvisor, SmallDisturbanceWithinToleranceDoesNotReplan) {
  Advisor adv;
  Scenario s = fixed_greens({{60.0, 90.0}});
  s.leader_speed_mps = [](double t) { return (t >= 5.0 && t < 6.0) ? 5.0 : kInf; };
  const Approach a = drive(adv, view(0.0, 400.0, 9.0), s, 200.0);
  EXPECT_EQ(adv.replans(), 1);
  EXPECT_NEAR(a.crossing_s, 60.0, 0.5);
}

TEST(SasAdvisor, UnreachableStartPassesInsideWindow) {
  Advisor adv;
  const VehicleState v = view(0.0, 300.0, kLimit_mps);  // earliest arrival about 21.6 s
  const double cap_mps = adv.step(v, Advice::wait, {{10.0, 40.0}, {100.0, 130.0}}, 1.0);
  ASSERT_NE(adv.plan(), nullptr);
  EXPECT_EQ(adv.plan()->shape, Shape::free_flow);
  EXPECT_EQ(cap_mps, kLimit_mps);
}

TEST(SasAdvisor, MissedWindowTargetsNextGreen) {
  Advisor adv;
  const VehicleState v = view(0.0, 300.0, kLimit_mps);
  adv.step(v, Advice::wait, {{5.0, 15.0}, {100.0, 130.0}}, 1.0);
  ASSERT_NE(adv.plan(), nullptr);
  EXPECT_NE(adv.plan()->shape, Shape::free_flow);
  EXPECT_DOUBLE_EQ(adv.plan()->target_s, 100.0);
  EXPECT_EQ(first_reachable_window(v, std::vector<GreenWindow>{{5.0, 15.0}, {100.0, kInf}})->start_s, 100.0);
}

TEST(SasAdvisor, ArrivalMarginDelaysTarget) {
  SasParams p;
  p.arrival_margin_s = 2.0;
  Advisor adv(p);
  adv.step(view(0.0, 300.0, 10.0), Advice::wait, {{60.0, 90.0}}, 1.0);
  ASSERT_NE(adv.plan(), nullptr);
  EXPECT_DOUBLE_EQ(adv.plan()->target_s, 62.0);
}

TEST(SasAdvisor, NoWindowNoAdvice) {
  Advisor adv;
  EXPECT_EQ(adv.step(view(0.0, 300.0, 10.0), Advice::wait, {}, 1.0), kInf);
  EXPECT_EQ(adv.plan(), nullptr);
  EXPECT_EQ(adv.step(view(0.0, -1.0, 10.0), Advice::pass, {{0.0, 10.0}}, 1.0), kInf);
}

TEST(SasAdvisor, StoppedAtLineIsReleasedAtGreen) {
  Advisor adv;
  Scenario s = fixed_greens({{200.0, 230.0}});
  const Approach a = drive(adv, view(0.0, 100.0, kLimit_mps), s, 300.0);
  ASSERT_NE(adv.plan(), nullptr);
  EXPECT_EQ(adv.plan()->shape, Shape::brake_to_stop);
  EXPECT_EQ(adv.replans(), 1);
  // Standing at the line until the green, then driving off.
  EXPECT_EQ(a.caps_mps.at(199), 0.0);
  EXPECT_EQ(a.caps_mps.at(200), kLimit_mps);
  EXPECT_GE(a.crossing_s, 200.0);
  EXPECT_LT(a.crossing_s, 201.5);
}

TEST(SasAdvisor, SameInputsGiveBitIdenticalCaps) {
  Scenario s = fixed_greens({{70.0, 100.0}});
  s.leader_speed_mps = [](double t) { return (t >= 8.0 && t < 18.0) ? 4.0 : kInf; };
  Advisor a1;
  Advisor a2;
  const Approach r1 = drive(a1, view(0.0, 520.0, 12.3), s, 200.0);
  const Approach r2 = drive(a2, view(0.0, 520.0, 12.3), s, 200.0);
  EXPECT_EQ(r1.caps_mps, r2.caps_mps);
  EXPECT_EQ(r1.crossing_s, r2.crossing_s);
}

TEST(SasAdvisor, AdviceNames) {
  EXPECT_STREQ(to_string(Advice::pass), "pass");
  EXPECT_STREQ(to_string(Advice::none), "none");
}

}  // namespace
}  // namespace sasim::sas
