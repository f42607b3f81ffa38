#include "predictor/algorithm_a.h"

#include <algorithm>
#include <limits>
#include <set>
#include <span>
#include <stdexcept>

namespace sasim::predictor {

double actuator_to_stopline_s(const ApproachSpec& approach) {
  // The shared whole-second rounding keeps e.g. 75 m at 12.5 m/s at 6 s despite division noise.
  return sim::ceil_to_step_s(approach.actuator_to_stopline_m / approach.speed_limit_mps);
}

std::vector<std::string> validate(const ActuatedPhase& spec) {
  std::vector<std::string> errors;
  const sim::TimeGapParams& g = spec.gap;
  if (!(g.min_dur_s >= 0.0)) errors.push_back("gap.min_dur_s must be >= 0");
  if (!(g.max_dur_s >= g.min_dur_s)) errors.push_back("gap.max_dur_s must be >= gap.min_dur_s");
  if (!(g.min_gap_s > 0.0)) errors.push_back("gap.min_gap_s must be > 0");
  if (!(spec.cycle_s >= g.max_dur_s)) errors.push_back("cycle_s must be >= gap.max_dur_s");
  if (spec.approaches.empty()) errors.push_back("approaches must not be empty");
  std::set<int> keys;
  for (const ApproachSpec& a : spec.approaches) {
    const std::string name = "approach " + std::to_string(a.approach);
    if (!keys.insert(a.approach).second) errors.push_back(name + ": duplicate key");
    if (!(a.counter_to_actuator_m >= 0.0)) errors.push_back(name + ": counter_to_actuator_m must be >= 0");
    if (!(a.actuator_to_stopline_m >= 0.0)) errors.push_back(name + ": actuator_to_stopline_m must be >= 0");
    if (!(a.speed_limit_mps > 0.0)) errors.push_back(name + ": speed_limit_mps must be > 0");
    if (a.lanes < 1) errors.push_back(name + ": lanes must be >= 1");
  }
  return errors;
}

AlgorithmA::AlgorithmA(ActuatedPhase spec, AlgorithmAOptions options) : spec_(std::move(spec)), options_(options) {
  const std::vector<std::string> errors = validate(spec_);
  if (!errors.empty()) throw std::invalid_argument("AlgorithmA: " + errors.front());
  ratios_.resize(spec_.approaches.size());
  // The same bound on the green's end as the controller, from the shortest approach.
  for (const ApproachSpec& a : spec_.approaches)
    spec_.gap.min_actuator_to_stopline_s = std::min(spec_.gap.min_actuator_to_stopline_s, actuator_to_stopline_s(a));
  scale_.assign(spec_.approaches.size(), 1.0);
  green_estimate_s_ = sim::replay_time_gap_chain({}, spec_.gap).green_s;
}

const ApproachSpec& AlgorithmA::approach_spec(int approach) const {
  for (const ApproachSpec& a : spec_.approaches) {
    if (a.approach == approach) return a;
  }
  throw std::out_of_range("AlgorithmA: unknown approach " + std::to_string(approach));
}

void AlgorithmA::on_green_start(double time_s) { on_green_start(time_s, cycle_ + 1); }

void AlgorithmA::on_green_start(double time_s, std::int64_t cycle) { on_green_start(time_s, cycle, {}); }

void AlgorithmA::on_green_start(double time_s, std::int64_t cycle, const std::vector<int>& queued) {
  // Counter records live for one cycle only (paper, Sec. II-A).
  stored_.clear();
  queue_tail_s_.assign(spec_.approaches.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < queued.size() && i < spec_.approaches.size() && options_.queue_model == QueueModel::fifo;
       ++i) {
    // The n-th queued vehicle leaves the stop line about startup + n * headway into the green,
    // T_a-i after passing the actuator. Those still upstream of it then actuate: they enter the
    // chain as vehicles of their own (never labelled, the predictor has no record of them).
    const ApproachSpec& ap = spec_.approaches[i];
    const double tai = actuator_to_stopline_s(ap);
    const double headway_s = options_.discharge_headway_s / ap.lanes;
    for (int j = 1; j <= queued[i]; ++j) {
      Stored q;
      q.vehicle = std::numeric_limits<std::uint64_t>::max() -
                  static_cast<std::uint64_t>(i * 100000 + static_cast<std::size_t>(j));
      q.approach = ap.approach;
      q.t_est_s = q.t_free_s = options_.startup_lost_s + j * headway_s - tai;
      q.counter_s = -std::numeric_limits<double>::infinity();
      q.tai_s = tai;
      q.queued = true;
      stored_.push_back(q);
    }
    if (queued[i] > 0) queue_tail_s_[i] = stored_.back().t_est_s;
  }
  std::stable_sort(stored_.begin(), stored_.end(), [](const Stored& x, const Stored& y) {
    return x.t_est_s != y.t_est_s ? x.t_est_s < y.t_est_s : x.vehicle < y.vehicle;
  });
  cycle_ = cycle;
  green_start_s_ = time_s;
  in_green_ = true;
  const sim::ChainOutcome empty = sim::replay_time_gap_chain({}, spec_.gap);
  green_estimate_s_ = empty.green_s;
  predicted_termination_ = empty.termination;
  if (!stored_.empty()) relabel(0, time_s);
}

void AlgorithmA::on_green_end(double /*time_s*/) { in_green_ = false; }

std::size_t approach_index(const ActuatedPhase& spec, int approach) {
  for (std::size_t i = 0; i < spec.approaches.size(); ++i)
    if (spec.approaches[i].approach == approach) return i;
  throw std::out_of_range("AlgorithmA: unknown approach " + std::to_string(approach));
}

double AlgorithmA::travel_scale(int approach) const { return scale_[approach_index(spec_, approach)]; }

void AlgorithmA::on_actuator(std::uint64_t vehicle, int approach, double time_s) {
  if (!options_.calibrate_travel) return;
  const std::size_t ai = approach_index(spec_, approach);
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    const Pending& p = pending_[k];
    if (p.vehicle != vehicle || p.approach != approach) continue;
    const double ratio = (time_s - p.counter_time_s) / p.travel_s;
    pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(k));
    // Only vehicles told PASS drive freely: a WAIT may have been advised to slow down, and one
    // counted before the green stood in the red queue.
    const std::optional<Label> l = label(vehicle);
    if (!l || *l != Label::pass) return;
    // Vehicles held up by a queue say nothing about free driving; the queue model handles those.
    if (!(ratio > 0.5 && ratio < 1.5)) return;
    auto& r = ratios_[ai];
    r.push_back(ratio);
    if (r.size() > options_.calibration_window) r.erase(r.begin());
    std::vector<double> sorted = r;
    std::sort(sorted.begin(), sorted.end());
    scale_[ai] = sorted[sorted.size() / 2];
    return;
  }
}

