// The time-gap controller applies the rule online, one step at a time, on actuations it learns
// only after they happen; Algorithm A replays the same rule on a list of crossings. For the
// predictor to agree with the controller when its estimates are exact, both must give the same
// green for any sequence of crossings, also when an approach is shorter than minGap (T_a-i < 3 s,
// where the first-actuation window stays open past minDur).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/signal.h"
#include "sim/time_gap_rule.h"

namespace sasim::sim {
namespace {

PhaseSpec phase(const std::string& state, double min_s, double max_s, PhaseRole role) {
  PhaseSpec p;
  p.state = state;
  p.min_dur_s = min_s;
  p.max_dur_s = max_s;
  p.duration_s = role == PhaseRole::fixed ? min_s : min_s;
  p.role = role;
  return p;
}

// One green of a 90 s program (actuated 15..30, then yellow, coordinated cross street, yellow)
// with two approaches of T_a-i `tai0` and `tai1`; returns the controller's green length.
double controller_green(const std::vector<std::pair<int, double>>& crossings, double tai0, double tai1) {
  SignalSpec s;
  s.id = "S";
  s.kind = ControllerKind::time_gap;
  s.cycle_s = 90;
  s.min_gap_s = 3.0;
  s.phases = {phase("Gr", 15, 30, PhaseRole::actuated), phase("yr", 4, 4, PhaseRole::fixed),
              phase("rG", 20, 67, PhaseRole::coordinated), phase("ry", 4, 4, PhaseRole::fixed)};
  s.phases[0].actuators = {"a", "b"};
  ControllerWiring w;
  w.phase_detectors = {{0, 1}, {}, {}, {}};
  w.detector_tai_s = {tai0, tai1};
  auto c = make_controller(s, w, 1.0);
  std::vector<LoopState> loops(2);
  for (std::int64_t k = 0; k < 60; ++k) {
    std::vector<LoopEvent> now;
    for (const auto& [det, t] : crossings)
      if (t >= static_cast<double>(k - 1) && t < static_cast<double>(k)) now.push_back({det, 1, t, 10.0, true});
    std::stable_sort(now.begin(), now.end(),
                     [](const LoopEvent& a, const LoopEvent& b) { return a.time_s < b.time_s; });
    c->begin_step(k, {loops, now});
    if (c->phase() != 0) return static_cast<double>(k);
  }
  return -1;
}

double replayed_green(std::vector<std::pair<int, double>> crossings, double tai0, double tai1) {
  std::sort(crossings.begin(), crossings.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::vector<Actuation> xs;
  for (const auto& [det, t] : crossings) xs.push_back({t, det == 0 ? tai0 : tai1});
  TimeGapParams p{15, 30, 3.0, GreenEndRule::last_vehicle_clears};
  p.min_actuator_to_stopline_s = std::min(tai0, tai1);
  return replay_time_gap_chain(xs, p).green_s;
}

TEST(TimeGapAgreement, ShortApproachHoldsTheGreenUntilItsWindowCloses) {
  // T_a-i 2 s: T_th = 13 s, the first-actuation window [13, 16] ends after minDur 15.
  EXPECT_EQ(controller_green({}, 2, 2), 17.0);
  EXPECT_EQ(replayed_green({}, 2, 2), 17.0);
  // A chain ending with an actuation at 14.5: the vehicle clears at 16.5, but the gap timer
  // runs until 17.5, so the controller ends at 18.
  EXPECT_EQ(controller_green({{0, 14.5}}, 2, 2), 18.0);
  EXPECT_EQ(replayed_green({{0, 14.5}}, 2, 2), 18.0);
  // With T_a-i 6 s nothing changes: minimum green.
  EXPECT_EQ(replayed_green({}, 6, 6), 15.0);
}

class TimeGapAgreementRandom : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(TimeGapAgreementRandom, ControllerAndReplayGiveTheSameGreen) {
  const auto [tai0, tai1] = GetParam();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> when(0.0, 32.0);
  std::uniform_int_distribution<int> count(0, 8), det(0, 1);
  int extended = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<std::pair<int, double>> xs;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) xs.push_back({det(rng), when(rng)});
    const double online = controller_green(xs, tai0, tai1);
    const double replay = replayed_green(xs, tai0, tai1);
    ASSERT_EQ(online, replay) << "trial " << trial << " with " << n << " crossings";
    extended += online > 15.0;
  }
  EXPECT_GT(extended, 50) << "the sample should exercise extended greens";
}

INSTANTIATE_TEST_SUITE_P(Approaches, TimeGapAgreementRandom,
                         ::testing::Values(std::make_pair(6.0, 6.0), std::make_pair(2.0, 2.0), std::make_pair(2.0, 4.0),
                                           std::make_pair(1.0, 6.0), std::make_pair(3.0, 3.0)));

}  // namespace
}  // namespace sasim::sim
