#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "sim/signal.h"

namespace sasim::sim {

double effective_cycle_s(const SignalSpec& spec) {
  if (spec.cycle_s > 0.0) return spec.cycle_s;
  double sum = 0.0;
  for (const PhaseSpec& p : spec.phases) sum += p.duration_s;
  return sum;
}

SignalController::SignalController(const SignalSpec& spec, double cycle_s)
    : id_(spec.id), cycle_s_(cycle_s), offset_s_(spec.offset_s) {
  for (const PhaseSpec& p : spec.phases) {
    PhaseInfo info{p.state, p.min_dur_s, p.max_dur_s, p.role};
    if (p.role == PhaseRole::fixed) info.min_dur_s = info.max_dur_s = p.duration_s;
    phases_.push_back(std::move(info));
  }
}

bool SignalController::is_green_phase(int p) const {
  const std::string& s = phases_[static_cast<std::size_t>(p)].state;
  return std::any_of(s.begin(), s.end(), [](char c) { return c == 'G' || c == 'g'; });
}

void SignalController::note_actuation(double since_green_start_s) {
  if (green_running_) running_.actuations_s.push_back(since_green_start_s);
}

void SignalController::switch_to(int next, double time_s, Termination how) {
  if (green_running_) {
    running_.end_s = time_s;
    running_.termination = how;
    greens_.push_back(std::move(running_));
    running_ = GreenRecord{};
    green_running_ = false;
  }
  // Returning to phase 0 starts a cycle; a one-phase program returns to it from itself.
  if (next == 0 && (phase_ != 0 || phases_.size() == 1)) {
    ++cycle_index_;
    cycle_start_s_ = time_s;
  }
  phase_ = next;
  phase_start_s_ = time_s;
  open_green_record();
}

void SignalController::open_green_record() {
  if (!is_green_phase(phase_)) return;
  green_running_ = true;
  running_ = GreenRecord{};
  running_.cycle = cycle_index_;
  running_.phase = phase_;
  running_.start_s = phase_start_s_;
  running_.actuated = phases_[static_cast<std::size_t>(phase_)].role == PhaseRole::actuated;
}

void SignalController::finish(double time_s) {
  // A green still running when the run ends is not terminated by the controller; it is left
  // out of the records so that shares of gap-out and max-out are not biased by the horizon.
  green_running_ = false;
  running_ = GreenRecord{};
  (void)time_s;
}

namespace {

int num_phases(const std::vector<PhaseInfo>& ps) { return static_cast<int>(ps.size()); }

/// Static program: the phase at time t is found from (t - offset) mod cycle.
class FixedTimeController final : public SignalController {
 public:
  FixedTimeController(const SignalSpec& spec, double cycle_s) : SignalController(spec, cycle_s) {
    for (const PhaseSpec& p : spec.phases) durations_s_.push_back(p.duration_s);
    const Position at0 = position(0.0);
    phase_ = at0.phase;
    phase_start_s_ = -at0.into_phase_s;
    cycle_index_ = at0.cycle;
    cycle_start_s_ = at0.cycle_start_s;
    open_green_record();
  }

  void begin_step(std::int64_t step, const DetectorInput&) override {
    const double t = static_cast<double>(step);
    const Position pos = position(t);
    if (pos.phase != phase_ || pos.cycle != cycle_index_) {
      // Walk phase by phase so that every intermediate green is recorded.
      while (phase_ != pos.phase || cycle_index_ != pos.cycle) {
        const int next = (phase_ + 1) % num_phases(phases_);
        switch_to(next, t);
        if (next == 0) cycle_start_s_ = pos.cycle_start_s;
      }
    }
  }

 private:
  struct Position {
    int phase;
    double into_phase_s;
    std::int64_t cycle;
    double cycle_start_s;
  };
  Position position(double t) const {
    const double rel = t - offset_s_;
    const double k = std::floor(rel / cycle_s_);
    double in_cycle = rel - k * cycle_s_;
    int p = 0;
    while (p + 1 < num_phases(phases_) && in_cycle >= durations_s_[static_cast<std::size_t>(p)]) {
      in_cycle -= durations_s_[static_cast<std::size_t>(p)];
      ++p;
    }
    return {p, in_cycle, static_cast<std::int64_t>(k), offset_s_ + k * cycle_s_};
  }
  std::vector<double> durations_s_;
};

/// Sum of the shortest durations of the phases after `p` in the cycle.
double min_after(const std::vector<PhaseInfo>& ps, int p) {
  double sum = 0.0;
  for (int j = p + 1; j < num_phases(ps); ++j) sum += ps[static_cast<std::size_t>(j)].min_dur_s;
  return sum;
}

/// The paper's controller: fixed cycle and phase order; actuated phases follow the time-gap
/// rule between min and max; the coordinated phase takes what is left of the cycle.
class TimeGapController final : public SignalController {
 public:
  TimeGapController(const SignalSpec& spec, const ControllerWiring& w, double cycle_s)
      : SignalController(spec, cycle_s), wiring_(w), min_gap_s_(spec.min_gap_s), rule_(spec.green_end_rule) {
    cycle_start_s_ = offset_s_;
    // Before the first cycle start (positive offset) the program idles in its last phase.
    if (offset_s_ > 0.0) {
      phase_ = num_phases(phases_) - 1;
      phase_start_s_ = 0.0;
      cycle_index_ = -1;
    } else {
      cycle_index_ = 0;
      enter_phase(0, offset_s_);
      open_green_record();
    }
  }

