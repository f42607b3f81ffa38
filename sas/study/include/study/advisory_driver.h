#pragma once
// The per-step routing between a host and the advisory layer, shared by every host (sasim's own
// simulator and SUMO through libsumo): which detector events go where, when a vehicle has passed
// its signal, what the predictor assumes of a vehicle. Hosts only translate their own state into
// these calls, so the two hosts cannot drift apart.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "sas/corridor_advisory.h"
#include "sim/signal.h"
#include "sim/vehicle.h"
#include "study/twin.h"

namespace sasim::study {

/// An equipped vehicle as a host sees it at the start of a step.
struct EquippedVehicle {
  std::uint64_t key = 0;
  int handle = 0;           ///< the host's handle for a speed command
  int next_signal = -1;     ///< host index of the next signalised stop line within the advice horizon, -1 none
  int lane = -1;            ///< the scenario lane it is on (-1: not known, e.g. inside a junction)
  double distance_m = 0.0;  ///< to that stop line
  double speed_mps = 0.0;
  double limit_mps = 0.0;  ///< lane limit times the vehicle's speed factor
  double max_accel_mps2 = 0.0;
  double decel_mps2 = 0.0;
  /// The movement it takes at that signal: the position in the signal's state strings (SUMO's
  /// link index), -1 not known.
  int movement = -1;
};

/// What the driver needs of a vehicle seen at a counter: its draws, and the fuel it has burnt
/// since departure by the end of this step (NaN where the host does not track it).
struct CountedVehicle {
  sim::VehicleTraits traits;
  sim::FuelSoFar fuel_mg{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

class AdvisoryDriver {
 public:
  AdvisoryDriver(std::vector<Served> served, const TwinConfig& cfg, bool advise,
                 const std::vector<double>& packed_oracle);

  /// Start of a step, after the signals switched: `signal(i)` is the controller of host signal i.
  void observe(double now_s, const std::function<const sim::SignalController&(int)>& signal);
  /// Speed commands for this step from the equipped vehicles (in the host's lane order, front
  /// first). Vehicles that have passed their signal are retired here.
  std::vector<sas::SpeedCommand> advise(double now_s, std::span<const EquippedVehicle> vehicles);
  /// True when some event of the last step needs vehicle traits (a counter crossing).
  bool needs_traits(std::span<const sim::LoopEvent> events) const;
  /// Detector events of the movement step just finished, in time order.
  void on_events(std::span<const sim::LoopEvent> events,
                 const std::function<std::optional<CountedVehicle>(std::uint64_t)>& traits);

  bool advising() const { return advise_; }
  const sas::CorridorAdvisory& layer() const { return layer_; }
  const std::vector<Served>& served() const { return served_; }
  const std::vector<std::vector<double>>& arrivals() const { return arrivals_; }
  /// Copies what the driver observed into a host's run record (arrivals, counted vehicles,
  /// cycles, phases and, if configured, the SPaT broadcasts with their actual ends).
  void fill(RunRecord& r) const;

 private:
  std::vector<Served> served_;
  TwinConfig cfg_;
  bool advise_;
  sas::CorridorAdvisory layer_;
  std::map<int, std::size_t> signal_to_served_;
  std::map<int, std::pair<std::size_t, int>> counter_, stop_bar_, actuator_;
  std::map<std::uint64_t, std::size_t> heading_;
  std::vector<sas::ApproachingVehicle> approaching_;
  std::vector<std::vector<double>> arrivals_;
  std::vector<std::map<std::uint64_t, sim::FuelSoFar>> counted_;
  std::vector<std::vector<double>> cycle_starts_;
  std::vector<std::vector<std::pair<double, int>>> phases_;
  std::vector<SpatRow> spat_;
  std::vector<std::size_t> spat_open_;  ///< per served signal: first row of the running green, npos none
};

}  // namespace sasim::study
