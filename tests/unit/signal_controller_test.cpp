#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "sim/signal.h"

namespace sasim::sim {
namespace {

PhaseSpec fixed_phase(const std::string& state, double duration_s) {
  PhaseSpec p;
  p.state = state;
  p.duration_s = duration_s;
  p.min_dur_s = duration_s;
  p.max_dur_s = duration_s;
  p.role = PhaseRole::fixed;
  return p;
}

PhaseSpec ranged_phase(const std::string& state, double min_s, double max_s, PhaseRole role, double duration_s = -1.0) {
  PhaseSpec p;
  p.state = state;
  p.min_dur_s = min_s;
  p.max_dur_s = max_s;
  p.duration_s = duration_s < 0 ? min_s : duration_s;
  p.role = role;
  return p;
}

/// A phase change seen by the driver: at step `time_s` the controller entered `phase`.
struct Switch {
  double time_s;
  int phase;
};

/// Feeds a controller step by step. Events are handed over at the first step after their
/// time, as the simulator does (the movement of step k produces events in [k, k+1], seen by
/// the controller at k+1); loop states come from a callback of the step.
class Driver {
 public:
  Driver(SignalController& c, int detectors) : c_(c), loops_(static_cast<std::size_t>(detectors)) {}

  std::function<void(std::int64_t step, std::vector<LoopState>& loops)> loop_states;
  std::vector<LoopEvent> events;  ///< all events of the run, any order

  std::vector<Switch> run(std::int64_t steps) {
    std::vector<Switch> out;
    int last = c_.phase();
    for (std::int64_t k = 0; k < steps; ++k) {
      std::vector<LoopEvent> now;
      for (const LoopEvent& e : events)
        if (e.time_s >= static_cast<double>(k - 1) && e.time_s < static_cast<double>(k)) now.push_back(e);
      std::stable_sort(now.begin(), now.end(),
                       [](const LoopEvent& a, const LoopEvent& b) { return a.time_s < b.time_s; });
      if (loop_states) loop_states(k, loops_);
      DetectorInput in{loops_, now};
      c_.begin_step(k, in);
      if (c_.phase() != last) {
        out.push_back({static_cast<double>(k), c_.phase()});
        last = c_.phase();
      }
    }
    return out;
  }

 private:
  SignalController& c_;
  std::vector<LoopState> loops_;
};

std::vector<double> times_entering(const std::vector<Switch>& sw, int phase) {
  std::vector<double> t;
  for (const Switch& s : sw)
    if (s.phase == phase) t.push_back(s.time_s);
  return t;
}

// --------------------------------------------------------------------------- fixed time

// Ids are move-assigned from std::string: g++ 12 reports a false -Wrestrict on assigning a short literal.
SignalSpec fixed_program(double offset_s) {
  SignalSpec s;
  s.id = std::string("F");
  s.kind = ControllerKind::fixed_time;
  s.offset_s = offset_s;
  s.phases = {fixed_phase("G", 20), fixed_phase("y", 3), fixed_phase("r", 27)};
  return s;
}

TEST(FixedTimeController, WithoutOffsetFollowsTheProgram) {
  const SignalSpec spec = fixed_program(0.0);
  auto c = make_controller(spec, ControllerWiring{{{}, {}, {}}, {}}, 1.0);
  EXPECT_EQ(c->cycle_s(), 50.0);
  Driver d(*c, 0);
  const auto sw = d.run(151);
  EXPECT_EQ(times_entering(sw, 1), (std::vector<double>{20, 70, 120}));
  EXPECT_EQ(times_entering(sw, 2), (std::vector<double>{23, 73, 123}));
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{50, 100, 150}));
}

// SUMO: "a positive offset delays all phases" (offset 2: first G->y at 22 instead of 20;
// offset -5: at 15).
TEST(FixedTimeController, PositiveOffsetDelaysTheProgram) {
  const SignalSpec spec = fixed_program(2.0);
  auto c = make_controller(spec, ControllerWiring{{{}, {}, {}}, {}}, 1.0);
  // At t = 0 the program is 2 s before its cycle start: in the red phase.
  EXPECT_EQ(c->phase(), 2);
  Driver d(*c, 0);
  const auto sw = d.run(80);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{2, 52}));
  EXPECT_EQ(times_entering(sw, 1), (std::vector<double>{22, 72}));
  EXPECT_EQ(times_entering(sw, 2), (std::vector<double>{25, 75}));
}