  void begin_step(std::int64_t step, const DetectorInput& in) override {
    const double t = static_cast<double>(step);
    collect_actuations(in);
    if (cycle_index_ < 0) {
      if (t >= offset_s_) {
        cycle_index_ = -1;
        switch_to(0, t);
        enter_phase(0, t);
      }
      return;
    }
    for (int guard = 0; guard < num_phases(phases_); ++guard) {
      Termination how = Termination::omit;
      if (!phase_over(t, how)) break;
      const int next = (phase_ + 1) % num_phases(phases_);
      switch_to(next, t, how);
      enter_phase(next, t);
    }
  }

  /// Actuations of the running actuated green so far (for hosts that display them).
  const std::vector<Actuation>& actuations() const { return acts_; }

 private:
  void enter_phase(int p, double t) {
    phase_ = p;
    phase_start_s_ = t;
    acts_.clear();
    const PhaseInfo& info = phases_[static_cast<std::size_t>(p)];
    const double cycle_end = cycle_start_s_ + cycle_s_;
    const double budget = cycle_end - t - min_after(phases_, p);
    if (info.role == PhaseRole::coordinated) {
      planned_s_ = std::clamp(budget, info.min_dur_s, std::max(info.min_dur_s, budget));
    } else if (info.role == PhaseRole::actuated) {
      planned_s_ = std::min(info.max_dur_s, std::max(info.min_dur_s, budget));
    } else {
      planned_s_ = info.min_dur_s;
    }
  }

  void collect_actuations(const DetectorInput& in) {
    const PhaseInfo& info = phases_[static_cast<std::size_t>(phase_)];
    if (info.role != PhaseRole::actuated || cycle_index_ < 0) return;
    const auto& dets = wiring_.phase_detectors[static_cast<std::size_t>(phase_)];
    for (const LoopEvent& e : in.events) {
      if (!e.entered || e.time_s < phase_start_s_) continue;
      if (std::find(dets.begin(), dets.end(), e.detector) == dets.end()) continue;
      const double tai = wiring_.detector_tai_s[static_cast<std::size_t>(e.detector)];
      const double since = e.time_s - phase_start_s_;
      acts_.push_back({since, tai});
      if (since >= actuation_threshold_s(params(), tai)) note_actuation(since);
    }
    std::stable_sort(acts_.begin(), acts_.end(),
                     [](const Actuation& a, const Actuation& b) { return a.time_s < b.time_s; });
  }

  TimeGapParams params() const {
    const PhaseInfo& info = phases_[static_cast<std::size_t>(phase_)];
    TimeGapParams p{info.min_dur_s, planned_s_, min_gap_s_, rule_};
    for (int d : wiring_.phase_detectors[static_cast<std::size_t>(phase_)])
      p.min_actuator_to_stopline_s =
          std::min(p.min_actuator_to_stopline_s, wiring_.detector_tai_s[static_cast<std::size_t>(d)]);
    return p;
  }

  /// True when the running phase must end at time t; `how` gets the termination reason.
  bool phase_over(double t, Termination& how) const {
    const double elapsed = t - phase_start_s_;
    const PhaseInfo& info = phases_[static_cast<std::size_t>(phase_)];
    if (info.role != PhaseRole::actuated) return elapsed >= planned_s_ - 1e-9;
    const TimeGapParams p = params();
    const ChainOutcome out = replay_time_gap_chain(acts_, p);
    how = out.termination;
    if (elapsed >= p.max_dur_s - 1e-9) {
      if (out.chain_started) how = Termination::max_out;
      return true;
    }
    return elapsed >= out.green_s - 1e-9 && !can_extend(out, elapsed, p);
  }

