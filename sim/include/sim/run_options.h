#pragma once
// How one run of a scenario is executed: what may vary between runs of the same scenario.
#include <cstdint>

#include "sim/scenario.h"

namespace sasim::sim {

enum class RngMode : std::uint8_t {
  keyed,  ///< every draw keyed by (seed, replication, vehicle, purpose): common random numbers
  sumo,   ///< SUMO 1.15's mt19937 generators, seeded and consumed as SUMO does
};

enum class MergeModel : std::uint8_t {
  zipper,  ///< a vehicle entering a lane that others also feed yields to whoever is nearer the line
  none,    ///< streams merging into one lane ignore each other (SUMO without internal links)
};

struct RunOptions {
  std::uint64_t seed = 42;
  std::uint64_t replication = 0;
  RngMode rng = RngMode::keyed;
  MergeModel merge = MergeModel::zipper;
  double duration_s = -1.0;          ///< < 0: the scenario's duration
  bool record_trajectories = false;  ///< keep one row per vehicle and step
  double equipped_share = 0.0;       ///< share of vehicles carrying the SAS (drawn by key)
  /// Maximum acceleration drawn per vehicle from [min, max] (keyed); unset (min > max): the type's
  AccelSpec accel_override{1.0, 0.0};
  /// The HBEFA3 cut-off behind TripRecord::fuel_mg (both are always kept in fuel_by_rule_mg).
  FuelCutoff fuel_cutoff = FuelCutoff::coasting;
  /// SUMO's --time-to-impatience: a vehicle waiting at a yielding movement this long without a
  /// break counts fully on its foes braking for it (sim/link_gap.h); <= 0: never impatient.
  double time_to_impatience_s = 180.0;
  /// SUMO's --time-to-teleport: a lane's front vehicle halting longer than this leaves the lanes
  /// and goes on along its route until there is room for it (sim/teleport.h); <= 0: never.
  double time_to_teleport_s = 300.0;
};

}  // namespace sasim::sim
