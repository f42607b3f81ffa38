// Algorithm A's extensions beyond the paper: the first-in-first-out queue model and the travel
// times calibrated on actuator measurements.
#include <gtest/gtest.h>

#include "predictor/algorithm_a.h"
#include "table1_phase.h"

namespace sasim::predictor {
namespace {

using namespace table1;

CounterEvent at_limit(std::uint64_t vehicle, double counter_s, int approach = 0) {
  return {vehicle, approach, kGreenStart + counter_s, kSl, 2.5};
}

TEST(AlgorithmAQueue, VehiclesOfOneApproachKeepADischargeHeadway) {
  AlgorithmAOptions o;
  o.queue_model = QueueModel::fifo;
  o.discharge_headway_s = 2.0;
  AlgorithmA a(table1_phase(), o);
  a.on_green_start(kGreenStart, 1, {0, 0});
  a.on_counter(at_limit(1, 10.0));
  a.on_counter(at_limit(2, 10.5));     // free estimate 20.5, but it cannot pass vehicle 1
  a.on_counter(at_limit(3, 10.5, 1));  // another approach: not behind vehicle 1
  EXPECT_DOUBLE_EQ(*a.t_est_s(1), 20.0);
  EXPECT_DOUBLE_EQ(*a.t_est_s(2), 22.0);
  EXPECT_DOUBLE_EQ(*a.t_est_s(3), 20.5);
}

TEST(AlgorithmAQueue, AQueueAtGreenStartDelaysTheFirstCountedVehicle) {
  AlgorithmAOptions o;
  o.queue_model = QueueModel::fifo;
  o.discharge_headway_s = 2.0;
  o.startup_lost_s = 2.0;
  AlgorithmA a(table1_phase(), o);
  // 15 vehicles stood between counter and stop line: the last leaves the line at 2 + 30 = 32 s,
  // so it passed the actuator at 26 s; the next one follows 2 s later.
  a.on_green_start(kGreenStart, 1, {15, 0});
  a.on_counter(at_limit(1, 2.0));
  EXPECT_DOUBLE_EQ(*a.t_est_s(1), 28.0);
  // The same vehicle under the paper's estimate would be at the actuator at 12 s.
  AlgorithmA paper(table1_phase());
  paper.on_green_start(kGreenStart, 1);
  paper.on_counter(at_limit(1, 2.0));
  EXPECT_DOUBLE_EQ(*paper.t_est_s(1), 12.0);
}

TEST(AlgorithmAQueue, AnApproachOverTwoLanesDischargesTwiceAsOften) {
  AlgorithmAOptions o;
  o.queue_model = QueueModel::fifo;
  o.discharge_headway_s = 2.0;
  o.startup_lost_s = 2.0;
  ActuatedPhase two_lanes = table1_phase();
  two_lanes.approaches[0].lanes = 2;
  AlgorithmA a(two_lanes, o);
  // 15 queued over two lanes: the last leaves the line at 2 + 15 s, passing the actuator 6 s earlier.
  a.on_green_start(kGreenStart, 1, {15, 0});
  a.on_counter(at_limit(1, 2.0));
  a.on_counter(at_limit(2, 2.0));
  EXPECT_DOUBLE_EQ(*a.t_est_s(1), 12.0);  // the queue tail passed at 11 s; 11 + 1 is its free estimate
  EXPECT_DOUBLE_EQ(*a.t_est_s(2), 13.0);  // one half-headway behind vehicle 1
  two_lanes.approaches[0].lanes = 0;
  EXPECT_FALSE(validate(two_lanes).empty());
}

TEST(AlgorithmAQueue, TheQueueActuatesAndTurnsAPassIntoAWait) {
  AlgorithmAOptions o;
  o.queue_model = QueueModel::fifo;
  AlgorithmA queued(table1_phase(), o), paper(table1_phase());
  // 25 vehicles stood in the red queue: the j-th passes the actuator at 2 + 2 j - 6 s, so those
  // from j = 19 on (34, 36, ..., 44 s) form a chain that holds the green to its maximum.
  queued.on_green_start(kGreenStart, 1, {25, 0});
  paper.on_green_start(kGreenStart, 1);
  EXPECT_EQ(queued.green_estimate_s(), 48.0);
  EXPECT_EQ(queued.predicted_termination(), sim::Termination::max_out);
  EXPECT_EQ(paper.green_estimate_s(), 39.0);
  // Free flow says 30 s at the actuator (below T_th: PASS); behind the queue it is 48 s, past
  // the last actuation that counts (48 - 6 = 42 s): WAIT.
  queued.on_counter(at_limit(1, 20.0));
  paper.on_counter(at_limit(1, 20.0));
  EXPECT_EQ(paper.label(1), Label::pass);
  EXPECT_EQ(queued.label(1), Label::wait);
  EXPECT_DOUBLE_EQ(*queued.t_est_s(1), 48.0);
  // The queue's own vehicles are not labelled and not in the history.
  for (const LabelRecord& r : queued.history()) EXPECT_EQ(r.vehicle, 1u);
}

TEST(AlgorithmACalibration, LearnsTheMedianRatioOfPassVehicles) {
  AlgorithmAOptions o;
  o.calibrate_travel = true;
  AlgorithmA a(table1_phase(), o);
  a.on_green_start(kGreenStart, 1);
  EXPECT_DOUBLE_EQ(a.travel_scale(0), 1.0);
  // Five PASS vehicles take 11 s instead of the estimated 10 s; one takes 12.5 s.
  for (std::uint64_t v = 1; v <= 6; ++v) {
    const double counter = static_cast<double>(v);
    a.on_counter(at_limit(v, counter));
    ASSERT_EQ(a.label(v), Label::pass);
    a.on_actuator(v, 0, kGreenStart + counter + (v == 6 ? 12.5 : 11.0));
  }
  EXPECT_NEAR(a.travel_scale(0), 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(a.travel_scale(1), 1.0);  // per approach
  a.on_counter(at_limit(7, 8.0));
  EXPECT_NEAR(*a.t_est_s(7), 8.0 + 11.0, 1e-9);
}

TEST(AlgorithmACalibration, IgnoresWaitVehiclesAndQueuedOnes) {
  AlgorithmAOptions o;
  o.calibrate_travel = true;
  AlgorithmA a(table1_phase(), o);
  a.on_green_start(kGreenStart, 1);
  // A WAIT vehicle (estimate 40 s > T_th + minGap) may have been told to slow down.
  a.on_counter(at_limit(1, 30.0));
  ASSERT_EQ(a.label(1), Label::wait);
  a.on_actuator(1, 0, kGreenStart + 30.0 + 14.0);
  // A PASS vehicle held up 3x longer than estimated stood in a queue.
  a.on_counter(at_limit(2, 5.0));
  a.on_actuator(2, 0, kGreenStart + 5.0 + 30.0);
  EXPECT_DOUBLE_EQ(a.travel_scale(0), 1.0);
}

TEST(AlgorithmACalibration, OffByDefault) {
  AlgorithmA a(table1_phase());
  a.on_green_start(kGreenStart, 1);
  a.on_counter(at_limit(1, 1.0));
  a.on_actuator(1, 0, kGreenStart + 1.0 + 12.0);
  EXPECT_DOUBLE_EQ(a.travel_scale(0), 1.0);
}

}  // namespace
}  // namespace sasim::predictor
