#pragma once
// What identifies a vehicle across runs and hosts, and the per-vehicle draws every host must make
// alike: its key (one bit layout, here only), its SUMO id, and its SAS equipment and maximum
// acceleration drawn on the keyed streams.
#include <cstdint>
#include <optional>
#include <string>

#include "sim/run_options.h"
#include "sim/scenario.h"

namespace sasim::sim {

/// A vehicle key: (flow index << 40) | index in the flow. Listed vehicles (Scenario::vehicles)
/// use the flow number kListedFlow and their position in the list. Keys name the random streams
/// of a vehicle, so the twins of a pair and the hosts of a study draw the same numbers for it.
struct VehicleKey {
  static constexpr int kIndexBits = 40;
  static constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;
  static constexpr std::uint64_t kListedFlow = (std::uint64_t{1} << 24) - 1;

  static constexpr std::uint64_t of_flow(std::uint64_t flow, std::uint64_t index) {
    return (flow << kIndexBits) | index;
  }
  static constexpr std::uint64_t of_listed(std::uint64_t index) { return of_flow(kListedFlow, index); }
  static constexpr std::uint64_t flow(std::uint64_t key) { return key >> kIndexBits; }
  static constexpr std::uint64_t index(std::uint64_t key) { return key & kIndexMask; }
  static constexpr bool is_listed(std::uint64_t key) { return flow(key) == kListedFlow; }
};

/// The vehicle's id as SUMO names it: "<flow>.<index>" for flow vehicles, the listed id otherwise.
std::string vehicle_id(const Scenario& s, std::uint64_t key);
/// The key of a SUMO vehicle id of the scenario (inverse of vehicle_id); empty for unknown ids.
std::optional<std::uint64_t> vehicle_key(const Scenario& s, const std::string& sumo_id);
/// The vehicle type of a key of the scenario.
const VehicleTypeSpec& vehicle_type(const Scenario& s, std::uint64_t key);

/// Per-vehicle draws that every host makes on the keyed streams, whatever its own generators.
struct VehicleTraits {
  bool equipped = false;        ///< carries the SAS
  double max_accel_mps2 = 2.6;  ///< its true maximum acceleration
};

/// The traits of vehicle `key` of type `type` in a run with `options`: acceleration from the
/// options' override range or the type's, equipment with probability `equipped_share`.
VehicleTraits draw_vehicle_traits(const RunOptions& options, const VehicleTypeSpec& type, std::uint64_t key);

}  // namespace sasim::sim
