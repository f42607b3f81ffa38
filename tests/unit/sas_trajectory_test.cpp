#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "sas/trajectory.h"
#include "sim/fuel.h"

namespace sasim::sas {
namespace {

constexpr double kLimit_mps = 13.89;
constexpr double kT0_s = 1000.0;

VehicleState view(double d_m, double v_mps, double accel_mps2 = 2.5) {
  VehicleState v;
  v.time_s = kT0_s;
  v.distance_to_stopline_m = d_m;
  v.speed_mps = v_mps;
  v.speed_limit_mps = kLimit_mps;
  v.max_accel_mps2 = accel_mps2;
  v.decel_mps2 = 4.5;
  return v;
}

// Outcome of driving a plan's cap in a host with 1 s semi-implicit Euler steps and no leader.
struct HostRun {
  double crossing_s = std::numeric_limits<double>::infinity();  // interpolated stop-line crossing
  double max_speed_mps = 0.0;
  double worst_brake_excess_mps = 0.0;  // how much harder than decel*dt the cap asked to brake
  double final_distance_m = 0.0;        // distance to the line when the run ended
};

HostRun drive(const Trajectory& plan, VehicleState v, double until_s, double dt_s = 1.0) {
  HostRun run;
  while (v.time_s < until_s) {
    const double cap_mps = speed_cap_mps(plan, v, dt_s);
    double v_new = std::min({cap_mps, v.speed_mps + v.max_accel_mps2 * dt_s, v.speed_limit_mps});
    run.worst_brake_excess_mps = std::max(run.worst_brake_excess_mps, (v.speed_mps - v.decel_mps2 * dt_s) - v_new);
    v_new = std::max(v_new, v.speed_mps - v.decel_mps2 * dt_s);
    run.max_speed_mps = std::max(run.max_speed_mps, v_new);
    const double d_next_m = v.distance_to_stopline_m - v_new * dt_s;
    // Standing exactly on the line is not crossing it; driving past it is.
    if (d_next_m < -1e-9 && !std::isfinite(run.crossing_s)) {
      run.crossing_s = v.time_s + v.distance_to_stopline_m / v_new;
    }
    v.distance_to_stopline_m = d_next_m;
    v.speed_mps = v_new;
    v.time_s += dt_s;
    if (std::isfinite(run.crossing_s)) break;
  }
  run.final_distance_m = v.distance_to_stopline_m;
  return run;
}

// Arrival of "reach the slowest allowed cruise as fast as possible, then hold it": the latest a
// cruise shape can arrive, derived independently of the planner.
double slowest_cruise_arrival_s(const VehicleState& v, const SasParams& p) {
  const double vl_mps = p.min_cruise_speed_mps;
  const double rate_mps2 = v.speed_mps > vl_mps ? v.decel_mps2 : v.max_accel_mps2;
  const double t1_s = std::abs(v.speed_mps - vl_mps) / rate_mps2;
  const double d1_m = 0.5 * (v.speed_mps + vl_mps) * t1_s;
  if (d1_m >= v.distance_to_stopline_m) return -std::numeric_limits<double>::infinity();
  return v.time_s + t1_s + (v.distance_to_stopline_m - d1_m) / vl_mps;
}

const double kDistances_m[] = {100, 150, 200, 300, 400, 500, 600};
const double kSpeeds_mps[] = {0.0, 2.0, 5.0, 8.0, 11.0, kLimit_mps};
const double kExtras_s[] = {0.5, 2.0, 5.0, 10.0, 20.0, 35.0, 60.0};

TEST(SasTrajectory, FreeFlowArrivalMatchesAnalyticFormula) {
  for (double a_mps2 : {2.0, 2.5, 3.5}) {
    for (double d_m : kDistances_m) {
      for (double v_mps : kSpeeds_mps) {
        const Trajectory t = plan_free_flow(view(d_m, v_mps, a_mps2));
        ASSERT_EQ(t.shape, Shape::free_flow);
        // Accelerate to SL over (SL^2 - v^2)/(2a), cruise the rest (the paper's T_travel).
        const double acc_m = (kLimit_mps * kLimit_mps - v_mps * v_mps) / (2 * a_mps2);
        const double expected_s = (kLimit_mps - v_mps) / a_mps2 + (d_m - acc_m) / kLimit_mps;
        EXPECT_NEAR(t.arrival_s - kT0_s, expected_s, 1e-9) << d_m << " " << v_mps;
      }
    }
  }
  // Too short to reach the limit: d = v t + a t^2 / 2.
  const Trajectory t = plan_free_flow(view(20.0, 2.0));
  EXPECT_NEAR(t.arrival_s - kT0_s, (-2.0 + std::sqrt(4.0 + 2 * 2.5 * 20.0)) / 2.5, 1e-9);
  EXPECT_NEAR(t.distance_travelled_m(t.arrival_s), 20.0, 1e-9);
}

TEST(SasTrajectory, TrackedCapReachesLineAtTargetWithinLimits) {
  const SasParams p;
  std::map<Shape, int> seen;
  for (double a_mps2 : {2.0, 2.5, 3.5}) {
    for (double d_m : kDistances_m) {
      for (double v_mps : kSpeeds_mps) {
        const VehicleState v = view(d_m, v_mps, a_mps2);
        const double earliest_s = plan_free_flow(v).arrival_s;
        for (double extra_s : kExtras_s) {
          const double target_s = earliest_s + extra_s;
          const Trajectory plan = plan_arrival_at(v, target_s, p);
          ++seen[plan.shape];
          if (plan.shape == Shape::brake_to_stop) continue;  // covered by its own test
          EXPECT_NEAR(plan.arrival_s, target_s, 1e-6);
          const HostRun run = drive(plan, v, target_s + 30.0);
          SCOPED_TRACE(testing::Message() << "a=" << a_mps2 << " d=" << d_m << " v=" << v_mps << " extra=" << extra_s
                                          << " shape=" << to_string(plan.shape));
          EXPECT_NEAR(run.crossing_s, target_s, 0.5);
          EXPECT_LE(run.max_speed_mps, kLimit_mps + 1e-12);
          EXPECT_LE(run.worst_brake_excess_mps, 1e-9);
        }
      }
    }
  }
  EXPECT_GT(seen[Shape::accelerate_cruise], 0);
  EXPECT_GT(seen[Shape::glide_cruise], 0);
  EXPECT_GT(seen[Shape::brake_cruise], 0);
}

TEST(SasTrajectory, AccelerateCruiseFromLowSpeed) {
  const VehicleState v = view(300.0, 2.0);
  const double target_s = plan_free_flow(v).arrival_s + 10.0;
  const Trajectory t = plan_arrival_at(v, target_s);
  ASSERT_EQ(t.shape, Shape::accelerate_cruise);
  EXPECT_DOUBLE_EQ(t.rate_mps2, 2.5);
  EXPECT_GT(t.v_cruise_mps, 2.0);
  EXPECT_LT(t.v_cruise_mps, kLimit_mps);
  EXPECT_NEAR(t.t_switch_s - kT0_s, (t.v_cruise_mps - 2.0) / 2.5, 1e-12);
  EXPECT_NEAR(t.distance_travelled_m(target_s), 300.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.speed_mps(target_s), t.v_cruise_mps);
}

TEST(SasTrajectory, GlideChosenWheneverFeasibleBrakeOnlyWhenNeeded) {
  const SasParams p;  // the paper's order
  int glides = 0;
  int brakes = 0;
  for (double d_m : kDistances_m) {
    for (double v_mps : kSpeeds_mps) {
      const VehicleState v = view(d_m, v_mps);
      for (double extra_s : kExtras_s) {
        const double target_s = plan_free_flow(v).arrival_s + extra_s;
        const std::vector<Trajectory> options = feasible_arrivals_at(v, target_s, p);
        auto has = [&](Shape s) {
          return std::any_of(options.begin(), options.end(), [&](const Trajectory& t) { return t.shape == s; });
        };
        const Trajectory t = plan_arrival_at(v, target_s, p);
        SCOPED_TRACE(testing::Message() << "d=" << d_m << " v=" << v_mps << " extra=" << extra_s);
        if (has(Shape::glide_cruise)) {
          EXPECT_EQ(t.shape, Shape::glide_cruise);
          ++glides;
        }
        if (t.shape == Shape::brake_cruise) {
          EXPECT_FALSE(has(Shape::glide_cruise));
          EXPECT_FALSE(has(Shape::accelerate_cruise));
          EXPECT_GT(-t.rate_mps2, p.glide_decel_mps2);
          EXPECT_LE(-t.rate_mps2, v.decel_mps2);
          ++brakes;
        }
        if (t.shape == Shape::brake_to_stop) {
          // Required: even the slowest allowed cruise would reach the line before the target.
          EXPECT_TRUE(options.empty());
          EXPECT_LT(slowest_cruise_arrival_s(v, p), target_s);
        }
      }
    }
  }
  EXPECT_GT(glides, 0);
  EXPECT_GT(brakes, 0);
}

TEST(SasTrajectory, Hbefa3PricesMildBrakingBelowEngineOffGlide) {
  // The glide at 0.15 m/s^2 is milder than HBEFA3's coasting deceleration (about 0.29 m/s^2 at 50 km/h),
  // so the model still burns fuel while gliding; braking just past the coasting deceleration burns none.
  // Hence the fuel model does not by itself prefer the glide, and paper_order is a named reading.
  const VehicleState v = view(300.0, kLimit_mps);
  const double target_s = plan_free_flow(v).arrival_s + 3.0;
  SasParams p;
  p.shape_choice = ShapeChoice::least_fuel;
  const std::vector<Trajectory> options = feasible_arrivals_at(v, target_s, p);
  const auto glide =
      std::find_if(options.begin(), options.end(), [](const Trajectory& t) { return t.shape == Shape::glide_cruise; });
  ASSERT_NE(glide, options.end());
  const Trajectory cheapest = plan_arrival_at(v, target_s, p);
  EXPECT_EQ(cheapest.shape, Shape::brake_cruise);
  EXPECT_LT(cheapest.fuel_mg, glide->fuel_mg);
  EXPECT_NEAR(-cheapest.rate_mps2, -sim::coasting_decel_mps2(kLimit_mps), 0.01);
  EXPECT_EQ(sim::fuel_rate_mgps(kLimit_mps - 0.5, cheapest.rate_mps2), 0.0);
  EXPECT_GT(sim::fuel_rate_mgps(kLimit_mps - 1.0, -p.glide_decel_mps2), 0.0);
}

TEST(SasTrajectory, ChosenShapeCostsNoMoreThanAnyFeasibleShape) {
  for (ShapeChoice choice : {ShapeChoice::least_fuel, ShapeChoice::paper_order}) {
    SasParams p;
    p.shape_choice = choice;
    for (double d_m : kDistances_m) {
      for (double v_mps : kSpeeds_mps) {
        const VehicleState v = view(d_m, v_mps);
        for (double extra_s : kExtras_s) {
          const double target_s = plan_free_flow(v).arrival_s + extra_s;
          const Trajectory chosen = plan_arrival_at(v, target_s, p);
          const std::vector<Trajectory> options = feasible_arrivals_at(v, target_s, p);
          SCOPED_TRACE(testing::Message() << "choice=" << static_cast<int>(choice) << " d=" << d_m << " v=" << v_mps
                                          << " extra=" << extra_s << " shape=" << to_string(chosen.shape));
          if (choice == ShapeChoice::least_fuel) {
            for (const Trajectory& o : options) EXPECT_LE(chosen.fuel_mg, o.fuel_mg + 1e-9);
          }
          // Every braking rate, sampled independently of the planner's grid, costs at least the chosen one.
          if (choice == ShapeChoice::least_fuel || chosen.shape == Shape::brake_cruise) {
            for (int k = 1; k <= 400; ++k) {
              const double b_mps2 = p.glide_decel_mps2 + (v.decel_mps2 - p.glide_decel_mps2) * k / 400.0;
              const auto alt = plan_brake_cruise_at(v, target_s, b_mps2, p);
              if (!alt) continue;
              EXPECT_NEAR(alt->arrival_s, target_s, 1e-6);
              EXPECT_LE(chosen.fuel_mg, alt->fuel_mg * (1.0 + 1e-6)) << "b=" << b_mps2;
            }
          }
        }
      }
    }
  }
}

TEST(SasTrajectory, FuelIntegralMatchesFineQuadrature) {
  const VehicleState v = view(400.0, 4.0);
  const Trajectory t = plan_arrival_at(v, plan_free_flow(v).arrival_s + 3.0);
  ASSERT_EQ(t.shape, Shape::accelerate_cruise);
  double fine_mg = 0.0;
  const double h_s = 1e-4;
  for (double s = t.t0_s + 0.5 * h_s; s < t.arrival_s; s += h_s) {
    const double a_mps2 = s < t.t_switch_s ? t.rate_mps2 : 0.0;
    fine_mg += sim::fuel_rate_mgps(t.speed_mps(s), a_mps2) * h_s;
  }
  EXPECT_NEAR(t.fuel_mg, fine_mg, 1e-3 * fine_mg);
}

TEST(SasTrajectory, BrakeToStopStandsAtLineUntilTarget) {
  const VehicleState v = view(100.0, kLimit_mps);
  const double target_s = kT0_s + 200.0;
  const SasParams p;
  const Trajectory t = plan_arrival_at(v, target_s, p);
  ASSERT_EQ(t.shape, Shape::brake_to_stop);
  EXPECT_TRUE(std::isinf(t.arrival_s));
  EXPECT_NEAR(-t.rate_mps2, kLimit_mps * kLimit_mps / 200.0, 1e-12);
  EXPECT_NEAR(t.distance_travelled_m(t.t_switch_s), 100.0, 1e-9);
  EXPECT_NEAR(t.distance_travelled_m(target_s), 100.0, 1e-9);
  // Idling at the line from the stop to the target is part of the price.
  EXPECT_GE(t.fuel_mg, sim::fuel_rate_mgps(0.0, 0.0) * (target_s - t.t_switch_s));
  const HostRun run = drive(t, v, target_s);
  EXPECT_TRUE(std::isinf(run.crossing_s));
  EXPECT_GE(run.final_distance_m, -1e-9);
  EXPECT_LT(run.final_distance_m, 0.5);
  EXPECT_LE(run.worst_brake_excess_mps, 1e-9);
}

TEST(SasTrajectory, TooCloseToStopBrakesHardestAndArrivesAsLateAsPossible) {
  const VehicleState v = view(12.0, kLimit_mps);  // stopping would need 8 m/s^2
  const Trajectory t = plan_arrival_at(v, kT0_s + 60.0);
  EXPECT_EQ(t.shape, Shape::brake_cruise);
  EXPECT_DOUBLE_EQ(t.rate_mps2, -4.5);
  EXPECT_LT(t.arrival_s, kT0_s + 60.0);
  EXPECT_NEAR(t.distance_travelled_m(t.arrival_s), 12.0, 1e-9);
}

TEST(SasTrajectory, TargetsJustAfterEarliestArrivalStayNearFreeFlow) {
  for (double d_m : {20.0, 100.0, 400.0}) {
    for (double v_mps : {0.0, 7.0, kLimit_mps}) {
      const VehicleState v = view(d_m, v_mps);
      const double earliest_s = earliest_arrival_s(v);
      EXPECT_DOUBLE_EQ(earliest_s, plan_free_flow(v).arrival_s);
      for (double extra_s : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
        const Trajectory t = plan_arrival_at(v, earliest_s + extra_s);
        SCOPED_TRACE(testing::Message() << "d=" << d_m << " v=" << v_mps << " extra=" << extra_s);
        EXPECT_TRUE(t.shape == Shape::free_flow || t.shape == Shape::accelerate_cruise ||
                    t.shape == Shape::glide_cruise || t.shape == Shape::brake_cruise);
        EXPECT_NEAR(t.arrival_s, earliest_s + extra_s, 1e-6);
        EXPECT_LE(t.v_cruise_mps, kLimit_mps);
      }
    }
  }
}

TEST(SasTrajectory, TargetBeforeEarliestArrivalGivesFreeFlow) {
  const VehicleState v = view(300.0, 8.0);
  const Trajectory t = plan_arrival_at(v, kT0_s + 1.0);
  EXPECT_EQ(t.shape, Shape::free_flow);
  EXPECT_DOUBLE_EQ(t.arrival_s, plan_free_flow(v).arrival_s);
  EXPECT_DOUBLE_EQ(speed_cap_mps(t, v, 1.0), kLimit_mps);
}

TEST(SasTrajectory, CapStaysWithinZeroAndLimit) {
  const VehicleState v = view(300.0, 10.0);
  const Trajectory t = plan_arrival_at(v, plan_free_flow(v).arrival_s + 20.0);
  VehicleState ahead = v;
  ahead.distance_to_stopline_m = 200.0;  // far ahead of the plan: the cap cannot go negative
  EXPECT_EQ(speed_cap_mps(t, ahead, 1.0), 0.0);
  VehicleState behind = v;
  behind.time_s += 20.0;  // far behind the plan: the cap cannot exceed the limit
  EXPECT_EQ(speed_cap_mps(t, behind, 1.0), kLimit_mps);
}

TEST(SasTrajectory, ParamsValidate) {
  EXPECT_TRUE(SasParams{}.validate().empty());
  SasParams bad;
  bad.glide_decel_mps2 = 0.0;
  bad.fuel_quadrature_step_s = -1.0;
  bad.brake_rate_samples = 0;
  EXPECT_EQ(bad.validate().size(), 3u);
}

TEST(SasTrajectory, ShapeNames) {
  EXPECT_STREQ(to_string(Shape::glide_cruise), "glide_cruise");
  EXPECT_STREQ(to_string(Shape::brake_to_stop), "brake_to_stop");
}

}  // namespace
}  // namespace sasim::sas