  /// Whether a crossing not seen yet (at time >= elapsed) could still extend the green: the
  /// chain is alive, or some approach's first-actuation window is still open (a crossing too
  /// late for its own window does not close another's, as in the replayed rule).
  bool can_extend(const ChainOutcome& out, double elapsed, const TimeGapParams& p) const {
    const auto& dets = wiring_.phase_detectors[static_cast<std::size_t>(phase_)];
    for (int d : dets) {
      const double tai = wiring_.detector_tai_s[static_cast<std::size_t>(d)];
      const double latest_s = p.max_dur_s - tai;
      if (elapsed > latest_s) continue;
      if (out.chain_started) {
        if (elapsed <= acts_[out.last_in_chain].time_s + p.min_gap_s) return true;
      } else if (elapsed <= actuation_threshold_s(p, tai) + p.min_gap_s) {
        return true;
      }
    }
    return false;
  }

  ControllerWiring wiring_;
  double min_gap_s_;
  GreenEndRule rule_;
  double planned_s_ = 0.0;
  std::vector<Actuation> acts_;
};

/// SUMO 1.15's type="actuated" logic (MSActuatedTrafficLightLogic), re-evaluated only at its
/// scheduled switch times; times are kept in integer milliseconds as SUMO does.
class SumoActuatedController final : public SignalController {
 public:
  SumoActuatedController(const SignalSpec& spec, const ControllerWiring& w, double cycle_s)
      : SignalController(spec, cycle_s), wiring_(w), params_(spec.sumo) {
    for (const PhaseSpec& p : spec.phases) {
      durations_ms_.push_back(to_ms(p.duration_s));
      min_ms_.push_back(to_ms(p.role == PhaseRole::fixed ? p.duration_s : p.min_dur_s));
      max_ms_.push_back(to_ms(p.role == PhaseRole::fixed ? p.duration_s : p.max_dur_s));
      earliest_end_ms_.push_back(p.earliest_end_s < 0 ? -1 : to_ms(p.earliest_end_s));
      latest_end_ms_.push_back(p.latest_end_s < 0 ? -1 : to_ms(p.latest_end_s));
    }
    cycle_ms_ = to_ms(cycle_s);
    offset_ms_ = to_ms(spec.offset_s);
    // SUMO starts an actuated logic in the phase the offset selects but gives that first phase
    // its full duration (sumo-internals §4.4).
    std::int64_t pos = ((-offset_ms_) % cycle_ms_ + cycle_ms_) % cycle_ms_;
    int p = 0;
    while (p + 1 < num_phases(phases_) && pos >= durations_ms_[static_cast<std::size_t>(p)]) {
      pos -= durations_ms_[static_cast<std::size_t>(p)];
      ++p;
    }
    phase_ = p;
    phase_start_s_ = 0.0;
    phase_start_ms_ = 0;
    last_cycle_start_ms_ = 0;
    // A non-actuated starting phase runs its full duration; an actuated one is still
    // evaluated first at its minimum (both seen in SUMO 1.15).
    const bool starts_actuated =
        min_ms_[static_cast<std::size_t>(p)] != max_ms_[static_cast<std::size_t>(p)] && is_green_phase(p);
    next_eval_ms_ = starts_actuated ? min_ms_[static_cast<std::size_t>(p)] : durations_ms_[static_cast<std::size_t>(p)];
    ended_in_cycle_.assign(phases_.size(), -1);
    open_green_record();
    running_.actuated = starts_actuated;
  }

  void begin_step(std::int64_t step, const DetectorInput& in) override {
    const std::int64_t now_ms = step * 1000;
    for (const LoopEvent& e : in.events) {
      if (!e.entered || !green_running_ || !running_.actuated) continue;
      const auto& dets = wiring_.phase_detectors[static_cast<std::size_t>(phase_)];
      if (std::find(dets.begin(), dets.end(), e.detector) != dets.end()) note_actuation(e.time_s - phase_start_s_);
    }
    if (now_ms < next_eval_ms_) return;
    const std::size_t p = static_cast<std::size_t>(phase_);
    const std::int64_t elapsed = now_ms - phase_start_ms_;
    const bool actuated = min_ms_[p] != max_ms_[p] && is_green_phase(phase_);
    if (actuated && elapsed < max_ms_[p] && latest_ms(now_ms) != 0) {
      const double t = static_cast<double>(now_ms) / 1000.0;
      double gap = std::numeric_limits<double>::infinity();
      for (int d : wiring_.phase_detectors[p]) {
        const LoopState& ls = in.loops[static_cast<std::size_t>(d)];
        const double tsd = ls.vehicles_on > 0 ? 0.0 : t - ls.last_leave_s;
        if (tsd < params_.max_gap_s) gap = std::min(gap, tsd);
      }
      if (gap != std::numeric_limits<double>::infinity()) {
        // Extend: at least to minDur, or until the detector gap would be exceeded.
        std::int64_t d = std::max({min_ms_[p] - elapsed, to_ms(params_.detector_gap_s - gap), std::int64_t{1}});
        if ((elapsed + d) % 1000 != 0) d = ((elapsed + d) / 1000 + 1) * 1000 - elapsed;
        d = std::min(d, max_ms_[p] - elapsed);
        const std::int64_t latest = latest_ms(now_ms);
        if (latest > 0) d = std::min(d, latest);
        next_eval_ms_ = now_ms + d;
        return;
      }
      finish_phase(now_ms, running_.actuations_s.empty() ? Termination::omit : Termination::gap_out);
      return;
    }
    finish_phase(now_ms, actuated ? Termination::max_out : Termination::omit);
  }

