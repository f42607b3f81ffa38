// The host-agnostic advisory layer, driven by hand: signal observations, counter crossings and
// vehicle kinematics in, speed commands and records out.
#include <gtest/gtest.h>

#include <cmath>

#include "sas/corridor_advisory.h"

namespace sasim::sas {
namespace {

// Table I phase 0 on one approach: counter 320 m before the actuator, actuator 80 m before the
// stop line (T_a-i 6 s), limit 13.89 m/s, cycle 90 s.
SignalSetup simple_setup() {
  SignalSetup s;
  s.actuated_phase = 0;
  s.phase.gap = {39.0, 48.0, 3.0, sim::GreenEndRule::last_vehicle_clears};
  s.phase.cycle_s = 90.0;
  s.phase.approaches = {{0, 320.0, 80.0, 13.89}};
  s.counter_to_stopline_m = {400.0};
  s.counts_queue = {false};
  s.prior_green_s = {39, 39, 42, 45};
  return s;
}

ApproachingVehicle at(std::uint64_t key, double dist, double speed) {
  ApproachingVehicle v;
  v.key = key;
  v.handle = static_cast<int>(key);
  v.signal = 0;
  v.distance_to_stopline_m = dist;
  v.speed_mps = speed;
  v.speed_limit_mps = 13.89;
  v.max_accel_mps2 = 2.5;
  v.decel_mps2 = 4.5;
  return v;
}

void green_from(CorridorAdvisory& l, double start, std::int64_t cycle, double now) {
  l.observe_signal(0, {0, start, cycle, start}, now);
}

TEST(CorridorAdvisory, PassDrivesFreeWaitIsSlowedTowardTheNextGreen) {
  CorridorAdvisory l({simple_setup()}, {});
  green_from(l, 0.0, 0, 5.0);
  // Vehicle 1 at the counter 5 s into the green: actuator at about 28 s < T_th = 33: PASS.
  l.on_counter(0, 0, 1, 5.0, 13.89, 2.5, true);
  // Vehicle 2 at 20 s: actuator at about 43 s, beyond the window [33, 36]: WAIT.
  green_from(l, 0.0, 0, 20.0);
  l.on_counter(0, 0, 2, 20.0, 13.89, 2.5, true);
  const std::vector<ApproachingVehicle> vs = {at(1, 190.0, 13.89), at(2, 400.0, 13.89)};
  const std::vector<SpeedCommand> cmds = l.advise(20.0, vs);
  ASSERT_EQ(cmds.size(), 1u) << "PASS gets no command: it drives as everybody does";
  EXPECT_EQ(cmds[0].handle, 2);
  EXPECT_LT(cmds[0].speed_mps, 13.89);
  // Reaching the line at the next green start (90 s) from 400 m takes ~5.7 m/s on average.
  EXPECT_GT(cmds[0].speed_mps, 3.0);
}

TEST(CorridorAdvisory, CountedAtRedIsNotHeldBackOnceItsGreenRuns) {
  CorridorAdvisory l({simple_setup()}, {});
  l.observe_signal(0, {2, 45.0, 0, 0.0}, 60.0);  // N-S green of cycle 0
  l.on_counter(0, 0, 7, 60.0, 13.89, 2.5, true);
  std::vector<ApproachingVehicle> vs = {at(7, 380.0, 13.89)};
  const auto during_red = l.advise(60.0, vs);
  ASSERT_EQ(during_red.size(), 1u) << "aims at the next green start";
  EXPECT_LT(during_red[0].speed_mps, 13.89);
  green_from(l, 90.0, 1, 90.0);
  vs[0] = at(7, 120.0, 8.0);
  EXPECT_TRUE(l.advise(90.0, vs).empty()) << "its own green has started: no advice holds it";
}

TEST(CorridorAdvisory, KeepsTheFinalLabelAndTheGreenOutcome) {
  CorridorAdvisory l({simple_setup()}, {});
  green_from(l, 0.0, 0, 10.0);
  l.on_counter(0, 0, 1, 10.0, 13.89, 2.5, true);   // actuator ~33.1: starts a chain
  l.on_counter(0, 0, 2, 11.5, 13.89, 2.5, false);  // ~34.6: extends it
  l.crossed(1, 0);
  ASSERT_EQ(l.final_labels().size(), 1u);
  EXPECT_EQ(l.final_labels()[0].label, predictor::Label::pass);
  EXPECT_EQ(l.final_labels()[0].cycle, 0);
  // The green ends at 41 s (the controller's own rule); the N-S phase begins.
  l.observe_signal(0, {1, 41.0, 0, 0.0}, 41.0);
  ASSERT_EQ(l.greens().size(), 1u);
  const GreenOutcome& g = l.greens()[0];
  EXPECT_DOUBLE_EQ(g.actual_s, 41.0);
  // Algorithm A: last chain member at ~34.6 s + T_a-i 6 = 40.6, rounded up to 41.
  EXPECT_DOUBLE_EQ(g.algorithm_a_s, 41.0);
  // Algorithm B from the prior {39, 39, 42, 45}: eta 0.8 -> 45, eta 0.1 -> 39.
  EXPECT_DOUBLE_EQ(g.algorithm_b08_s, 45.0);
  EXPECT_DOUBLE_EQ(g.algorithm_b01_s, 39.0);
}

TEST(CorridorAdvisory, AQueueAheadDelaysTheTargetOfALaterGreen) {
  SignalSetup s = simple_setup();
  s.counts_queue = {true};
  AdvisoryOptions plain;
  plain.queue_aware_targets = false;
  CorridorAdvisory aware({s}, {}), paper({s}, {}, {}, plain);
  for (CorridorAdvisory* l : {&aware, &paper}) {
    l->observe_signal(0, {2, 45.0, 0, 0.0}, 50.0);
    // Ten vehicles are counted and still between counter and stop line; vehicle 11 follows.
    for (std::uint64_t k = 1; k <= 11; ++k) l->on_counter(0, 0, k, 50.0 + static_cast<double>(k), 13.89, 2.5, k == 11);
  }
  const std::vector<ApproachingVehicle> vs = {at(11, 390.0, 13.89)};
  const auto a = aware.advise(61.0, vs), p = paper.advise(61.0, vs);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(p.size(), 1u);
  // Behind the queue it aims 2 + 10 x 2 = 22 s after the green start: a slower approach.
  EXPECT_LT(a[0].speed_mps, p[0].speed_mps);
}

// The program of simple_setup() as at Farm Haven on the Montgomery corridor: after the actuated
// E-W green (0) and the N-S green (2), the approach gets a lagging green of its own (4, actuated,
// 5-15 s), then the coordinated phase (6) ends the 90 s cycle.
SignalSetup lagging_green_setup() {
  SignalSetup s = simple_setup();
  s.phase_min_s = {39, 6, 10, 3, 5, 3, 10};
  s.phase_max_s = {48, 6, 20, 3, 15, 3, 30};
  s.coordinated_phase = 6;
  s.serving_phases = {{4}};
  return s;
}

TEST(CorridorAdvisory, AVehicleThatCanMakeTheApproachsLaggingGreenIsNotSlowedForTheNextCycle) {
  AdvisoryOptions one_green;
  one_green.approach_greens = false;
  CorridorAdvisory all({lagging_green_setup()}, {}), paper({lagging_green_setup()}, {}, {}, one_green);
  for (CorridorAdvisory* l : {&all, &paper}) {
    l->observe_signal(0, {2, 45.0, 0, 0.0}, 50.0);  // N-S green since 45 s
    l->on_counter(0, 0, 3, 50.0, 13.89, 2.5, true);
  }
  // 250 m at the limit: at the line at 68 s, within the lagging green (from 58 s at the
  // earliest, 10 + 3 s after 45 s, until 73 s at the latest).
  const std::vector<ApproachingVehicle> vs = {at(3, 250.0, 13.89)};
  EXPECT_TRUE(all.advise(50.0, vs).empty()) << "drives on to the lagging green";
  const auto slowed = paper.advise(50.0, vs);
  ASSERT_EQ(slowed.size(), 1u) << "with one green per cycle it aims at 90 s";
  EXPECT_LT(slowed[0].speed_mps, 13.89);
}

TEST(CorridorAdvisory, AGreenThatRunsIntoTheNextCyclesActuatedGreenIsOneWindow) {
  // Westbound at Farm Haven: the coordinated phase closing the cycle is green for the approach
  // too, so its light stays green from that phase into the next cycle's actuated green.
  SignalSetup s = lagging_green_setup();
  s.serving_phases = {{6}};
  AdvisoryOptions one_green;
  one_green.approach_greens = false;
  CorridorAdvisory all({s}, {}), paper({s}, {}, {}, one_green);
  for (CorridorAdvisory* l : {&all, &paper}) {
    l->observe_signal(0, {6, 75.0, 0, 0.0}, 80.0);
    l->on_counter(0, 0, 4, 80.0, 13.89, 2.5, true);
  }
  const std::vector<ApproachingVehicle> vs = {at(4, 100.0, 13.89)};  // at the line at ~87.2 s
  EXPECT_TRUE(all.advise(80.0, vs).empty()) << "its light is green now and stays green";
  const auto slowed = paper.advise(80.0, vs);
  ASSERT_EQ(slowed.size(), 1u) << "the paper's model aims at the actuated green's start, 90 s";
  EXPECT_LT(slowed[0].speed_mps, 13.89);
}

TEST(CorridorAdvisory, ALaggingGreenOutOfReachLeavesTheAdviceAsBefore) {
  AdvisoryOptions one_green;
  one_green.approach_greens = false;
  CorridorAdvisory all({lagging_green_setup()}, {}), paper({lagging_green_setup()}, {}, {}, one_green);
  for (CorridorAdvisory* l : {&all, &paper}) {
    l->observe_signal(0, {2, 45.0, 0, 0.0}, 50.0);
    l->on_counter(0, 0, 5, 50.0, 13.89, 2.5, true);
  }
  // 400 m: at the line at ~78.8 s at the earliest, after the lagging green's latest end (73 s).
  const std::vector<ApproachingVehicle> vs = {at(5, 400.0, 13.89)};
  const auto a = all.advise(50.0, vs), p = paper.advise(50.0, vs);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].speed_mps, p[0].speed_mps);
}