TEST(FixedTimeController, NegativeOffsetAdvancesTheProgram) {
  const SignalSpec spec = fixed_program(-5.0);
  auto c = make_controller(spec, ControllerWiring{{{}, {}, {}}, {}}, 1.0);
  EXPECT_EQ(c->phase(), 0);
  Driver d(*c, 0);
  const auto sw = d.run(70);
  EXPECT_EQ(times_entering(sw, 1), (std::vector<double>{15, 65}));
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{45}));
}

TEST(FixedTimeController, RecordsEveryGreen) {
  const SignalSpec spec = fixed_program(0.0);
  auto c = make_controller(spec, ControllerWiring{{{}, {}, {}}, {}}, 1.0);
  Driver d(*c, 0);
  d.run(101);
  ASSERT_EQ(c->greens().size(), 2u);
  EXPECT_EQ(c->greens()[0].start_s, 0.0);
  EXPECT_EQ(c->greens()[0].end_s, 20.0);
  EXPECT_EQ(c->greens()[1].start_s, 50.0);
  EXPECT_EQ(c->greens()[1].end_s, 70.0);
  EXPECT_EQ(c->greens()[1].cycle, 1);
}

// --------------------------------------------------------------------------- time gap (Table I)

// The paper's Table I program: E-W actuated 39..48, yellow 6, N-S coordinated 30..39,
// yellow 6, 90 s cycle. Two actuators (W and E), both 80 m = 6 s before the line.
SignalSpec table1() {
  SignalSpec s;
  s.id = std::string("C");
  s.kind = ControllerKind::time_gap;
  s.cycle_s = 90;
  s.min_gap_s = 3.0;
  s.green_end_rule = GreenEndRule::last_vehicle_clears;
  s.phases = {ranged_phase("rGrG", 39, 48, PhaseRole::actuated), fixed_phase("ryry", 6),
              ranged_phase("GrGr", 30, 39, PhaseRole::coordinated), fixed_phase("yryr", 6)};
  s.phases[0].actuators = {"act_W", "act_E"};
  return s;
}

ControllerWiring table1_wiring() {
  ControllerWiring w;
  w.phase_detectors = {{0, 1}, {}, {}, {}};
  w.detector_tai_s = {6.0, 6.0};
  return w;
}

LoopEvent enter(int detector, double t, std::uint64_t vehicle = 1) { return {detector, vehicle, t, 13.0, true}; }

struct CycleTimes {
  double ew_green_s;
  double ns_green_s;
};

std::vector<CycleTimes> cycles(const std::vector<Switch>& sw, double first_start_s) {
  std::vector<CycleTimes> out;
  double start = first_start_s;
  double ew_end = -1, ns_start = -1;
  for (const Switch& s : sw) {
    if (s.phase == 1) ew_end = s.time_s;
    if (s.phase == 2) ns_start = s.time_s;
    if (s.phase == 3) out.push_back({ew_end - start, s.time_s - ns_start});
    if (s.phase == 0) start = s.time_s;
  }
  return out;
}

TEST(TimeGapController, NoActuationGivesMinimumAndTheRestToTheCrossStreet) {
  auto c = make_controller(table1(), table1_wiring(), 1.0);
  Driver d(*c, 2);
  const auto sw = d.run(271);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{90, 180, 270}));
  for (const CycleTimes& ct : cycles(sw, 0.0)) {
    EXPECT_EQ(ct.ew_green_s, 39.0);
    EXPECT_EQ(ct.ns_green_s, 39.0);
  }
  ASSERT_GE(c->greens().size(), 2u);
  EXPECT_TRUE(c->greens()[0].actuated);
  EXPECT_EQ(c->greens()[0].termination, Termination::omit);
}