void AlgorithmA::on_counter(const CounterEvent& event) {
  const ApproachSpec& a = approach_spec(event.approach);
  const double raw_travel_s = travel_time_s(a.counter_to_actuator_m, event.speed_mps, a.speed_limit_mps,
                                            event.max_accel_mps2, options_.overspeed);
  if (options_.calibrate_travel && raw_travel_s > 0) {
    // Every vehicle calibrates, whether or not it is predicted (it may be counted at red).
    std::erase_if(pending_, [&](const Pending& p) {
      return p.vehicle == event.vehicle || event.time_s - p.counter_time_s > 300.0;
    });
    pending_.push_back({event.vehicle, event.approach, event.time_s, raw_travel_s});
  }
  if (!in_green_) return;  // outside the green the residual to the next green is known exactly
  const double t_count_s = event.time_s - green_start_s_;
  const double t_travel_s =
      raw_travel_s * (options_.calibrate_travel ? scale_[approach_index(spec_, event.approach)] : 1.0);
  Stored s;
  s.vehicle = event.vehicle;
  s.approach = a.approach;
  s.t_est_s = t_count_s + t_travel_s;
  s.t_free_s = s.t_est_s;
  s.counter_s = t_count_s;
  s.tai_s = actuator_to_stopline_s(a);
  // A second crossing by the same vehicle in one green replaces the first estimate.
  std::erase_if(stored_, [&](const Stored& x) { return x.vehicle == event.vehicle; });
  const auto key_less = [](const Stored& x, const Stored& y) {
    return x.t_est_s != y.t_est_s ? x.t_est_s < y.t_est_s : x.vehicle < y.vehicle;
  };
  stored_.insert(std::upper_bound(stored_.begin(), stored_.end(), s, key_less), s);
  if (options_.queue_model == QueueModel::fifo) apply_queue();
  relabel(event.vehicle, event.time_s);
}

