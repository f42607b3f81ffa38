#include "sim/vehicle.h"

#include "sim/rng.h"

namespace sasim::sim {

std::string vehicle_id(const Scenario& s, std::uint64_t key) {
  const std::uint64_t flow = VehicleKey::flow(key), index = VehicleKey::index(key);
  if (VehicleKey::is_listed(key))
    return index < s.vehicles.size() ? s.vehicles[index].id : "vehicle" + std::to_string(index);
  const std::string prefix = flow < s.flows.size() ? s.flows[flow].id : "flow" + std::to_string(flow);
  return prefix + "." + std::to_string(index);
}

std::optional<std::uint64_t> vehicle_key(const Scenario& s, const std::string& sumo_id) {
  for (std::size_t i = 0; i < s.vehicles.size(); ++i)
    if (s.vehicles[i].id == sumo_id) return VehicleKey::of_listed(i);
  const std::size_t dot = sumo_id.rfind('.');
  if (dot == std::string::npos || dot + 1 == sumo_id.size()) return std::nullopt;
  const std::string flow = sumo_id.substr(0, dot);
  std::uint64_t index = 0;
  for (std::size_t i = dot + 1; i < sumo_id.size(); ++i) {
    if (sumo_id[i] < '0' || sumo_id[i] > '9') return std::nullopt;
    index = index * 10 + static_cast<std::uint64_t>(sumo_id[i] - '0');
  }
  if (index > VehicleKey::kIndexMask) return std::nullopt;
  for (std::size_t f = 0; f < s.flows.size(); ++f)
    if (s.flows[f].id == flow) return VehicleKey::of_flow(f, index);
  return std::nullopt;
}

const VehicleTypeSpec& vehicle_type(const Scenario& s, std::uint64_t key) {
  const std::string& type =
      VehicleKey::is_listed(key) ? s.vehicles.at(VehicleKey::index(key)).type : s.flows.at(VehicleKey::flow(key)).type;
  for (const VehicleTypeSpec& t : s.vehicle_types)
    if (t.id == type) return t;
  return s.vehicle_types.at(0);  // unreachable for a validated scenario
}

VehicleTraits draw_vehicle_traits(const RunOptions& ro, const VehicleTypeSpec& type, std::uint64_t key) {
  VehicleTraits t;
  const AccelSpec& acc = ro.accel_override.min_mps2 <= ro.accel_override.max_mps2 ? ro.accel_override : type.accel;
  if (acc.is_fixed()) {
    t.max_accel_mps2 = acc.min_mps2;
  } else {
    const double u = keyed_uniform({ro.seed, ro.replication, key, Purpose::accel}, 0);
    t.max_accel_mps2 = acc.min_mps2 + u * (acc.max_mps2 - acc.min_mps2);
  }
  t.equipped = ro.equipped_share > 0.0 &&
               keyed_uniform({ro.seed, ro.replication, key, Purpose::equipped}, 0) < ro.equipped_share;
  return t;
}

}  // namespace sasim::sim
