#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/state.h"

namespace sasim::sim {

Simulation::Impl::Impl(const Scenario& s, RunOptions o) : sc(s), opt(o), net(describe_network(s)) {
  if (sc.run.step_s != kDt) throw std::invalid_argument("the simulator runs at a 1 s step");
  const double dur = opt.duration_s >= 0 ? opt.duration_s : sc.run.duration_s;
  steps_total = static_cast<std::int64_t>(std::ceil(dur / kDt - 1e-9));
  lane_changing = sc.run.lane_changing;
  brutto_m.assign(net.lanes.size(), 0.0);
  changed_at.assign(net.links.size(), -1);
  build_network();
  build_detectors_and_signals();
  flow_generated.assign(sc.flows.size(), 0);
  for (const FlowSpec& f : sc.flows) flow_period_ms.push_back(std::llround(f.period_s * 1000.0));
  for (std::size_t i = 0; i < sc.vehicle_types.size(); ++i) type_idx[sc.vehicle_types[i].id] = static_cast<int>(i);
  for (std::size_t i = 0; i < sc.routes.size(); ++i) route_idx[sc.routes[i].id] = static_cast<int>(i);
  if (opt.rng == RngMode::sumo) {
    const auto seed = static_cast<std::uint32_t>(opt.seed);
    for (int i = 0; i < kSumoLaneRngs; ++i) lane_rngs.emplace_back(seed + static_cast<std::uint32_t>(i));
    flow_rng.seed(seed);
    parse_rng.seed(seed);
  }
}

void Simulation::Impl::do_step() {
  const std::int64_t k = step;
  events_step.swap(scratch_events);
  // 1. Signals decide from what the loops saw up to the end of the previous step.
  DetectorInput in{loop_state, scratch_events};
  for (auto& s : signals) s->begin_step(k, in);
  events_step.clear();
  if (hook) hook->before_plan(*outer);
  // 2. Plan every vehicle from start-of-step states (front to back on each lane).
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    const RtLane& ln = lanes[l];
    double lengths_in_front_m = 0.0;  // MSLane::planMovements' lengthsInFront
    for (std::size_t i = 0; i < ln.vehicles.size(); ++i) {
      const int s = ln.vehicles[i];
      const int leader = i > 0 ? ln.vehicles[i - 1] : (ln.partial == s ? -1 : ln.partial);
      RtVeh& v = veh[static_cast<std::size_t>(s)];
      v.scratch.v_plan = plan(s, leader, lengths_in_front_m);
      lengths_in_front_m += v.length_m + v.min_gap_m;
    }
  }
  // Whether each vehicle stops before a link, for the next step's planning (SUMO sets it when
  // the vehicles move, after every vehicle has planned).
  if (has_vias)
    for (const RtLane& ln : lanes)
      for (int s : ln.vehicles)
        veh[static_cast<std::size_t>(s)].waits_at_link = veh[static_cast<std::size_t>(s)].scratch.waits_next;
  // 3. Finalize: bounds, dawdling (one draw per vehicle, also when commanded), command.
  if (opt.rng == RngMode::sumo) {
    join_active_lanes();
    for (int l : active_lanes) finalize_lane(l);
  } else {
    for (std::size_t l = 0; l < lanes.size(); ++l) finalize_lane(static_cast<int>(l));
  }
  // 4. Move, detect, account.
  move_all(k);
  // 5. Arrivals.
  arrivals(k);
  // 5b. Vehicles stuck too long leave the lanes (MSLane::executeMovements' teleport check).
  teleport_stuck(k);
  if (opt.rng == RngMode::sumo) leave_active_lanes();
  // 6. Lane changes within links.
  const std::size_t changes_before = lane_changes.size();
  change_lanes(k);
  if (lane_changes.size() != changes_before) update_partials();
  // 7. Insertion.
  insertion(k);
  // 8. Outputs.
  if (opt.record_trajectories) record_trajectories(k);
  // Events come mostly in time order already; stable_sort would allocate its buffer anyway.
  const auto by_time = [](const LoopEvent& a, const LoopEvent& b) { return a.time_s < b.time_s; };
  if (!std::is_sorted(events_step.begin(), events_step.end(), by_time))
    std::stable_sort(events_step.begin(), events_step.end(), by_time);
  events_all.insert(events_all.end(), events_step.begin(), events_step.end());
  ++step;
  if (hook) hook->after_step(*outer);
}