void AlgorithmA::apply_queue() {
  for (std::size_t ai = 0; ai < spec_.approaches.size(); ++ai) {
    const int key = spec_.approaches[ai].approach;
    const double headway_s = options_.discharge_headway_s / spec_.approaches[ai].lanes;
    std::vector<Stored*> mine;
    for (Stored& x : stored_)
      if (x.approach == key && !x.queued) mine.push_back(&x);
    // First in, first out: the order of counter crossings is the order at the actuator.
    std::stable_sort(mine.begin(), mine.end(), [](const Stored* x, const Stored* y) {
      return x->counter_s != y->counter_s ? x->counter_s < y->counter_s : x->vehicle < y->vehicle;
    });
    double prev = ai < queue_tail_s_.size() ? queue_tail_s_[ai] : -std::numeric_limits<double>::infinity();
    for (Stored* x : mine) {
      x->t_est_s = std::max(x->t_free_s, prev + headway_s);
      prev = x->t_est_s;
    }
  }
  std::stable_sort(stored_.begin(), stored_.end(), [](const Stored& x, const Stored& y) {
    return x.t_est_s != y.t_est_s ? x.t_est_s < y.t_est_s : x.vehicle < y.vehicle;
  });
}

void AlgorithmA::relabel(std::uint64_t subject, double now_s) {
  std::vector<Label> verdict(stored_.size(), Label::wait);
  double green_s = 0.0;
  sim::Termination termination = sim::Termination::omit;
  // Replays the shared rule over the stored crossings at `indices` (already in time order).
  const auto replay = [&](const std::vector<std::size_t>& indices) {
    std::vector<sim::Actuation> xs;
    xs.reserve(indices.size());
    for (std::size_t k : indices) xs.push_back({stored_[k].t_est_s, stored_[k].tai_s});
    const sim::ChainOutcome out = sim::replay_time_gap_chain(xs, spec_.gap);
    for (std::size_t m = 0; m < indices.size(); ++m) {
      verdict[indices[m]] = sim::crossing_passes(xs, m, out, spec_.gap) ? Label::pass : Label::wait;
    }
    return out;
  };
  if (options_.sort_scope == SortScope::phase) {
    std::vector<std::size_t> all(stored_.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    const sim::ChainOutcome out = replay(all);
    green_s = out.green_s;
    termination = out.termination;
  } else {
    bool first = true;
    for (const ApproachSpec& a : spec_.approaches) {
      std::vector<std::size_t> mine;
      for (std::size_t k = 0; k < stored_.size(); ++k) {
        if (stored_[k].approach == a.approach) mine.push_back(k);
      }
      const sim::ChainOutcome out = replay(mine);
      // The phase stays green while any approach holds it; a tie keeps the stronger termination.
      if (first || out.green_s > green_s || (out.green_s == green_s && out.termination > termination)) {
        green_s = out.green_s;
        termination = out.termination;
        first = false;
      }
    }
  }
  green_estimate_s_ = green_s;
  predicted_termination_ = termination;
  for (std::size_t k = 0; k < stored_.size(); ++k) {
    Stored& s = stored_[k];
    if (s.queued) continue;
    const bool is_subject = s.vehicle == subject;
    if (!is_subject) {
      if (!options_.relabel_stored) continue;
      if (s.label == verdict[k] && s.green_estimate_s == green_s) continue;
    }
    s.label = verdict[k];
    s.green_estimate_s = green_s;
    history_.push_back({s.vehicle, s.approach, now_s, verdict[k], s.t_est_s, green_s, cycle_});
  }
}

std::optional<Label> AlgorithmA::label(std::uint64_t vehicle) const {
  for (const Stored& s : stored_) {
    if (s.vehicle == vehicle && !s.queued) return s.label;
  }
  return std::nullopt;
}

std::optional<double> AlgorithmA::t_est_s(std::uint64_t vehicle) const {
  for (const Stored& s : stored_) {
    if (s.vehicle == vehicle && !s.queued) return s.t_est_s;
  }
  return std::nullopt;
}

}  // namespace sasim::predictor