 private:
  static std::int64_t to_ms(double s) { return static_cast<std::int64_t>(std::llround(s * 1000.0)); }

  std::int64_t time_in_cycle_ms(std::int64_t now_ms) const {
    if (params_.coordinated) return ((now_ms - offset_ms_) % cycle_ms_ + cycle_ms_) % cycle_ms_;
    return now_ms - last_cycle_start_ms_;
  }
  std::int64_t cycle_number(std::int64_t now_ms) const {
    const std::int64_t rel = now_ms - offset_ms_;
    return rel >= 0 ? rel / cycle_ms_ : (rel - cycle_ms_ + 1) / cycle_ms_;
  }

  /// Time until the phase may end because of earliestEnd (0: may end now).
  std::int64_t earliest_ms(std::int64_t now_ms) const {
    const std::size_t p = static_cast<std::size_t>(phase_);
    if (earliest_end_ms_[p] < 0) return 0;
    const std::int64_t tic = time_in_cycle_ms(now_ms);
    // Once the phase has ended in this cycle, its next earliest end is in the next cycle.
    if (ended_in_cycle_[p] == cycle_number(now_ms)) return earliest_end_ms_[p] + cycle_ms_ - tic;
    return std::max<std::int64_t>(0, earliest_end_ms_[p] - tic);
  }
  /// Time until the phase must end because of latestEnd (-1: no bound).
  std::int64_t latest_ms(std::int64_t now_ms) const {
    const std::size_t p = static_cast<std::size_t>(phase_);
    if (latest_end_ms_[p] < 0) return -1;
    // The bound is the first time after the phase start at which the cycle time reaches the
    // latest end: in the next cycle when the phase started after it. It is measured from the
    // start because in coordinated mode the cycle time wraps around while the phase runs.
    const std::int64_t start_tic = time_in_cycle_ms(phase_start_ms_);
    std::int64_t until = latest_end_ms_[p] - start_tic;
    if (until < 0) until += cycle_ms_;
    return std::max<std::int64_t>(0, until - (now_ms - phase_start_ms_));
  }

  void finish_phase(std::int64_t now_ms, Termination how) {
    ended_in_cycle_[static_cast<std::size_t>(phase_)] = cycle_number(now_ms);
    const int next = (phase_ + 1) % num_phases(phases_);
    if (next == 0) last_cycle_start_ms_ = now_ms;
    switch_to(next, static_cast<double>(now_ms) / 1000.0, how);
    phase_start_ms_ = now_ms;
    const std::size_t n = static_cast<std::size_t>(next);
    // First evaluation after max(minDur, earliest end); a fixed phase simply runs its duration.
    next_eval_ms_ = now_ms + std::max(min_ms_[n], earliest_ms(now_ms));
  }

  ControllerWiring wiring_;
  SumoActuatedParams params_;
  std::vector<std::int64_t> durations_ms_, min_ms_, max_ms_, earliest_end_ms_, latest_end_ms_;
  std::vector<std::int64_t> ended_in_cycle_;
  std::int64_t cycle_ms_ = 0, offset_ms_ = 0;
  std::int64_t phase_start_ms_ = 0, next_eval_ms_ = 0, last_cycle_start_ms_ = 0;
};

}  // namespace

std::unique_ptr<SignalController> make_controller(const SignalSpec& spec, const ControllerWiring& wiring, double dt_s) {
  if (dt_s != 1.0) throw std::invalid_argument("signal controllers run at a 1 s step");
  const double cycle = effective_cycle_s(spec);
  switch (spec.kind) {
    case ControllerKind::fixed_time:
      return std::make_unique<FixedTimeController>(spec, cycle);
    case ControllerKind::time_gap:
      return std::make_unique<TimeGapController>(spec, wiring, cycle);
    case ControllerKind::sumo_actuated:
      return std::make_unique<SumoActuatedController>(spec, wiring, cycle);
  }
  throw std::invalid_argument("unknown controller kind");
}

}  // namespace sasim::sim
