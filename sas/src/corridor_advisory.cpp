#include "sas/corridor_advisory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "predictor/kinematics.h"

namespace sasim::sas {

CorridorAdvisory::CorridorAdvisory(std::vector<SignalSetup> setups, PredictorChoice choice, SasParams params,
                                   AdvisoryOptions options)
    : choice_(choice), params_(params), options_(options) {
  for (SignalSetup& s : setups) {
    SignalState st;
    st.a = std::make_unique<predictor::AlgorithmA>(s.phase, choice.a_options);
    st.b = std::make_unique<predictor::AlgorithmB>(s.phase.gap.min_dur_s, s.prior_green_s);
    st.oracle = std::make_unique<predictor::OraclePredictor>(s.oracle_green_s);
    st.in_segment.assign(s.phase.approaches.size(), 0);
    st.entered.assign(s.phase.approaches.size(), 0);
    st.left.assign(s.phase.approaches.size(), 0);
    s.counts_queue.resize(s.phase.approaches.size(), false);
    st.setup = std::move(s);
    signals_.push_back(std::move(st));
  }
}

const std::vector<predictor::LabelRecord>& CorridorAdvisory::algorithm_a_history(std::size_t s) const {
  return signals_.at(s).a->history();
}

void CorridorAdvisory::observe_signal(std::size_t s, const SignalObservation& obs, double now_s) {
  SignalState& st = signals_.at(s);
  (void)now_s;
  st.cycle_start_s = obs.cycle_start_s;
  st.phase = obs.phase;
  st.phase_start_s = obs.phase_start_s;
  const bool green_now = obs.phase == st.setup.actuated_phase;
  if (st.in_green && (!green_now || obs.phase_start_s != st.green_start_s)) {
    // The green that was running has ended at the start of the phase now shown.
    const double end_s = green_now ? obs.phase_start_s : obs.phase_start_s;
    GreenOutcome g;
    g.signal = s;
    g.cycle = st.cycle;
    g.start_s = st.green_start_s;
    g.actual_s = end_s - st.green_start_s;
    g.algorithm_a_s = st.a->green_estimate_s();
    g.algorithm_b08_s = st.b08_s;
    g.algorithm_b01_s = st.b01_s;
    g.oracle_s = st.cycle >= 0 && static_cast<std::size_t>(st.cycle) < st.oracle->cycle_count()
                     ? st.oracle->green_s(st.cycle)
                     : std::numeric_limits<double>::quiet_NaN();
    greens_.push_back(g);
    st.a->on_green_end(end_s);
    st.b->update(g.actual_s);
    st.in_green = false;
  }
  if (green_now && !st.in_green) {
    st.in_green = true;
    st.green_start_s = obs.phase_start_s;
    st.cycle = obs.cycle;
    // Vehicles still between counter and stop line at green start form the queue ahead.
    std::vector<int> queued(st.in_segment.size(), 0);
    for (std::size_t a = 0; a < queued.size(); ++a)
      if (st.setup.counts_queue[a]) queued[a] = std::max(0, st.in_segment[a]);
    st.a->on_green_start(obs.phase_start_s, obs.cycle, queued);
    st.b_prediction_s = st.b->predict_green_s(choice_.eta);
    st.b08_s = st.b->predict_green_s(0.8);
    st.b01_s = st.b->predict_green_s(0.1);
  }
}

std::optional<GreenEndPredictions> CorridorAdvisory::green_end(std::size_t s, double now_s) const {
  const SignalState& st = signals_.at(s);
  if (!st.in_green) return std::nullopt;
  const sim::TimeGapParams& gap = st.setup.phase.gap;
  GreenEndPredictions out;
  out.green_start_s = st.green_start_s;
  // Algorithm A. A vehicle crossing a counter now reaches an actuator no earlier than the
  // shortest counter-to-actuator run at the limit allows; once that is after the replayed end,
  // no vehicle still to be counted can extend the chain and the end is settled.
  const double a_end = std::max(now_s, st.green_start_s + st.a->green_estimate_s());
  double soonest_s = std::numeric_limits<double>::infinity();
  for (const predictor::ApproachSpec& ap : st.setup.phase.approaches)
    soonest_s = std::min(soonest_s, ap.counter_to_actuator_m / ap.speed_limit_mps);
  const bool settled = now_s + soonest_s >= a_end;
  out.a.likely_end_s = a_end;
  out.a.min_end_s = settled ? a_end : std::min(a_end, std::max(now_s, st.green_start_s + gap.min_dur_s));
  out.a.max_end_s = settled ? a_end : std::max(a_end, st.green_start_s + gap.max_dur_s);
  out.a.confidence = std::numeric_limits<double>::quiet_NaN();
  // Algorithm B: quantiles of F given that the green has lasted until now.
  const predictor::AlgorithmB& b = *st.b;
  const double lasted = b.cdf(now_s - st.green_start_s - b.min_dur_s());
  if (b.total_weight() <= 0.0) {
    const double t = std::max(now_s, st.green_start_s + b.min_dur_s());  // no distribution yet: minDur
    out.b = {t, t, t, std::numeric_limits<double>::quiet_NaN()};
  } else if (lasted >= 1.0) {
    out.b = {now_s, now_s, now_s, std::numeric_limits<double>::quiet_NaN()};  // longer than every green F holds
  } else {
    auto at = [&](double p) {
      return std::max(now_s, st.green_start_s + b.predict_green_s(lasted + p * (1.0 - lasted)));
    };
    out.b.min_end_s = at(0.1);
    out.b.likely_end_s = at(0.5);
    out.b.max_end_s = at(0.9);
    // P(min <= G <= max | G > elapsed): the atoms from min to max, over the mass still possible.
    const double below_min = b.cdf(out.b.min_end_s - st.green_start_s - b.min_dur_s() - 1e-9);
    const double to_max = b.cdf(out.b.max_end_s - st.green_start_s - b.min_dur_s());
    out.b.confidence = (to_max - std::max(below_min, lasted)) / (1.0 - lasted);
  }
  return out;
}

double CorridorAdvisory::predicted_green_s(const SignalState& st) const {
  switch (choice_.kind) {
    case PredictorKind::algorithm_a:
      return st.a->green_estimate_s();
    case PredictorKind::algorithm_b:
      return st.b_prediction_s;
    case PredictorKind::oracle:
      if (st.cycle >= 0 && static_cast<std::size_t>(st.cycle) < st.oracle->cycle_count())
        return st.oracle->green_s(st.cycle);
      return st.a->green_estimate_s();
  }
  return st.setup.phase.gap.min_dur_s;
}

bool advises_movement(const SignalSetup& setup, int movement) {
  if (movement < 0 || static_cast<std::size_t>(movement) >= setup.movement_actuated.size() ||
      static_cast<std::size_t>(movement) >= setup.movement_phases.size())
    return true;
  const auto m = static_cast<std::size_t>(movement);
  return setup.movement_actuated[m] && setup.movement_phases[m].size() + 1 < setup.phase_min_s.size();
}

const std::vector<int>& CorridorAdvisory::serving(const SignalState& st, int approach, int movement) const {
  const SignalSetup& su = st.setup;
  if (movement >= 0 && static_cast<std::size_t>(movement) < su.movement_phases.size())
    return su.movement_phases[static_cast<std::size_t>(movement)];
  static const std::vector<int> none;
  const auto a = static_cast<std::size_t>(approach);
  return a < su.serving_phases.size() ? su.serving_phases[a] : none;
}

std::vector<GreenWindow> CorridorAdvisory::windows(const SignalState& st, const std::vector<int>& serve,
                                                   bool include_current, double now_s) const {
  std::vector<GreenWindow> w;
  const double cycle = st.setup.phase.cycle_s;
  const double min_dur = st.setup.phase.gap.min_dur_s;
  if (st.in_green && include_current) w.push_back({st.green_start_s, st.green_start_s + predicted_green_s(st)});
  // The next actuated greens start on the cycle grid; they last at least minDur.
  double next = st.in_green ? st.green_start_s + cycle : st.cycle_start_s + cycle;
  for (int k = 0; k < 2; ++k, next += cycle) w.push_back({next, next + min_dur});
  const std::vector<GreenWindow> more = serving_windows(st, serve, include_current, now_s);
  if (more.empty()) return w;
  w.insert(w.end(), more.begin(), more.end());
  std::sort(w.begin(), w.end(), [](const GreenWindow& x, const GreenWindow& y) { return x.start_s < y.start_s; });
  std::vector<GreenWindow> merged;
  for (const GreenWindow& g : w) {
    if (!merged.empty() && g.start_s <= merged.back().end_s)
      merged.back().end_s = std::max(merged.back().end_s, g.end_s);
    else
      merged.push_back(g);
  }
  return merged;
}

std::vector<GreenWindow> CorridorAdvisory::serving_windows(const SignalState& st, const std::vector<int>& serve,
                                                           bool include_current, double now_s) const {
  const SignalSetup& su = st.setup;
  const int n = static_cast<int>(su.phase_min_s.size());
  const int p = su.actuated_phase;
  std::vector<GreenWindow> out;
  if (!options_.approach_greens || serve.empty() || st.phase < 0 || st.phase >= n || p < 0 || p >= n) return out;
  struct Segment {
    double start_s, end_s;
    double reach_end_s;  ///< the latest the phase may end: what a vehicle may still try to reach
    bool green, other;   ///< the approach may cross; in one of its other greens
  };
  // The phases from the one shown to the end of the next cycle, each at its shortest from now; a
  // cycle starts with the actuated green on the grid, and its coordinated phase takes the rest.
  std::vector<Segment> segments;
  for (int c = 0; c < 2; ++c) {
    const double cycle_end_s = st.cycle_start_s + (c + 1) * su.phase.cycle_s;
    double t = st.cycle_start_s + c * su.phase.cycle_s;
    int coordinated = -1;
    for (int r = c == 0 ? (st.phase - p + n) % n : 0; r < n; ++r) {
      const int q = (p + r) % n;
      const bool shown = c == 0 && q == st.phase;
      const double start_s = shown ? st.phase_start_s : t;
      double end_s = start_s + su.phase_min_s[static_cast<std::size_t>(q)];
      if (shown) end_s = std::max(now_s, q == p && st.in_green ? st.green_start_s + predicted_green_s(st) : end_s);
      const bool other = std::find(serve.begin(), serve.end(), q) != serve.end();
      // The running actuated green is left out when the vehicle was told it will miss it.
      const bool green = other || (q == p && !(shown && st.in_green && !include_current));
      if (q == su.coordinated_phase) coordinated = static_cast<int>(segments.size());
      const double reach_end_s = std::max(end_s, start_s + (static_cast<std::size_t>(q) < su.phase_max_s.size()
                                                                ? su.phase_max_s[static_cast<std::size_t>(q)]
                                                                : 0.0));
      segments.push_back({start_s, end_s, q == p ? end_s : reach_end_s, green, other});
      t = end_s;
    }
    const double slack_s = cycle_end_s - t;
    if (coordinated >= 0 && slack_s > 0) {
      Segment& co = segments[static_cast<std::size_t>(coordinated)];
      co.end_s += slack_s;
      co.reach_end_s = std::max(co.reach_end_s, co.end_s);
      for (std::size_t k = static_cast<std::size_t>(coordinated) + 1; k < segments.size(); ++k)
        segments[k].start_s += slack_s, segments[k].end_s += slack_s, segments[k].reach_end_s += slack_s;
    }
  }
  // Runs of green phases that hold one of the approach's other greens (the actuated greens alone
  // are windows already).
  std::optional<GreenWindow> run;
  bool holds_other = false;
  for (const Segment& g : segments) {
    if (g.green) {
      if (!run) run = GreenWindow{g.start_s, g.reach_end_s};
      run->end_s = std::max(g.end_s, g.reach_end_s);
      holds_other = holds_other || g.other;
      continue;
    }
    if (run && holds_other) out.push_back(*run);
    run.reset();
    holds_other = false;
  }
  if (run && holds_other) out.push_back(*run);
  return out;
}

predictor::Label CorridorAdvisory::label_for(const SignalState& st, std::uint64_t key, double distance_m,
                                             double speed_mps, double limit_mps, double max_accel_mps2,
                                             double now_s) const {
  switch (choice_.kind) {
    case PredictorKind::algorithm_a:
      return st.a->label(key).value_or(predictor::Label::wait);
    case PredictorKind::algorithm_b:
      return st.b->label(distance_m, speed_mps, limit_mps, max_accel_mps2, st.green_start_s, now_s, choice_.eta);
    case PredictorKind::oracle: {
      const double arrival = now_s + predictor::travel_time_s(distance_m, speed_mps, limit_mps, max_accel_mps2);
      if (st.cycle >= 0 && static_cast<std::size_t>(st.cycle) < st.oracle->cycle_count())
        return st.oracle->label_by_arrival(st.cycle, st.green_start_s, arrival);
      return predictor::Label::wait;
    }
  }
  return predictor::Label::wait;
}

void CorridorAdvisory::on_counter(std::size_t s, int approach, std::uint64_t key, double time_s, double speed_mps,
                                  double max_accel_mps2, bool equipped) {
  SignalState& st = signals_.at(s);
  ++st.in_segment.at(static_cast<std::size_t>(approach));
  const std::int64_t sequence = st.entered.at(static_cast<std::size_t>(approach))++;
  if (st.in_green) st.a->on_counter({key, approach, time_s, speed_mps, max_accel_mps2});
  if (!equipped) return;
  Tracked t;
  t.signal = s;
  t.approach = approach;
  t.sequence = sequence;
  t.counter_time_s = time_s;
  t.issued_at_s = time_s;
  if (st.in_green) {
    const auto& ap = st.setup.phase.approaches.at(static_cast<std::size_t>(approach));
    t.label = label_for(st, key, st.setup.counter_to_stopline_m.at(static_cast<std::size_t>(approach)), speed_mps,
                        ap.speed_limit_mps, max_accel_mps2, time_s);
    t.cycle = st.cycle;
  } else {
    // Outside the actuated green the next green is on the cycle grid: no label is needed.
    t.cycle = st.cycle + 1;
  }
  t.advisor = std::make_unique<Advisor>(params_);
  advised_.push_back(key);
  auto it = tracked_.find(key);
  if (it != tracked_.end() && it->second.advisor) retired_replans_ += it->second.advisor->replans();
  tracked_[key] = std::move(t);
}

void CorridorAdvisory::on_actuator(std::size_t s, int approach, std::uint64_t key, double time_s) {
  signals_.at(s).a->on_actuator(key, approach, time_s);
}

void CorridorAdvisory::on_stop_line(std::size_t s, int approach) {
  SignalState& st = signals_.at(s);
  --st.in_segment.at(static_cast<std::size_t>(approach));
  ++st.left.at(static_cast<std::size_t>(approach));
}

double CorridorAdvisory::queue_delay_s(const SignalState& st, const Tracked& t) const {
  const auto a = static_cast<std::size_t>(t.approach);
  if (!options_.queue_aware_targets || !st.setup.counts_queue[a]) return 0.0;
  const std::int64_t ahead = std::max<std::int64_t>(0, t.sequence - st.left[a]);
  if (ahead == 0) return 0.0;
  // The queue ahead leaves over all the approach's lanes at once.
  const int lanes = std::max(1, st.setup.phase.approaches.at(a).lanes);
  return options_.startup_lost_s + static_cast<double>(ahead) * options_.discharge_headway_s / lanes;
}

std::vector<SpeedCommand> CorridorAdvisory::advise(double now_s, std::span<const ApproachingVehicle> vehicles) {
  std::vector<SpeedCommand> out;
  for (const ApproachingVehicle& v : vehicles) {
    auto it = tracked_.find(v.key);
    if (it == tracked_.end() || it->second.signal != v.signal || !it->second.advisor) continue;
    Tracked& t = it->second;
    const SignalState& st = signals_[v.signal];
    // Algorithm A re-labels as later counter events extend or break the chain.
    if (choice_.kind == PredictorKind::algorithm_a && st.in_green && t.cycle == st.cycle && t.label) {
      const auto now_label = st.a->label(v.key);
      if (now_label && *now_label != *t.label) {
        t.label = now_label;
        t.issued_at_s = now_s;
      }
    }
    Advice advice = Advice::none;
    const bool about_running_green = st.in_green && t.cycle == st.cycle && t.label.has_value();
    if (about_running_green) advice = *t.label == predictor::Label::pass ? Advice::pass : Advice::wait;
    // A vehicle the predictor has no label for in this green (it crossed the counter before the
    // green began, or was labelled for an earlier green it missed: typically queued) is not held
    // back from the green it is queued for. Holding it would leave gaps at the actuator and end
    // the green early (beyond the paper, which leaves congestion out).
    if (st.in_green && !about_running_green) advice = Advice::pass;
    VehicleState view;
    view.time_s = now_s;
    view.distance_to_stopline_m = v.distance_to_stopline_m;
    view.speed_mps = v.speed_mps;
    view.speed_limit_mps = v.speed_limit_mps;
    view.max_accel_mps2 = v.max_accel_mps2;
    view.decel_mps2 = v.decel_mps2;
    // Only a WAIT about the running green rules that green out; a vehicle labelled in an
    // earlier cycle, or not at all, may use it.
    std::vector<GreenWindow> w = windows(st, serving(st, t.approach, v.movement), advice != Advice::wait, now_s);
    if (advice != Advice::pass) {
      // Aim behind the queue ahead: its vehicles leave the stop line one discharge headway apart.
      const double delay = queue_delay_s(st, t);
      std::vector<GreenWindow> shifted;
      for (GreenWindow g : w) {
        // Only a green still to come: in a running one the queue is already moving.
        if (g.start_s > now_s) g.start_s = std::min(g.start_s + delay, g.end_s);
        shifted.push_back(g);
      }
      w = std::move(shifted);
    }
    // A vehicle its leader held below the plan in the last step follows car following until the
    // plan is again the slower of the two (paper: "switch from SAS to the car-following model").
    const bool held = t.advisor->constrained();
    const double cap = t.advisor->step(view, advice, w, 1.0);
    // Advice at or above the limit is no advice: the driver then drives as everybody else
    // (car following with its imperfection); only a slower plan takes over the speed.
    if (!held && std::isfinite(cap) && cap < v.speed_limit_mps - 1e-9) out.push_back({v.handle, cap});
  }
  return out;
}

void CorridorAdvisory::report_driven(std::uint64_t key, double speed_mps) {
  auto it = tracked_.find(key);
  if (it != tracked_.end() && it->second.advisor) it->second.advisor->report_driven_speed(speed_mps);
}

void CorridorAdvisory::crossed(std::uint64_t key, std::size_t s) {
  auto it = tracked_.find(key);
  if (it == tracked_.end() || it->second.signal != s) return;
  const Tracked& t = it->second;
  if (t.label) final_labels_.push_back({key, s, t.cycle, *t.label, t.issued_at_s});
  if (t.advisor) retired_replans_ += t.advisor->replans();
  tracked_.erase(it);
}

std::int64_t CorridorAdvisory::total_replans() const {
  std::int64_t n = retired_replans_;
  for (const auto& [k, t] : tracked_)
    if (t.advisor) n += t.advisor->replans();
  return n;
}

}  // namespace sasim::sas
