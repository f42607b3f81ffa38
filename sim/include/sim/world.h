#pragma once
// The corridor simulator: SUMO 1.15's step at 1 s on a network of single- or multi-lane links.
// Step order (sumo-internals §0.1): signals switch -> speeds planned from start-of-step state ->
// dawdling -> move -> detectors -> arrivals -> insertion -> outputs.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/network.h"
#include "sim/rng.h"
#include "sim/run_options.h"
#include "sim/scenario.h"
#include "sim/signal.h"

namespace sasim::sim {

/// Fuel burnt since departure, under each HBEFA3 cut-off rule (indexed by FuelCutoff), in mg.
using FuelSoFar = std::array<double, kFuelCutoffs>;

/// A vehicle crossing a signalised stop line.
struct SignalCrossing {
  int signal = 0;
  double time_s = 0.0;
  std::int64_t cycle = 0;
  int phase = 0;
  char state = 'G';  ///< state of the vehicle's movement when it crossed
  /// Arrival at the signal as ATSPM counts it: the vehicle's first stop since its previous
  /// signal crossing (or departure) if it stopped, else `time_s`. NaN where the host does not track it.
  double arrival_s = std::numeric_limits<double>::quiet_NaN();
  int route_index = 0;  ///< index in the route of the link the vehicle entered by crossing
  FuelSoFar fuel_mg{};  ///< fuel burnt up to the end of the step it crossed in
};

/// A finished trip, with SUMO tripinfo semantics.
struct TripRecord {
  std::string id;
  std::uint64_t key = 0;
  std::string type;
  bool equipped = false;
  double depart_s = 0.0;
  double depart_delay_s = 0.0;
  double arrival_s = -1.0;  ///< -1 while still driving
  double travel_time_s = 0.0;
  double route_length_m = 0.0;
  double waiting_time_s = 0.0;
  int waiting_count = 0;
  double time_loss_s = 0.0;
  double fuel_mg = 0.0;  ///< under RunOptions::fuel_cutoff
  FuelSoFar fuel_by_rule_mg{};
  /// Per route index: fuel burnt up to the end of the step the front entered that link (0 for the first).
  std::vector<FuelSoFar> fuel_at_link_entry_mg;
  double speed_factor = 1.0;
  double max_accel_mps2 = 0.0;  ///< the vehicle's maximum acceleration
  std::vector<SignalCrossing> crossings;
};

/// One vehicle at one step (optional output).
struct TrajectoryRow {
  std::int64_t step = 0;
  std::uint64_t key = 0;
  int lane = 0;
  double pos_m = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double fuel_rate_mgps = 0.0;
};

/// One lane change within a link (SUMO's lanechange-output).
struct LaneChangeRecord {
  std::int64_t step = 0;  ///< the step whose lane-change stage made it (as fcd.csv's step)
  std::uint64_t key = 0;
  int link = 0;
  int from_lane = 0;  ///< lane numbers (Simulation::lanes())
  int to_lane = 0;
  double pos_m = 0.0;  ///< front position on the link
  double speed_mps = 0.0;
  std::string reason;  ///< SUMO's reason names: "strategic|urgent", "speedGain", "keepRight", ...
};

/// What a host or an advisory layer may read of a live vehicle.
struct VehicleView {
  std::uint64_t key = 0;
  int slot = 0;  ///< handle for commands this step
  int lane = 0;
  int link = 0;
  double pos_m = 0.0;  ///< front position on its lane
  double speed_mps = 0.0;
  double lane_max_mps = 0.0;    ///< lane limit times speed factor, capped by the type's top speed
  double max_accel_mps2 = 0.0;  ///< the vehicle's maximum acceleration
  double decel_mps2 = 0.0;
  bool equipped = false;
  int route_index = 0;  ///< index of the current link in the route
  FuelSoFar fuel_mg{};  ///< burnt since departure, up to the end of the last step
};

/// A vehicle's next signalised stop line.
struct NextSignal {
  int signal = -1;  ///< signal index, -1 none
  double distance_m = std::numeric_limits<double>::infinity();  ///< from the vehicle's front to the stop line
  /// The movement the vehicle takes there: its connection's position in the signal's state
  /// strings (SUMO's link index), -1 unknown.
  int link_index = -1;
};

/// Called by the simulator during each step, for the predictor and advisory layers.
class StepHook {
 public:
  virtual ~StepHook() = default;
  /// After the signals switched, before speeds are planned: issue speed commands here.
  virtual void before_plan(class Simulation&) {}
  /// After movement, detection, arrival and insertion of the step.
  virtual void after_step(class Simulation&) {}
};

class Simulation {
 public:
  /// Builds the runtime network. The scenario must have passed validate().
  Simulation(const Scenario& scenario, RunOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs one step.
  void step();
  /// Runs to the end of the duration.
  void run();
  bool done() const;
  /// Label of the next step to run (its time in seconds).
  std::int64_t next_step() const;
  std::int64_t total_steps() const;

  void set_hook(StepHook* hook);

  /// Live vehicles, in lane order (front first), lanes in index order.
  std::vector<VehicleView> vehicles() const;
  /// Commands a vehicle's speed for the current step with SUMO's setSpeed semantics in speed
  /// mode 31: the command is kept within safe speed, max acceleration and max deceleration,
  /// and the vehicle does not dawdle. Only valid inside before_plan.
  void command_speed(int slot, double speed_mps);
  /// The next signalised stop line on the vehicle's route within `horizon_m` (what SUMO's
  /// Vehicle::getNextTLS reports): signal -1 when there is none.
  NextSignal next_signal(int slot, double horizon_m) const;

  /// The network the run steps over (built once by describe_network).
  const Network& network() const;
  const std::vector<LaneInfo>& lanes() const;
  const std::vector<DetectorInfo>& detectors() const;
  int signal_count() const;
  const SignalController& signal(int index) const;
  int signal_index(const std::string& id) const;
  /// Detector events of the last step, in time order.
  std::span<const LoopEvent> last_events() const;

  /// Results: finished trips (in arrival order), all detector events, trajectories.
  const std::vector<TripRecord>& trips() const;
  /// Trips of vehicles still in the network or waiting to enter, at the current step.
  std::vector<TripRecord> unfinished_trips() const;
  const std::vector<LoopEvent>& detector_log() const;
  const std::vector<TrajectoryRow>& trajectories() const;
  const std::vector<LaneChangeRecord>& lane_changes() const;
  /// Closes running signal records at the end of a run.
  void finish();

  struct Counters {
    std::int64_t generated = 0;  ///< vehicles created by flows
    std::int64_t inserted = 0;
    std::int64_t arrived = 0;
    std::int64_t running = 0;
    std::int64_t waiting_to_enter = 0;
    std::int64_t vehicle_steps = 0;  ///< movement steps simulated
    std::int64_t lane_changes = 0;
    /// Vehicles taken off a lane after halting longer than RunOptions::time_to_teleport_s, by
    /// SUMO's reason (sim/teleport.h).
    std::int64_t teleports_jam = 0, teleports_yield = 0, teleports_wrong_lane = 0;
    std::int64_t teleporting = 0;  ///< of the running vehicles, those off the lanes now
  };
  Counters counters() const;

  /// Internal state, for tests of invariants (positions, leaders).
  struct Probe;
  const Probe& probe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The state one probe sees: every live vehicle's lane, position, speed, length and the
/// position of its leader's back when it has one on the same lane.
struct Simulation::Probe {
  struct Row {
    std::uint64_t key;
    int lane;
    double pos_m;
    double speed_mps;
    double length_m;
    double lane_max_mps;
    double leader_back_m;  ///< NaN without a same-lane leader
    double min_gap_m;
    char signal_state_ahead;  ///< state of the movement at its lane end ('-' if none)
  };
  std::vector<Row> rows;
};

}  // namespace sasim::sim