TEST(CorridorAdvisory, AVehicleIsTimedByTheGreensOfItsOwnMovement) {
  // Two movements share the approach's lane: 0, the through movement of the actuated green alone,
  // and 1, a turn that the lagging green (4) shows as well. The approach as a whole has no other
  // green; a vehicle known to take the turn has.
  SignalSetup s = lagging_green_setup();
  s.serving_phases = {{}};
  s.movement_actuated = {true, true};
  s.movement_phases = {{}, {4}};
  CorridorAdvisory layer({s}, {});
  layer.observe_signal(0, {2, 45.0, 0, 0.0}, 50.0);  // N-S green since 45 s
  for (std::uint64_t k : {6, 7, 8}) layer.on_counter(0, 0, k, 50.0, 13.89, 2.5, true);
  // 250 m at the limit: at the line at 68 s, within the lagging green (58 to 73 s).
  ApproachingVehicle turning = at(6, 250.0, 13.89), through = at(7, 250.0, 13.89), unknown = at(8, 250.0, 13.89);
  turning.movement = 1;
  through.movement = 0;
  const std::vector<ApproachingVehicle> vs = {turning, through, unknown};
  const auto cmds = layer.advise(50.0, vs);
  ASSERT_EQ(cmds.size(), 2u) << "only the turning vehicle drives on to the lagging green";
  for (const SpeedCommand& c : cmds) {
    EXPECT_NE(c.handle, turning.handle);
    EXPECT_LT(c.speed_mps, 13.89);
  }
}

TEST(CorridorAdvisory, NoAdviceForAMovementOfAnotherPhaseOrOneGreenInEveryPhase) {
  // Seven phases; movement 0 the actuated green's alone, 1 a turn green in every phase, 2 a
  // protected left of phase 4, 3 green in the actuated and the lagging green.
  SignalSetup s = lagging_green_setup();
  s.movement_actuated = {true, true, false, true};
  s.movement_phases = {{}, {1, 2, 3, 4, 5, 6}, {4}, {4}};
  EXPECT_TRUE(advises_movement(s, 0));
  EXPECT_FALSE(advises_movement(s, 1)) << "green whatever the predictor says";
  EXPECT_FALSE(advises_movement(s, 2)) << "another phase's vehicle";
  EXPECT_TRUE(advises_movement(s, 3));
  EXPECT_TRUE(advises_movement(s, -1)) << "movement not known: the approach decides";
  EXPECT_TRUE(advises_movement(s, 7)) << "beyond the movements the setup knows";
}

}  // namespace
}  // namespace sasim::sas