TEST(TimeGapController, ChainExtendsUntilTheLastVehicleClears) {
  auto c = make_controller(table1(), table1_wiring(), 1.0);
  Driver d(*c, 2);
  // Crossings before the threshold (33 s) do not actuate; then a chain 33.5, 35.0, 37.2 whose
  // last member reaches the stop line at 43.2 -> green ends at 44.
  d.events = {enter(0, 12.0), enter(1, 30.0), enter(0, 33.5), enter(1, 35.0), enter(0, 37.2), enter(1, 41.0)};
  const auto sw = d.run(181);
  ASSERT_FALSE(sw.empty());
  EXPECT_EQ(sw[0].time_s, 44.0);
  EXPECT_EQ(sw[0].phase, 1);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{90, 180}));
  const auto ct = cycles(sw, 0.0);
  ASSERT_GE(ct.size(), 2u);
  EXPECT_EQ(ct[0].ew_green_s, 44.0);
  EXPECT_EQ(ct[0].ns_green_s, 34.0);  // 90 - 44 - 6 - 6
  EXPECT_EQ(ct[1].ew_green_s, 39.0);  // next cycle: no traffic
  EXPECT_EQ(c->greens()[0].termination, Termination::gap_out);
  // The record keeps the actuations after the threshold, relative to green start.
  EXPECT_EQ(c->greens()[0].actuations_s, (std::vector<double>{33.5, 35.0, 37.2, 41.0}));
}

TEST(TimeGapController, SaturatedChainMaxesOut) {
  auto c = make_controller(table1(), table1_wiring(), 1.0);
  Driver d(*c, 2);
  // A vehicle over an actuator every 2 s for the whole green.
  for (double t = 1.5; t < 48.0; t += 2.0) d.events.push_back(enter(static_cast<int>(t) % 2, t));
  const auto sw = d.run(91);
  ASSERT_FALSE(sw.empty());
  EXPECT_EQ(sw[0].time_s, 48.0);
  const auto ct = cycles(sw, 0.0);
  ASSERT_EQ(ct.size(), 1u);
  EXPECT_EQ(ct[0].ew_green_s, 48.0);
  EXPECT_EQ(ct[0].ns_green_s, 30.0);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{90}));
  EXPECT_EQ(c->greens()[0].termination, Termination::max_out);
}

TEST(TimeGapController, CycleIsAlways90Seconds) {
  auto c = make_controller(table1(), table1_wiring(), 1.0);
  Driver d(*c, 2);
  // Cycle 0 saturated, cycle 1 a short chain, cycle 2 empty, cycle 3 a chain that starts late
  // in its window.
  for (double t = 1.5; t < 48.0; t += 2.0) d.events.push_back(enter(0, t));
  d.events.push_back(enter(1, 90 + 34.0));
  d.events.push_back(enter(1, 270 + 35.9));
  d.events.push_back(enter(0, 270 + 38.5));
  const auto sw = d.run(451);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{90, 180, 270, 360, 450}));
  const auto ct = cycles(sw, 0.0);
  ASSERT_GE(ct.size(), 4u);
  const double ew[] = {48, 40, 39, 45};  // max-out; ceil(34+6)-90; min; ceil(38.5+6)
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(ct[i].ew_green_s, ew[i]) << "cycle " << i;
    EXPECT_EQ(ct[i].ew_green_s + ct[i].ns_green_s + 12.0, 90.0) << "cycle " << i;
  }
}

TEST(TimeGapController, PositiveOffsetShiftsTheCycle) {
  SignalSpec spec = table1();
  spec.offset_s = 10.0;
  auto c = make_controller(spec, table1_wiring(), 1.0);
  Driver d(*c, 2);
  d.events = {enter(0, 10 + 33.5), enter(1, 10 + 35.0), enter(0, 10 + 37.2)};
  const auto sw = d.run(200);
  EXPECT_EQ(times_entering(sw, 0), (std::vector<double>{10, 100, 190}));
  const auto ct = cycles(sw, 10.0);
  ASSERT_GE(ct.size(), 1u);
  EXPECT_EQ(ct[0].ew_green_s, 44.0);
  EXPECT_EQ(ct[0].ns_green_s, 34.0);
}

// --------------------------------------------------------------------------- SUMO actuated

// One controlled movement: red 36 s, then an actuated green (min 5, max 50), yellow 3.
SignalSpec sumo_single() {
  SignalSpec s;
  s.id = std::string("J");
  s.kind = ControllerKind::sumo_actuated;
  s.phases = {fixed_phase("r", 36), ranged_phase("G", 5, 50, PhaseRole::actuated, 20), fixed_phase("y", 3)};
  s.sumo.max_gap_s = 3.0;
  s.sumo.detector_gap_s = 2.0;
  s.sumo.passing_time_s = 1.9;
  return s;
}