Simulation::Simulation(const Scenario& scenario, RunOptions options)
    : impl_(std::make_unique<Impl>(scenario, options)) {
  impl_->outer = this;
}

Simulation::~Simulation() = default;

void Simulation::step() {
  if (done()) return;
  impl_->do_step();
}

void Simulation::run() {
  while (!done()) step();
}

bool Simulation::done() const { return impl_->step >= impl_->steps_total; }
std::int64_t Simulation::next_step() const { return impl_->step; }
std::int64_t Simulation::total_steps() const { return impl_->steps_total; }
void Simulation::set_hook(StepHook* hook) { impl_->hook = hook; }

std::vector<VehicleView> Simulation::vehicles() const {
  std::vector<VehicleView> out;
  for (std::size_t l = 0; l < impl_->lanes.size(); ++l) {
    for (int s : impl_->lanes[l].vehicles) {
      const RtVeh& v = impl_->veh[static_cast<std::size_t>(s)];
      VehicleView w;
      w.key = v.key;
      w.slot = s;
      w.lane = v.lane;
      w.link = impl_->lanes[l].link;
      w.pos_m = v.pos_m;
      w.speed_mps = v.speed_mps;
      w.lane_max_mps = impl_->lane_max(v, v.lane);
      w.max_accel_mps2 = v.kp.max_accel_mps2;
      w.decel_mps2 = v.kp.decel_mps2;
      w.equipped = v.equipped;
      w.route_index = v.ri;
      w.fuel_mg = v.trip.fuel_mg;
      out.push_back(w);
    }
  }
  return out;
}

void Simulation::command_speed(int slot, double speed_mps) {
  impl_->veh.at(static_cast<std::size_t>(slot)).scratch.command = std::max(0.0, speed_mps);
}

NextSignal Simulation::next_signal(int slot, double horizon_m) const {
  const Impl& m = *impl_;
  const RtVeh& v = m.veh.at(static_cast<std::size_t>(slot));
  double seen = m.lanes[static_cast<std::size_t>(v.lane)].length_m - v.pos_m;
  int lane = v.lane;
  int from_ri = v.ri;
  if (m.lanes[static_cast<std::size_t>(lane)].internal) {  // past the line, on the way through the junction
    lane = m.lanes[static_cast<std::size_t>(lane)].via_to;
    seen += m.lanes[static_cast<std::size_t>(lane)].length_m;
    ++from_ri;
  }
  // Read-only: a lane not chosen yet is not chosen here (asking must not change the run), so
  // follow any connection towards the next link; they all cross the same junction.
  auto toward = [&](int from_lane, int ri) {
    const int decided = v.route.lanes[static_cast<std::size_t>(ri + 1)];
    for (int x : m.lanes[static_cast<std::size_t>(from_lane)].out) {
      const int to = m.conns[static_cast<std::size_t>(x)].to_lane;
      if (decided >= 0
              ? to == decided
              : m.lanes[static_cast<std::size_t>(to)].link == v.route.links[static_cast<std::size_t>(ri + 1)])
        return x;
    }
    return -1;
  };
  for (int ri = from_ri; ri + 1 < static_cast<int>(v.route.links.size()) && seen <= horizon_m; ++ri) {
    int c = toward(lane, ri);
    if (c < 0 && ri == from_ri) {
      // Not from this lane: the vehicle has yet to change lanes, to the nearest lane of its link
      // that leads on (SUMO's getNextTLS follows the best lanes the same way).
      const std::vector<int>& side = m.net.links[static_cast<std::size_t>(m.lanes[static_cast<std::size_t>(lane)].link)].lanes;
      const int here = m.lanes[static_cast<std::size_t>(lane)].index;
      for (int d = 1; c < 0 && d < static_cast<int>(side.size()); ++d)
        for (int k : {here - d, here + d})
          if (c < 0 && k >= 0 && k < static_cast<int>(side.size())) c = toward(side[static_cast<std::size_t>(k)], ri);
    }
    if (c < 0) break;
    const RtConn& con = m.conns[static_cast<std::size_t>(c)];
    if (con.signal >= 0) return {con.signal, seen, con.sig_index};
    if (con.via >= 0) seen += m.lanes[static_cast<std::size_t>(con.via)].length_m;
    lane = con.to_lane;
    seen += m.lanes[static_cast<std::size_t>(lane)].length_m;
  }
  return {};
}

