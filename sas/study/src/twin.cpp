#include "study/twin.h"

#include "study/advisory_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <ostream>
#include <unordered_map>

#include "sim/io/results.h"

namespace sasim::study {

const char* to_string(AccelScenario a) {
  switch (a) {
    case AccelScenario::fixed:
      return "fixed";
    case AccelScenario::random_known:
      return "random_known";
    case AccelScenario::random_unknown:
      return "random_unknown";
  }
  return "?";
}

double TwinMeasures::saving_pct(double with, double without) {
  if (!(without > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * (1.0 - with / without);
}

namespace {

bool is_green(char c) { return c == 'G' || c == 'g'; }

}  // namespace

std::vector<int> serving_phases(const sim::SignalSpec& sig, const sim::Network& net, int signal, int actuated_phase,
                                const std::vector<int>& actuators) {
  // The approach's movements: the signal's connections reached from the actuator lanes, down
  // unsignalised links (an actuator may sit a link or two upstream of the stop line).
  std::vector<int> lanes, movements;
  for (int a : actuators) lanes.push_back(net.detectors[static_cast<std::size_t>(a)].lane);
  for (int depth = 0; depth < 4 && !lanes.empty(); ++depth) {
    std::vector<int> next;
    for (int l : lanes)
      for (int c : net.lanes[static_cast<std::size_t>(l)].out) {
        const sim::ConnectionInfo& con = net.connections[static_cast<std::size_t>(c)];
        if (con.signal == signal && con.signal_index >= 0)
          movements.push_back(con.signal_index);
        else if (con.signal < 0 && std::find(next.begin(), next.end(), con.to_lane) == next.end())
          next.push_back(con.to_lane);
      }
    lanes = std::move(next);
  }
  const std::string& axis = sig.phases[static_cast<std::size_t>(actuated_phase)].state;
  std::vector<int> green;  // those the actuated green serves
  for (int m : movements)
    if (static_cast<std::size_t>(m) < axis.size() && is_green(axis[static_cast<std::size_t>(m)]) &&
        std::find(green.begin(), green.end(), m) == green.end())
      green.push_back(m);
  std::vector<int> out;
  if (green.empty()) return out;
  for (std::size_t q = 0; q < sig.phases.size(); ++q) {
    if (static_cast<int>(q) == actuated_phase) continue;
    const std::string& state = sig.phases[q].state;
    if (std::all_of(green.begin(), green.end(), [&](int m) {
          return static_cast<std::size_t>(m) < state.size() && is_green(state[static_cast<std::size_t>(m)]);
        }))
      out.push_back(static_cast<int>(q));
  }
  return out;
}

/// The counter of an actuator is on the actuator's lane, or on a lane leading into it (for short links).
std::vector<Served> discover(const sim::Scenario& sc, const sim::Network& net) {
  std::vector<Served> out;
  const auto& dets = net.detectors;
  const auto& lanes = net.lanes;
  std::unordered_map<std::string, int> det_by_id;
  for (std::size_t d = 0; d < dets.size(); ++d) det_by_id[dets[d].id] = static_cast<int>(d);
  for (std::size_t s = 0; s < sc.signals.size(); ++s) {
    const sim::SignalSpec& sig = sc.signals[s];
    if (sig.kind != sim::ControllerKind::time_gap) continue;
    for (std::size_t p = 0; p < sig.phases.size(); ++p) {
      const sim::PhaseSpec& ph = sig.phases[p];
      if (ph.role != sim::PhaseRole::actuated || ph.actuators.empty()) continue;
      Served sv;
      sv.signal = net.signal_index.at(sig.id);
      sv.name = sig.id;
      sv.actuated_phase = static_cast<int>(p);
      sv.setup.actuated_phase = static_cast<int>(p);
      // The controller caps an actuated phase at what the cycle leaves after the minimum of every
      // later phase; the predictor must replay the rule with the same cap.
      double later_min_s = 0.0;
      for (std::size_t q = p + 1; q < sig.phases.size(); ++q)
        later_min_s += sig.phases[q].role == sim::PhaseRole::fixed ? sig.phases[q].duration_s : sig.phases[q].min_dur_s;
      double earlier_s = 0.0;
      for (std::size_t q = 0; q < p; ++q)
        earlier_s += sig.phases[q].role == sim::PhaseRole::fixed ? sig.phases[q].duration_s : sig.phases[q].min_dur_s;
      const double budget_s = sim::effective_cycle_s(sig) - earlier_s - later_min_s;
      sv.setup.phase.gap = {ph.min_dur_s, std::min(ph.max_dur_s, std::max(ph.min_dur_s, budget_s)), sig.min_gap_s,
                            sig.green_end_rule};
      sv.setup.phase.cycle_s = sim::effective_cycle_s(sig);
      for (std::size_t q = 0; q < sig.phases.size(); ++q) {
        const sim::PhaseSpec& x = sig.phases[q];
        sv.setup.phase_min_s.push_back(x.role == sim::PhaseRole::fixed ? x.duration_s : x.min_dur_s);
        sv.setup.phase_max_s.push_back(x.role == sim::PhaseRole::fixed ? x.duration_s : x.max_dur_s);
        if (x.role == sim::PhaseRole::coordinated && sv.setup.coordinated_phase < 0)
          sv.setup.coordinated_phase = static_cast<int>(q);
      }
      {
        std::map<int, bool> served_lane;  // lane -> one of its movements is green in the actuated phase
        for (const sim::ConnectionInfo& con : net.connections) {
          if (con.signal != sv.signal || con.signal_index < 0) continue;
          bool& g = served_lane[con.from_lane];
          g = g || (static_cast<std::size_t>(con.signal_index) < ph.state.size() &&
                    is_green(ph.state[static_cast<std::size_t>(con.signal_index)]));
        }
        for (const auto& [lane, g] : served_lane)
          if (!g) sv.unserved_lanes.push_back(lane);
      }
      // Which counters feed which actuators: a counter upstream on the actuator's own lane (the
      // first such), else the counters on the lanes leading into it (for short links).
      struct Feed {
        int counter = 0, actuator = 0;
        double to_actuator_m = 0.0;
      };
      std::vector<Feed> feeds;
      std::vector<int> fed_actuators;  // in the phase's order
      for (const std::string& aid : ph.actuators) {
        const int a = det_by_id.at(aid);
        const sim::DetectorInfo& act = dets[static_cast<std::size_t>(a)];
        const std::size_t before = feeds.size();
        for (std::size_t d = 0; d < dets.size() && feeds.size() == before; ++d) {
          const sim::DetectorInfo& c = dets[d];
          if (c.role == sim::DetectorRole::counter && c.signal == act.signal && c.lane == act.lane &&
              c.pos_m < act.pos_m)
            feeds.push_back({static_cast<int>(d), a, act.pos_m - c.pos_m});
        }
        if (feeds.size() == before) {
          for (int f : lanes[static_cast<std::size_t>(act.lane)].in) {
            for (std::size_t d = 0; d < dets.size(); ++d) {
              const sim::DetectorInfo& c = dets[d];
              if (c.role != sim::DetectorRole::counter || c.signal != act.signal || c.lane != f) continue;
              feeds.push_back(
                  {static_cast<int>(d), a, lanes[static_cast<std::size_t>(f)].length_m - c.pos_m + act.pos_m});
              break;
            }
          }
        }
        if (feeds.size() > before) fed_actuators.push_back(a);
      }
      // Approaches: the connected groups of counters and actuators, in the order of their first actuator.
      std::unordered_map<int, int> group;             // detector -> approach
      std::vector<std::vector<std::size_t>> members;  // approach -> feeds
      for (int a : fed_actuators) {
        if (group.count(a)) continue;
        const int g = static_cast<int>(members.size());
        members.emplace_back();
        std::vector<int> frontier{a};
        group[a] = g;
        while (!frontier.empty()) {
          const int x = frontier.back();
          frontier.pop_back();
          for (std::size_t k = 0; k < feeds.size(); ++k) {
            const Feed& fd = feeds[k];
            if (fd.counter != x && fd.actuator != x) continue;
            if (std::find(members[g].begin(), members[g].end(), k) == members[g].end()) members[g].push_back(k);
            for (int y : {fd.counter, fd.actuator})
              if (group.emplace(y, g).second) frontier.push_back(y);
          }
        }
      }
      for (std::size_t g = 0; g < members.size(); ++g) {
        ServedApproach ap;
        const Feed* nearest = nullptr;
        for (std::size_t k : members[g]) {
          const Feed& fd = feeds[k];
          if (std::find(ap.counters.begin(), ap.counters.end(), fd.counter) == ap.counters.end())
            ap.counters.push_back(fd.counter);
          if (!nearest || fd.to_actuator_m < nearest->to_actuator_m) nearest = &fd;
        }
        std::sort(ap.counters.begin(), ap.counters.end());
        for (int a : fed_actuators)
          if (group.at(a) == static_cast<int>(g)) ap.actuators.push_back(a);
        // The queue between counters and stop line is known when every lane the counted vehicles
        // can take has a stop bar of this approach (a counter upstream may also feed lanes of
        // other movements, whose vehicles would never be seen leaving).
        bool counts_queue = true;
        std::vector<int> actuator_lanes;
        for (int a : ap.actuators) {
          const sim::DetectorInfo& act = dets[static_cast<std::size_t>(a)];
          actuator_lanes.push_back(act.lane);
          int bar = -1;
          for (std::size_t d = 0; d < dets.size(); ++d)
            if (dets[d].role == sim::DetectorRole::stop_bar && dets[d].lane == act.lane && dets[d].pos_m > act.pos_m)
              bar = static_cast<int>(d);
          if (bar >= 0)
            ap.stop_bars.push_back(bar);
          else
            counts_queue = false;
        }
        for (int c : ap.counters) {
          const int from = dets[static_cast<std::size_t>(c)].lane;
          if (std::find(actuator_lanes.begin(), actuator_lanes.end(), from) != actuator_lanes.end())
            continue;  // on the actuator's lane
          for (std::size_t l = 0; l < lanes.size(); ++l) {
            const auto& fs = lanes[l].in;
            if (std::find(fs.begin(), fs.end(), from) != fs.end() &&
                std::find(actuator_lanes.begin(), actuator_lanes.end(), static_cast<int>(l)) == actuator_lanes.end())
              counts_queue = false;
          }
        }
        const sim::DetectorInfo& act = dets[static_cast<std::size_t>(nearest->actuator)];
        const sim::LaneInfo& al = lanes[static_cast<std::size_t>(act.lane)];
        const double act_to_line = sim::distance_to_stop_line_m(act, al);
        const int key = static_cast<int>(g);
        predictor::ApproachSpec spec{key, nearest->to_actuator_m, act_to_line, al.speed_mps};
        spec.lanes = static_cast<int>(ap.actuators.size());
        sv.setup.phase.approaches.push_back(spec);
        sv.setup.counter_to_stopline_m.push_back(nearest->to_actuator_m + act_to_line);
        sv.setup.counts_queue.push_back(counts_queue);
        sv.setup.serving_phases.push_back(serving_phases(sig, net, sv.signal, static_cast<int>(p), ap.actuators));
        sv.approaches.push_back(std::move(ap));
      }
      for (std::size_t m = 0; m < ph.state.size(); ++m) {
        sv.setup.movement_actuated.push_back(is_green(ph.state[m]));
        std::vector<int> greens;
        for (std::size_t q = 0; q < sig.phases.size(); ++q)
          if (q != p && m < sig.phases[q].state.size() && is_green(sig.phases[q].state[m]))
            greens.push_back(static_cast<int>(q));
        sv.setup.movement_phases.push_back(std::move(greens));
      }
      if (!sv.approaches.empty()) out.push_back(std::move(sv));
      break;  // the paper's model: one actuated axis per signal
    }
  }
  return out;
}

double projected_arrival_s(const Served& s, int approach, double counter_time_s) {
  const auto a = static_cast<std::size_t>(approach);
  return counter_time_s + s.setup.counter_to_stopline_m.at(a) / s.setup.phase.approaches.at(a).speed_limit_mps;
}

namespace {

/// Series `i` of greens packed as [n0, g..., n1, g..., ...].
std::vector<double> oracle_for(const std::vector<double>& packed, std::size_t i) {
  std::size_t at = 0;
  for (std::size_t k = 0; at < packed.size(); ++k) {
    const auto n = static_cast<std::size_t>(packed[at]);
    if (k == i)
      return std::vector<double>(packed.begin() + static_cast<std::ptrdiff_t>(at + 1),
                                 packed.begin() + static_cast<std::ptrdiff_t>(at + 1 + n));
    at += 1 + n;
  }
  return {};
}

}  // namespace

std::vector<sas::SignalSetup> advisory_setups(const std::vector<Served>& served, const TwinConfig& cfg,
                                              const std::vector<double>& packed_oracle) {
  std::vector<sas::SignalSetup> out;
  for (const Served& s : served) {
    sas::SignalSetup st = s.setup;
    // A signal's own past greens where known: pooling signals of other programs would make
    // Algorithm B predict another signal's greens.
    st.prior_green_s =
        out.size() < cfg.prior_green_by_signal_s.size() && !cfg.prior_green_by_signal_s[out.size()].empty()
            ? cfg.prior_green_by_signal_s[out.size()]
            : cfg.prior_green_s;
    st.oracle_green_s = oracle_for(packed_oracle, out.size());
    out.push_back(std::move(st));
  }
  return out;
}

double assumed_accel_mps2(const TwinConfig& cfg, double true_mps2) {
  switch (cfg.accel) {
    case AccelScenario::fixed:
      return true_mps2;
    case AccelScenario::random_known:
      return true_mps2;
    case AccelScenario::random_unknown:
      return cfg.accel_settings.assumed_mps2;
  }
  return true_mps2;
}

namespace {

/// The native host: sasim's simulator feeding the shared advisory driver.
class NativeHook final : public sim::StepHook {
 public:
  NativeHook(std::vector<Served> served, const TwinConfig& cfg, bool advise, const std::vector<double>& oracle,
             sim::StepHook* extra)
      : driver_(std::move(served), cfg, advise, oracle), extra_(extra) {}

  void before_plan(sim::Simulation& sim) override {
    if (extra_) extra_->before_plan(sim);
    const double now = static_cast<double>(sim.next_step());
    driver_.observe(now, [&](int s) -> const sim::SignalController& { return sim.signal(s); });
    if (!driver_.advising()) return;
    equipped_.clear();
    for (const sim::VehicleView& v : sim.vehicles()) {
      if (!v.equipped) continue;
      const sim::NextSignal next = sim.next_signal(v.slot, kAdviceHorizon_m);
      equipped_.push_back({v.key, v.slot, next.signal, v.lane, next.distance_m, v.speed_mps, v.lane_max_mps,
                           v.max_accel_mps2, v.decel_mps2, next.link_index});
    }
    for (const sas::SpeedCommand& cmd : driver_.advise(now, equipped_)) sim.command_speed(cmd.handle, cmd.speed_mps);
  }

  void after_step(sim::Simulation& sim) override {
    const std::span<const sim::LoopEvent> events = sim.last_events();
    // What the driver reads of the vehicles by key, sorted: one buffer reused every step (a hash
    // map here allocated a node per vehicle whenever a counter fired).
    traits_.clear();
    if (driver_.needs_traits(events)) {
      for (const sim::VehicleView& v : sim.vehicles())
        traits_.push_back({v.key, {{v.equipped, v.max_accel_mps2}, v.fuel_mg}});
      std::sort(traits_.begin(), traits_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    driver_.on_events(events, [&](std::uint64_t key) -> std::optional<CountedVehicle> {
      auto it = std::lower_bound(traits_.begin(), traits_.end(), key,
                                 [](const auto& e, std::uint64_t k) { return e.first < k; });
      if (it == traits_.end() || it->first != key) return std::nullopt;
      return it->second;
    });
    if (extra_) extra_->after_step(sim);
  }

  const sas::CorridorAdvisory& layer() const { return driver_.layer(); }
  const std::vector<Served>& served() const { return driver_.served(); }
  const AdvisoryDriver& driver() const { return driver_; }

 private:
  AdvisoryDriver driver_;
  sim::StepHook* extra_;
  std::vector<EquippedVehicle> equipped_;
  std::vector<std::pair<std::uint64_t, CountedVehicle>> traits_;
};

}  // namespace

sim::RunOptions run_options(const TwinConfig& cfg) {
  sim::RunOptions ro;
  ro.seed = cfg.seed;
  ro.replication = cfg.replication;
  ro.equipped_share = cfg.penetration;
  ro.duration_s = cfg.duration_s;
  switch (cfg.accel) {
    case AccelScenario::fixed:
      ro.accel_override = {cfg.accel_settings.fixed_mps2, cfg.accel_settings.fixed_mps2};
      break;
    case AccelScenario::random_known:
    case AccelScenario::random_unknown:
      ro.accel_override = {cfg.accel_settings.random_min_mps2, cfg.accel_settings.random_max_mps2};
      break;
  }
  return ro;
}

std::vector<std::string> served_signals(const sim::Scenario& sc) {
  std::vector<std::string> names;
  for (const Served& s : discover(sc, sim::describe_network(sc))) names.push_back(s.name);
  return names;
}

RunRecord run_once(const sim::Scenario& sc, const TwinConfig& cfg, bool advise,
                   const std::vector<double>& oracle_green_s) {
  sim::Simulation sim(sc, run_options(cfg));
  if (!cfg.record_events) return run_with_advisory(sim, sc, cfg, advise, oracle_green_s, nullptr);
  struct PhaseHook final : sim::StepHook {
    sim::io::PhaseLog log;
    void before_plan(sim::Simulation& s) override { log.observe(s); }
  } phases;
  RunRecord r = run_with_advisory(sim, sc, cfg, advise, oracle_green_s, &phases);
  r.events = sim::io::atspm_events(sc, sim, phases.log);
  return r;
}

RunRecord run_with_advisory(sim::Simulation& sim, const sim::Scenario& sc, const TwinConfig& cfg, bool advise,
                            const std::vector<double>& oracle_green_s, sim::StepHook* extra) {
  NativeHook hook(discover(sc, sim.network()), cfg, advise, oracle_green_s, extra);
  sim.set_hook(&hook);
  sim.run();
  sim.finish();
  sim.set_hook(nullptr);
  RunRecord r;
  r.trips = sim.trips();
  for (sim::TripRecord& t : sim.unfinished_trips()) r.trips.push_back(std::move(t));
  for (std::size_t i = 0; i < hook.served().size(); ++i) {
    for (const sim::GreenRecord& g : sim.signal(hook.served()[i].signal).greens()) {
      if (g.phase != hook.served()[i].actuated_phase) continue;
      r.greens.push_back(g);
      r.greens_signal.push_back(i);
    }
  }
  r.labels = hook.layer().final_labels();
  r.advised = hook.layer().advised();
  r.predictions = hook.layer().greens();
  hook.driver().fill(r);
  r.replans = hook.layer().total_replans();
  r.vehicle_steps = sim.counters().vehicle_steps;
  return r;
}

void write_predictions(std::ostream& os, const std::vector<SpatRow>& rows, const std::vector<std::string>& names,
                       const std::string& lead_header, const std::string& lead_value, bool header) {
  // SAE J2735 TimeMark: tenths of a second within the hour (36000 and above are reserved).
  auto mark = [](double t) { return std::to_string(((std::llround(t * 10.0) % 36000) + 36000) % 36000); };
  auto num = [](double x, int d) { return std::isfinite(x) ? sim::io::fixed(x, d) : std::string(); };
  if (header)
    os << lead_header
       << "signal,time_s,green_start_s,predictor,min_end_s,max_end_s,likely_end_s,confidence,"
          "min_end_time_mark,max_end_time_mark,likely_time_mark,actual_end_s,time_to_end_s,likely_error_s\n";
  for (const SpatRow& r : rows) {
    os << lead_value << names.at(r.signal) << ',' << sim::io::fixed(r.time_s, 1) << ','
       << sim::io::fixed(r.green_start_s, 1) << ',' << r.predictor << ',' << sim::io::fixed(r.end.min_end_s, 1) << ','
       << sim::io::fixed(r.end.max_end_s, 1) << ',' << sim::io::fixed(r.end.likely_end_s, 1) << ','
       << num(r.end.confidence, 3) << ',' << mark(r.end.min_end_s) << ',' << mark(r.end.max_end_s) << ','
       << mark(r.end.likely_end_s) << ',' << num(r.actual_end_s, 1) << ',' << num(r.actual_end_s - r.time_s, 1) << ','
       << num(r.end.likely_end_s - r.actual_end_s, 1) << '\n';
  }
}

std::vector<double> pack_greens(const RunRecord& r, std::size_t served) {
  std::vector<double> out;
  for (std::size_t i = 0; i < served; ++i) {
    std::vector<double> g;
    for (std::size_t k = 0; k < r.greens.size(); ++k) {
      if (r.greens_signal[k] != i) continue;
      const auto cycle = static_cast<std::size_t>(std::max<std::int64_t>(0, r.greens[k].cycle));
      if (g.size() <= cycle) g.resize(cycle + 1, std::numeric_limits<double>::quiet_NaN());
      g[cycle] = r.greens[k].end_s - r.greens[k].start_s;
    }
    out.push_back(static_cast<double>(g.size()));
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

TwinMeasures run_twin(const sim::Scenario& sc, const TwinConfig& cfg) {
  const std::vector<std::string> names = served_signals(sc);
  const RunRecord off = run_once(sc, cfg, false, {});
  const RunRecord on = run_once(sc, cfg, true, pack_greens(off, names.size()));
  return compare(sc, on, off, names);
}

namespace {

/// Percent on green per cycle: arrivals inside each green over the arrivals of its cycle (from
/// one green's start to the next; the last recorded cycle may be incomplete and is left out).
std::vector<double> pog_per_cycle(const std::vector<const sim::GreenRecord*>& gs,
                                  const std::vector<double>& arrivals_s) {
  std::vector<std::int64_t> total(gs.size(), 0), on_green(gs.size(), 0);
  for (double t : arrivals_s) {
    auto it =
        std::upper_bound(gs.begin(), gs.end(), t, [](double x, const sim::GreenRecord* g) { return x < g->start_s; });
    if (it == gs.begin()) continue;
    const std::size_t c = static_cast<std::size_t>(it - gs.begin()) - 1;
    if (c + 1 == gs.size()) continue;
    ++total[c];
    on_green[c] += t < gs[c]->end_s;
  }
  std::vector<double> pog;
  for (std::size_t c = 0; c < gs.size(); ++c)
    if (total[c]) pog.push_back(100.0 * static_cast<double>(on_green[c]) / static_cast<double>(total[c]));
  return pog;
}

/// The first crossing of scenario signal `signal` in a trip, or null.
const sim::SignalCrossing* crossing_of(const sim::TripRecord& t, int signal) {
  for (const sim::SignalCrossing& x : t.crossings)
    if (x.signal == signal) return &x;
  return nullptr;
}

// The crossing the mismatch count compares: the last one at the signal (cycles_of in compare()).
const sim::SignalCrossing* last_crossing_of(const sim::TripRecord& t, int signal) {
  const sim::SignalCrossing* last = nullptr;
  for (const sim::SignalCrossing& x : t.crossings)
    if (x.signal == signal) last = &x;
  return last;
}

}  // namespace

TwinMeasures compare(const sim::Scenario& sc, const RunRecord& on, const RunRecord& off,
                     const std::vector<std::string>& names, bool detail) {
  TwinMeasures m;
  m.replans = on.replans;
  m.vehicle_steps = on.vehicle_steps + off.vehicle_steps;
  std::unordered_map<int, std::size_t> served_of_signal;
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t s = 0; s < sc.signals.size(); ++s)
      if (sc.signals[s].id == names[i]) served_of_signal[static_cast<int>(s)] = i;
  std::vector<int> signal_of_served(names.size(), -1);
  for (const auto& [sig, i] : served_of_signal) signal_of_served[i] = sig;
  // Where counted vehicles arrived at served signal i (ATSPM: first stop on the approach, else the stop line).
  auto arrivals_at = [&](const RunRecord& r, std::size_t i) {
    std::vector<double> out;
    if (i >= r.counted.size()) return out;
    for (const sim::TripRecord& t : r.trips) {
      if (!r.counted[i].count(t.key)) continue;
      for (const sim::SignalCrossing& x : t.crossings)
        if (x.signal == signal_of_served[i]) out.push_back(std::isfinite(x.arrival_s) ? x.arrival_s : x.time_s);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  // Purdue Coordination Diagram points and bands of one twin at served signal i.
  auto pcd = [&](const RunRecord& r, std::size_t i, const std::vector<const sim::GreenRecord*>& gs,
                 const std::vector<double>& arrivals, SignalMeasures& sm, int twin) {
    if (i >= r.cycle_starts_s.size()) return;
    const std::vector<double>& starts = r.cycle_starts_s[i];
    const sim::SignalSpec& spec = sc.signals[static_cast<std::size_t>(signal_of_served[i])];
    for (double a : arrivals) {
      auto it = std::upper_bound(starts.begin(), starts.end(), a);
      if (it == starts.begin() || !std::isfinite(*(it - 1))) continue;
      const double c0 = *(it - 1);
      bool green = false;
      for (const sim::GreenRecord* g : gs) green = green || (a >= g->start_s && a < g->end_s);
      sm.pcd_arrivals[static_cast<std::size_t>(twin)].push_back({c0, a - c0, green ? 1.0 : 0.0});
    }
    const auto& ph = r.phases[i];
    for (const sim::GreenRecord* g : gs) {
      if (g->cycle < 0 || static_cast<std::size_t>(g->cycle) >= starts.size() ||
          !std::isfinite(starts[static_cast<std::size_t>(g->cycle)]))
        continue;
      const double c0 = starts[static_cast<std::size_t>(g->cycle)];
      double yellow_end = g->end_s;
      for (std::size_t k = 0; k + 1 < ph.size(); ++k) {
        if (ph[k].first != g->start_s) continue;
        const std::string& next = spec.phases[static_cast<std::size_t>(ph[k + 1].second)].state;
        if (next.find('y') != std::string::npos)
          yellow_end = k + 2 < ph.size()
                           ? ph[k + 2].first
                           : ph[k + 1].first + spec.phases[static_cast<std::size_t>(ph[k + 1].second)].duration_s;
        break;
      }
      sm.pcd_cycles[static_cast<std::size_t>(twin)].push_back({c0, g->start_s - c0, g->end_s - c0, yellow_end - c0});
    }
  };
  // crossing cycle per (vehicle, served signal)
  using CycleMap = std::unordered_map<std::uint64_t, std::vector<std::int64_t>>;
  auto cycles_of = [&](const RunRecord& r) {
    CycleMap c;
    for (const sim::TripRecord& t : r.trips) {
      auto& v = c[t.key];
      v.assign(names.size(), -1);
      for (const sim::SignalCrossing& x : t.crossings) {
        auto it = served_of_signal.find(x.signal);
        if (it != served_of_signal.end()) v[it->second] = x.cycle;
      }
    }
    return c;
  };
  const CycleMap c_on = cycles_of(on), c_off = cycles_of(off);
  std::unordered_map<std::uint64_t, const sim::TripRecord*> off_trip;
  for (const sim::TripRecord& t : off.trips) off_trip[t.key] = &t;

  m.signals.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) m.signals[i].signal = names[i];
  // Fuel and travel time over trips finished in both twins.
  double tt_e_on = 0, tt_e_off = 0, tt_o_on = 0, tt_o_off = 0;
  for (const sim::TripRecord& t : on.trips) {
    auto it = off_trip.find(t.key);
    if (it == off_trip.end()) continue;
    const sim::TripRecord& u = *it->second;
    if (t.arrival_s >= 0 && u.arrival_s >= 0) {
      if (t.equipped) {
        ++m.equipped;
        m.fuel_equipped_sas_g += t.fuel_mg / 1000.0;
        m.fuel_equipped_off_g += u.fuel_mg / 1000.0;
        tt_e_on += t.travel_time_s;
        tt_e_off += u.travel_time_s;
      } else {
        ++m.ordinary;
        m.fuel_ordinary_sas_g += t.fuel_mg / 1000.0;
        m.fuel_ordinary_off_g += u.fuel_mg / 1000.0;
        tt_o_on += t.travel_time_s;
        tt_o_off += u.travel_time_s;
      }
    }
    if (!t.equipped) continue;
    const auto& a = c_on.at(t.key);
    const auto& b = c_off.at(t.key);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (a[i] < 0 || b[i] < 0) continue;
      SignalMeasures& sm = m.signals[i];
      // Every equipped vehicle crossing in both twins counts (the mismatch as specified), and
      // apart the ones the signal advised (they crossed one of its counters): the paper calls a
      // mismatch a failure to guide a vehicle through, while a side street's vehicle, never
      // advised here, crosses later in the SAS twin only because the traffic around it changed.
      ++sm.equipped_crossing;
      sm.mismatches += a[i] > b[i];
      sm.earlier += a[i] < b[i];
      const bool advised = i < on.counted.size() && on.counted[i].count(t.key);
      if (advised) {
        ++sm.advised_crossing;
        sm.advised_mismatches += a[i] > b[i];
      }
      if (detail) {
        VehicleCrossing v;
        v.key = t.key;
        const sim::TripRecord* twins[2] = {&t, off_trip.at(t.key)};
        for (int w = 0; w < 2; ++w) {
          const sim::SignalCrossing* x = last_crossing_of(*twins[w], signal_of_served[i]);
          v.cycle[w] = x->cycle;
          v.time_s[w] = x->time_s;
          v.phase[w] = x->phase;
          v.state[w] = x->state;
        }
        v.counted = advised ? 1 : 0;
        sm.crossings.push_back(v);
      }
    }
  }
  if (detail) {
    // The final label of each listed vehicle (the last one the SAS twin gave it at that signal).
    std::map<std::pair<std::uint64_t, std::size_t>, const sas::FinalLabel*> label_of;
    for (const sas::FinalLabel& l : on.labels) label_of[{l.key, l.signal}] = &l;
    for (std::size_t i = 0; i < names.size(); ++i)
      for (VehicleCrossing& v : m.signals[i].crossings) {
        auto it = label_of.find({v.key, i});
        if (it == label_of.end()) continue;
        v.label = it->second->label == predictor::Label::pass ? 1 : 0;
        v.label_cycle = it->second->cycle;
        v.label_issued_s = it->second->issued_at_s;
      }
  }
  if (m.equipped) {
    m.tt_equipped_sas_s = tt_e_on / static_cast<double>(m.equipped);
    m.tt_equipped_off_s = tt_e_off / static_cast<double>(m.equipped);
  }
  if (m.ordinary) {
    m.tt_ordinary_sas_s = tt_o_on / static_cast<double>(m.ordinary);
    m.tt_ordinary_off_s = tt_o_off / static_cast<double>(m.ordinary);
  }
  // Label accuracy: PASS is right if the vehicle crossed in the labelled green; WAIT is right
  // if even without advice it could not have (its no-SAS twin crossed later).
  for (const sas::FinalLabel& l : on.labels) {
    auto a = c_on.find(l.key);
    auto b = c_off.find(l.key);
    if (a == c_on.end() || b == c_off.end()) continue;
    const std::int64_t ca = a->second[l.signal], cb = b->second[l.signal];
    if (ca < 0 || cb < 0) continue;
    SignalMeasures& sm = m.signals[l.signal];
    ++sm.labelled;
    if (l.label == predictor::Label::pass) {
      if (ca == l.cycle)
        ++sm.correct;
      else if (ca > l.cycle)
        ++sm.false_pass;
      else
        ++sm.correct;  // crossed even earlier than labelled (cannot happen with cycle-locked greens)
    } else {
      if (cb > l.cycle)
        ++sm.correct;
      else
        ++sm.false_wait;
    }
  }
  std::unordered_map<std::uint64_t, bool> advised;
  for (std::uint64_t k : on.advised) advised[k] = true;
  for (const sim::TripRecord& t : on.trips) {
    auto it = off_trip.find(t.key);
    if (!advised.count(t.key) || it == off_trip.end() || t.arrival_s < 0 || it->second->arrival_s < 0) continue;
    ++m.advised;
    m.fuel_advised_sas_g += t.fuel_mg / 1000.0;
    m.fuel_advised_off_g += it->second->fuel_mg / 1000.0;
  }
  // Fuel by stretch and cut-off rule: advised vehicles and ordinary ones, finished in both twins.
  for (const sim::TripRecord& t : on.trips) {
    auto it = off_trip.find(t.key);
    if (it == off_trip.end() || t.arrival_s < 0 || it->second->arrival_s < 0) continue;
    const sim::TripRecord& u = *it->second;
    FuelBySegment* group = advised.count(t.key) ? &m.fuel_advised : !t.equipped ? &m.fuel_ordinary : nullptr;
    if (!group) continue;
    ++group->vehicles;
    for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
      group->g[FuelBySegment::trip][rule][0] += t.fuel_by_rule_mg[rule] / 1000.0;
      group->g[FuelBySegment::trip][rule][1] += u.fuel_by_rule_mg[rule] / 1000.0;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i >= on.counted.size() || i >= off.counted.size()) continue;
      auto ct = on.counted[i].find(t.key), cu = off.counted[i].find(t.key);
      const sim::SignalCrossing* xt = crossing_of(t, signal_of_served[i]);
      const sim::SignalCrossing* xu = crossing_of(u, signal_of_served[i]);
      if (ct == on.counted[i].end() || cu == off.counted[i].end() || !xt || !xu) continue;
      if (!std::isfinite(ct->second[0]) || !std::isfinite(cu->second[0])) continue;
      // The exit link ends where the next link of the route begins, or at the trip's end.
      auto exit_end = [](const sim::TripRecord& tr, const sim::SignalCrossing& x) {
        const auto next = static_cast<std::size_t>(x.route_index) + 1;
        return next < tr.fuel_at_link_entry_mg.size() ? tr.fuel_at_link_entry_mg[next] : tr.fuel_by_rule_mg;
      };
      const sim::FuelSoFar et = exit_end(t, *xt), eu = exit_end(u, *xu);
      ++group->approach_vehicles;
      for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
        group->g[FuelBySegment::approach][rule][0] += (xt->fuel_mg[rule] - ct->second[rule]) / 1000.0;
        group->g[FuelBySegment::approach][rule][1] += (xu->fuel_mg[rule] - cu->second[rule]) / 1000.0;
        group->g[FuelBySegment::through_exit][rule][0] += (et[rule] - ct->second[rule]) / 1000.0;
        group->g[FuelBySegment::through_exit][rule][1] += (eu[rule] - cu->second[rule]) / 1000.0;
      }
    }
  }
  // likelyTime error against the actual green end, by time to that end (SAS twin).
  for (const SpatRow& row : on.spat) {
    if (!std::isfinite(row.actual_end_s) || row.signal >= m.signals.size()) continue;
    const double to_end = row.actual_end_s - row.time_s;
    const std::size_t bin = std::min<std::size_t>(7, static_cast<std::size_t>(std::max(0.0, to_end) / kSpatBin_s));
    const std::size_t p = row.predictor == 'A' ? 0 : 1;
    m.signals[row.signal].spat_abs_err_s[p][bin] += std::abs(row.end.likely_end_s - row.actual_end_s);
    ++m.signals[row.signal].spat_n[p][bin];
  }
  for (SignalMeasures& sm : m.signals) {
    sm.mismatch_accuracy = sm.equipped_crossing
                               ? 1.0 - static_cast<double>(sm.mismatches) / static_cast<double>(sm.equipped_crossing)
                               : std::numeric_limits<double>::quiet_NaN();
    sm.advised_accuracy = sm.advised_crossing ? 1.0 - static_cast<double>(sm.advised_mismatches) /
                                                          static_cast<double>(sm.advised_crossing)
                                              : std::numeric_limits<double>::quiet_NaN();
  }
  for (SignalMeasures& sm : m.signals)
    sm.accuracy = sm.labelled ? static_cast<double>(sm.correct) / static_cast<double>(sm.labelled)
                              : std::numeric_limits<double>::quiet_NaN();
  // Green-length errors of the predictors (SAS twin).
  for (const sas::GreenOutcome& g : on.predictions) {
    SignalMeasures& sm = m.signals[g.signal];
    sm.err_a_s.push_back(g.algorithm_a_s - g.actual_s);
    sm.err_b08_s.push_back(g.algorithm_b08_s - g.actual_s);
    sm.err_b01_s.push_back(g.algorithm_b01_s - g.actual_s);
    if (std::isfinite(g.oracle_s)) sm.err_oracle_s.push_back(g.oracle_s - g.actual_s);
  }
  // Termination shares, mean green and percent on green.
  auto greens = [&](const RunRecord& r, bool sas_on) {
    std::vector<double> sum(names.size(), 0.0);
    for (std::size_t k = 0; k < r.greens.size(); ++k) {
      SignalMeasures& sm = m.signals[r.greens_signal[k]];
      const sim::GreenRecord& g = r.greens[k];
      sum[r.greens_signal[k]] += g.end_s - g.start_s;
      std::int64_t& omit = sas_on ? sm.omit : sm.omit_off;
      std::int64_t& gap = sas_on ? sm.gap_out : sm.gap_out_off;
      std::int64_t& mx = sas_on ? sm.max_out : sm.max_out_off;
      std::int64_t& n = sas_on ? sm.greens : sm.greens_off;
      ++n;
      omit += g.termination == sim::Termination::omit;
      gap += g.termination == sim::Termination::gap_out;
      mx += g.termination == sim::Termination::max_out;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      SignalMeasures& sm = m.signals[i];
      const std::int64_t n = sas_on ? sm.greens : sm.greens_off;
      (sas_on ? sm.mean_green_s : sm.mean_green_off_s) = n ? sum[i] / static_cast<double>(n) : 0.0;
      std::vector<const sim::GreenRecord*> gs;
      for (std::size_t k = 0; k < r.greens.size(); ++k)
        if (r.greens_signal[k] == i) gs.push_back(&r.greens[k]);
      (sas_on ? sm.pog_projected : sm.pog_projected_off) = pog_per_cycle(gs, r.arrivals_s[i]);
      const std::vector<double> arrivals = arrivals_at(r, i);
      (sas_on ? sm.pog : sm.pog_off) = pog_per_cycle(gs, arrivals);
      if (detail) pcd(r, i, gs, arrivals, sm, sas_on ? 0 : 1);
    }
  };
  greens(on, true);
  greens(off, false);
  return m;
}

}  // namespace sasim::study