ControllerWiring one_loop_for(int phase, int phases) {
  ControllerWiring w;
  w.phase_detectors.assign(static_cast<std::size_t>(phases), {});
  w.phase_detectors[static_cast<std::size_t>(phase)] = {0};
  w.detector_tai_s = {0.0};
  return w;
}

// sumo-internals §4.3: green from 36, a vehicle leaves the loop at 40.1183. Check at 41
// (tsd 0.88 -> total 6.12 -> rounded to 7), at 43 (tsd 2.88 -> 1 ms -> total 8), at 44
// (tsd 3.88 >= max-gap) -> switch. The green lasts 8 s, as SUMO's tlsSwitches show.
TEST(SumoActuatedController, WorkedGapOutExample) {
  auto c = make_controller(sumo_single(), one_loop_for(1, 3), 1.0);
  Driver d(*c, 1);
  d.events = {enter(0, 39.5), {0, 1, 40.1183, 8.0, false}};
  d.loop_states = [](std::int64_t k, std::vector<LoopState>& loops) {
    if (k == 40) {
      loops[0].vehicles_on = 1;
      loops[0].last_enter_s = 39.5;
    }
    if (k == 41) {
      loops[0].vehicles_on = 0;
      loops[0].last_leave_s = 40.1183;
    }
  };
  const auto sw = d.run(60);
  ASSERT_GE(sw.size(), 2u);
  EXPECT_EQ(sw[0].time_s, 36.0);
  EXPECT_EQ(sw[0].phase, 1);
  EXPECT_EQ(sw[1].time_s, 44.0);
  EXPECT_EQ(sw[1].phase, 2);
  ASSERT_FALSE(c->greens().empty());
  const GreenRecord& g = c->greens().back();
  EXPECT_EQ(g.start_s, 36.0);
  EXPECT_EQ(g.end_s - g.start_s, 8.0);
  EXPECT_EQ(g.termination, Termination::gap_out);
}

// A second vehicle leaving the loop between two checks restarts the gap: the extension is
// computed from the time since that detection (detector-gap - tsd), rounded up so that the
// phase ends on a whole second.
TEST(SumoActuatedController, LaterDetectionRestartsTheGap) {
  auto c = make_controller(sumo_single(), one_loop_for(1, 3), 1.0);
  Driver d(*c, 1);
  d.loop_states = [](std::int64_t k, std::vector<LoopState>& loops) {
    loops[0].vehicles_on = 0;
    loops[0].last_leave_s = k >= 44 ? 43.5 : 40.1183;
  };
  const auto sw = d.run(60);
  ASSERT_GE(sw.size(), 2u);
  // Checks at 41 and 43 as above; at 44 tsd 0.5 -> d = 1.5 s -> total 9.5 -> rounded to 10
  // -> check at 46 (tsd 2.5) -> 1 ms -> total 11 -> check at 47 (tsd 3.5) -> switch.
  EXPECT_EQ(sw[1].time_s, 47.0);
  EXPECT_EQ(c->greens().back().end_s - c->greens().back().start_s, 11.0);
}

TEST(SumoActuatedController, NoTrafficEndsAtMinimum) {
  auto c = make_controller(sumo_single(), one_loop_for(1, 3), 1.0);
  Driver d(*c, 1);
  const auto sw = d.run(60);
  ASSERT_GE(sw.size(), 3u);
  EXPECT_EQ(sw[1].time_s, 41.0);
  EXPECT_EQ(sw[2].time_s, 44.0);  // yellow 3 s
  EXPECT_EQ(sw[2].phase, 0);
  EXPECT_EQ(c->greens().back().termination, Termination::omit);
}

TEST(SumoActuatedController, OccupiedLoopMaxesOut) {
  auto c = make_controller(sumo_single(), one_loop_for(1, 3), 1.0);
  Driver d(*c, 1);
  d.loop_states = [](std::int64_t, std::vector<LoopState>& loops) {
    loops[0].vehicles_on = 1;
    loops[0].last_enter_s = 0.0;
  };
  const auto sw = d.run(100);
  ASSERT_GE(sw.size(), 2u);
  EXPECT_EQ(sw[1].time_s, 36.0 + 50.0);
  EXPECT_EQ(c->greens().back().end_s - c->greens().back().start_s, 50.0);
}

