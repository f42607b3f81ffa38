#include "study/advisory_driver.h"

#include <algorithm>
#include <string>

namespace sasim::study {

AdvisoryDriver::AdvisoryDriver(std::vector<Served> served, const TwinConfig& cfg, bool advise,
                               const std::vector<double>& packed_oracle)
    : served_(std::move(served)),
      cfg_(cfg),
      advise_(advise),
      layer_(advisory_setups(served_, cfg, packed_oracle), cfg.predictor, cfg.sas, cfg.advisory) {
  arrivals_.resize(served_.size());
  counted_.resize(served_.size());
  cycle_starts_.resize(served_.size());
  phases_.resize(served_.size());
  spat_open_.assign(served_.size(), std::string::npos);
  for (std::size_t i = 0; i < served_.size(); ++i) {
    signal_to_served_[served_[i].signal] = i;
    for (std::size_t a = 0; a < served_[i].approaches.size(); ++a) {
      const std::pair<std::size_t, int> at{i, static_cast<int>(a)};
      const ServedApproach& ap = served_[i].approaches[a];
      for (int d : ap.counters) counter_[d] = at;
      for (int d : ap.stop_bars) stop_bar_[d] = at;
      for (int d : ap.actuators) actuator_[d] = at;
    }
  }
}

void AdvisoryDriver::observe(double now_s, const std::function<const sim::SignalController&(int)>& signal) {
  for (std::size_t i = 0; i < served_.size(); ++i) {
    const sim::SignalController& c = signal(served_[i].signal);
    layer_.observe_signal(i, {c.phase(), c.phase_start_s(), c.cycle_index(), c.cycle_start_s()}, now_s);
    if (c.cycle_index() >= 0) {
      const auto k = static_cast<std::size_t>(c.cycle_index());
      std::vector<double>& starts = cycle_starts_[i];
      if (starts.size() <= k) starts.resize(k + 1, std::numeric_limits<double>::quiet_NaN());
      starts[k] = c.cycle_start_s();
    }
    auto& ph = phases_[i];
    if (ph.empty() || ph.back().second != c.phase() || ph.back().first != c.phase_start_s())
      ph.emplace_back(c.phase_start_s(), c.phase());
    if (!cfg_.record_spat) continue;
    const std::optional<sas::GreenEndPredictions> p = layer_.green_end(i, now_s);
    std::size_t& open = spat_open_[i];
    if (open != std::string::npos && (!p || p->green_start_s != spat_[open].green_start_s)) {
      // The green broadcast so far has ended, when the phase now shown began.
      for (std::size_t k = open; k < spat_.size(); ++k)
        if (spat_[k].signal == i) spat_[k].actual_end_s = p ? p->green_start_s : c.phase_start_s();
      open = std::string::npos;
    }
    if (!p) continue;
    if (open == std::string::npos) open = spat_.size();
    spat_.push_back({i, now_s, p->green_start_s, 'A', p->a});
    spat_.push_back({i, now_s, p->green_start_s, 'B', p->b});
  }
}

void AdvisoryDriver::fill(RunRecord& r) const {
  r.arrivals_s = arrivals_;
  r.counted = counted_;
  r.cycle_starts_s = cycle_starts_;
  r.phases = phases_;
  r.spat = spat_;
}

std::vector<sas::SpeedCommand> AdvisoryDriver::advise(double now_s, std::span<const EquippedVehicle> vehicles) {
  if (!advise_) return {};
  approaching_.clear();
  for (const EquippedVehicle& v : vehicles) {
    auto it = signal_to_served_.find(v.next_signal);
    auto h = heading_.find(v.key);
    const bool serving = it != signal_to_served_.end();
    // The next signal changed: the vehicle has crossed the one it was advised for.
    if (h != heading_.end() && (!serving || h->second != it->second)) {
      layer_.crossed(v.key, h->second);
      heading_.erase(h);
    }
    if (!serving) continue;
    heading_[v.key] = it->second;
    // On a lane of another phase's movements (a protected left beside the actuated through
    // lanes), it is no vehicle of the actuated green: advice aimed at that green would hold it
    // at its own green, for good.
    const std::vector<int>& unserved = served_[it->second].unserved_lanes;
    if (v.lane >= 0 && std::binary_search(unserved.begin(), unserved.end(), v.lane)) continue;
    // The same holds for a vehicle whose own movement the actuated green does not serve (it is
    // on a lane of the approach but will change to a turning lane), and there is nothing to advise
    // a vehicle whose movement is green in every phase (a free right turn).
    if (!sas::advises_movement(served_[it->second].setup, v.movement)) continue;
    // Its speed now is the one it drove in the last step.
    layer_.report_driven(v.key, v.speed_mps);
    sas::ApproachingVehicle av;
    av.key = v.key;
    av.handle = v.handle;
    av.signal = it->second;
    av.distance_to_stopline_m = v.distance_m;
    av.speed_mps = v.speed_mps;
    av.speed_limit_mps = v.limit_mps;
    av.max_accel_mps2 = v.max_accel_mps2;
    av.decel_mps2 = v.decel_mps2;
    av.movement = v.movement;
    approaching_.push_back(av);
  }
  return layer_.advise(now_s, approaching_);
}

bool AdvisoryDriver::needs_traits(std::span<const sim::LoopEvent> events) const {
  for (const sim::LoopEvent& e : events)
    if (e.entered && counter_.count(e.detector)) return true;
  return false;
}

void AdvisoryDriver::on_events(std::span<const sim::LoopEvent> events,
                               const std::function<std::optional<CountedVehicle>(std::uint64_t)>& traits) {
  for (const sim::LoopEvent& e : events) {
    if (!e.entered) continue;
    if (auto b = stop_bar_.find(e.detector); b != stop_bar_.end())
      layer_.on_stop_line(b->second.first, b->second.second);
    if (auto a = actuator_.find(e.detector); a != actuator_.end())
      layer_.on_actuator(a->second.first, a->second.second, e.vehicle, e.time_s);
  }
  for (const sim::LoopEvent& e : events) {
    if (!e.entered) continue;
    auto c = counter_.find(e.detector);
    if (c == counter_.end()) continue;
    const std::optional<CountedVehicle> v = traits(e.vehicle);
    if (!v) continue;
    const auto [i, approach] = c->second;
    // Every vehicle counts for the predictor (the infrastructure sees them all); only equipped
    // ones get advice.
    layer_.on_counter(i, approach, e.vehicle, e.time_s, e.speed_mps, assumed_accel_mps2(cfg_, v->traits.max_accel_mps2),
                      advise_ && v->traits.equipped);
    arrivals_[i].push_back(projected_arrival_s(served_[i], approach, e.time_s));
    counted_[i].emplace(e.vehicle, v->fuel_mg);
  }
}

}  // namespace sasim::study