const Network& Simulation::network() const { return impl_->net; }
const std::vector<LaneInfo>& Simulation::lanes() const { return impl_->net.lanes; }
const std::vector<DetectorInfo>& Simulation::detectors() const { return impl_->net.detectors; }
int Simulation::signal_count() const { return static_cast<int>(impl_->signals.size()); }
const SignalController& Simulation::signal(int index) const {
  return *impl_->signals.at(static_cast<std::size_t>(index));
}
int Simulation::signal_index(const std::string& id) const {
  auto it = impl_->net.signal_index.find(id);
  return it == impl_->net.signal_index.end() ? -1 : it->second;
}
std::span<const LoopEvent> Simulation::last_events() const { return impl_->events_step; }
const std::vector<TripRecord>& Simulation::trips() const { return impl_->trips; }

std::vector<TripRecord> Simulation::unfinished_trips() const {
  std::vector<TripRecord> out;
  for (std::size_t l = 0; l < impl_->lanes.size(); ++l)
    for (int s : impl_->lanes[l].vehicles)
      out.push_back(impl_->trip_record(impl_->veh[static_cast<std::size_t>(s)], -1.0));
  for (int s : impl_->transfer) out.push_back(impl_->trip_record(impl_->veh[static_cast<std::size_t>(s)], -1.0));
  for (const auto& queue : impl_->pending_by_link)
    for (int s : queue) out.push_back(impl_->trip_record(impl_->veh[static_cast<std::size_t>(s)], -1.0));
  std::stable_sort(out.begin(), out.end(), [](const TripRecord& a, const TripRecord& b) { return a.key < b.key; });
  return out;
}

const std::vector<LoopEvent>& Simulation::detector_log() const { return impl_->events_all; }
const std::vector<TrajectoryRow>& Simulation::trajectories() const { return impl_->traj; }
const std::vector<LaneChangeRecord>& Simulation::lane_changes() const { return impl_->lane_changes; }

void Simulation::finish() {
  for (auto& s : impl_->signals) s->finish(static_cast<double>(impl_->step));
}

Simulation::Counters Simulation::counters() const {
  Counters c = impl_->count;
  c.running = 0;
  for (const RtLane& l : impl_->lanes) c.running += static_cast<std::int64_t>(l.vehicles.size());
  c.teleporting = static_cast<std::int64_t>(impl_->transfer.size());
  c.running += c.teleporting;
  c.waiting_to_enter = impl_->pending_count;
  c.lane_changes = static_cast<std::int64_t>(impl_->lane_changes.size());
  return c;
}

const Simulation::Probe& Simulation::probe() const {
  Impl& m = *impl_;
  m.probe.rows.clear();
  for (std::size_t l = 0; l < m.lanes.size(); ++l) {
    const RtLane& ln = m.lanes[l];
    for (std::size_t i = 0; i < ln.vehicles.size(); ++i) {
      const int s = ln.vehicles[i];
      RtVeh& v = m.veh[static_cast<std::size_t>(s)];
      double leader_back = std::numeric_limits<double>::quiet_NaN();
      if (i > 0) {
        leader_back = m.back_on_lane(m.veh[static_cast<std::size_t>(ln.vehicles[i - 1])], static_cast<int>(l));
      } else if (ln.partial >= 0 && ln.partial != s) {
        leader_back = m.back_on_lane(m.veh[static_cast<std::size_t>(ln.partial)], static_cast<int>(l));
      }
      char ahead = '-';
      // Only a lane already chosen: probing must not change the run.
      if (!ln.internal && v.ri + 1 < static_cast<int>(v.route.links.size()) &&
          v.route.lanes[static_cast<std::size_t>(v.ri + 1)] >= 0)
        ahead = m.link_state(m.conn_between(static_cast<int>(l), v.route.lanes[static_cast<std::size_t>(v.ri + 1)]));
      m.probe.rows.push_back({v.key, static_cast<int>(l), v.pos_m, v.speed_mps, v.length_m, m.lane_max(v, v.lane),
                              leader_back, v.min_gap_m, ahead});
    }
  }
  return m.probe;
}

}  // namespace sasim::sim