// sumo-internals §4.4: coordinated, offset 10, G (dur 30, min 5, max 40, earliestEnd 10,
// latestEnd 30) / y 3 / r 27, cycle 60. SUMO starts in the phase the offset selects (red) with
// its full duration, so the first green is irregular; from then on the green ends at
// t = 20 mod 60 without traffic and at t = 40 mod 60 when saturated.
SignalSpec sumo_coordinated() {
  SignalSpec s;
  s.id = std::string("K");
  s.kind = ControllerKind::sumo_actuated;
  s.offset_s = 10.0;
  s.sumo.coordinated = true;
  PhaseSpec g = ranged_phase("G", 5, 40, PhaseRole::actuated, 30);
  g.earliest_end_s = 10;
  g.latest_end_s = 30;
  s.phases = {g, fixed_phase("y", 3), fixed_phase("r", 27)};
  return s;
}

TEST(SumoActuatedController, CoordinatedNoTrafficEndsAtEarliestEnd) {
  auto c = make_controller(sumo_coordinated(), one_loop_for(0, 3), 1.0);
  EXPECT_EQ(c->cycle_s(), 60.0);
  Driver d(*c, 1);
  const auto sw = d.run(230);
  const auto ends = times_entering(sw, 1);
  // Ends after the irregular first green, then locked to the cycle.
  ASSERT_GE(ends.size(), 4u);
  EXPECT_EQ(std::vector<double>(ends.end() - 3, ends.end()), (std::vector<double>{80, 140, 200}));
  // The logic starts in the red phase and runs its full 27 s.
  ASSERT_FALSE(sw.empty());
  EXPECT_EQ(sw[0].time_s, 27.0);
  EXPECT_EQ(sw[0].phase, 0);
}

TEST(SumoActuatedController, CoordinatedSaturatedEndsAtLatestEnd) {
  auto c = make_controller(sumo_coordinated(), one_loop_for(0, 3), 1.0);
  Driver d(*c, 1);
  d.loop_states = [](std::int64_t, std::vector<LoopState>& loops) {
    loops[0].vehicles_on = 1;
    loops[0].last_enter_s = 0.0;
  };
  const auto sw = d.run(200);
  const auto ends = times_entering(sw, 1);
  ASSERT_GE(ends.size(), 3u);
  EXPECT_EQ(ends[0], 40.0);  // first green from 27 is cut at latestEnd (t = 40)
  EXPECT_EQ(ends[1], 100.0);
  EXPECT_EQ(ends[2], 160.0);
}

// A green that starts after its latest end in the cycle (cycle second 55 > 30) must end at the
// next cycle's latest end, 35 s later, even though the cycle time wraps to 0 while it runs
// (SUMO 1.15 ends it there; found in validation/scenarios/corridor-3-actuated.toml).
TEST(SumoActuatedController, CoordinatedGreenStartedAfterLatestEndStopsAtNextCyclesLatestEnd) {
  SignalSpec s = sumo_coordinated();
  s.cycle_s = 60.0;
  s.phases[0].earliest_end_s = -1.0;
  s.phases[2] = fixed_phase("r", 22);
  auto c = make_controller(s, one_loop_for(0, 3), 1.0);
  Driver d(*c, 1);
  d.loop_states = [](std::int64_t, std::vector<LoopState>& loops) {
    loops[0].vehicles_on = 1;
    loops[0].last_enter_s = 0.0;
  };
  const auto sw = d.run(170);
  const auto starts = times_entering(sw, 0);
  const auto ends = times_entering(sw, 1);
  ASSERT_GE(starts.size(), 3u);
  ASSERT_GE(ends.size(), 3u);
  EXPECT_EQ(starts[0], 22.0);  // the starting red runs its full 22 s
  EXPECT_EQ(ends[0], 40.0);    // cycle second 30
  EXPECT_EQ(starts[1], 65.0);  // cycle second 55, after the latest end
  EXPECT_EQ(ends[1], 100.0);   // the next cycle's second 30, not the maximum (105)
  EXPECT_EQ(starts[2], 125.0);
  EXPECT_EQ(ends[2], 160.0);
}

}  // namespace
}  // namespace sasim::sim
