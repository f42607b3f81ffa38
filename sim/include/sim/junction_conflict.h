#pragma once
// Vehicles inside a junction as SUMO 1.15 sees them from a crossing movement: where two vias
// (internal lanes) cross (MSLink::setRequestInformation), and how fast a vehicle may go towards
// a crossing whose foe via still holds a vehicle short of the crossing point
// (MSVehicle::adaptToJunctionLeader, fed by MSLink::getLeaderInfo). Pure functions, so tests can
// call them.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/krauss.h"

namespace sasim::sim {

/// SUMO_const_laneWidth: a lane's width when the network gives none.
inline constexpr double kDefaultLaneWidth_m = 3.2;
/// JUNCTION_BLOCKAGE_TIME: a foe halting this long inside the junction makes a vehicle stopped
/// for it withdraw its request (MSVehicle::checkLinkLeader).
inline constexpr double kJunctionBlockage_s = 30.0;

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// Position::distanceTo2D.
inline double distance_2d(const Point2& a, const Point2& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
}

/// PositionVector::length2D.
inline double shape_length_m(const std::vector<Point2>& shape) {
  double len = 0.0;
  for (std::size_t i = 1; i < shape.size(); ++i) len += distance_2d(shape[i - 1], shape[i]);
  return len;
}

/// Where segment p11-p12 meets segment p21-p22, as the share `mu` of the first (PositionVector::
/// intersects with no tolerance). Coincident segments meet in the middle of their overlap.
bool segments_meet(const Point2& p11, const Point2& p12, const Point2& p21, const Point2& p22, Point2& at);

/// PositionVector::intersectsAtLengths2D: the distances along `shape` at which `other` crosses
/// it, in the order of other's segments.
std::vector<double> intersections_at_lengths(const std::vector<Point2>& shape, const std::vector<Point2>& other);

/// One via's geometry as MSLink::setRequestInformation reads it.
struct ViaGeometry {
  std::vector<Point2> shape;
  double length_m = 0.0;  ///< the lane's length (may differ from the shape's)
  double width_m = kDefaultLaneWidth_m;
};

/// The crossing of via `own` with via `foe` (MSLink::setRequestInformation, vias that neither
/// share their origin nor their target): the length of each beyond the crossing point, with the
/// crossing point moved back by half the other's width and geometry turned into lane positions.
/// `crosses` is false when the shapes do not meet (SUMO then keeps a dummy that no vehicle
/// reaches).
struct CrossingLengths {
  bool crosses = false;
  double behind_m = 0.0;      ///< own via beyond the crossing point
  double foe_behind_m = 0.0;  ///< foe via beyond the crossing point
};
CrossingLengths crossing_lengths(const ViaGeometry& own, const ViaGeometry& foe);

/// The safe speed towards a crossing whose foe, a vehicle at `gap_m` (negative: it overlaps the
/// own path) moving at `leader_speed_mps`, has not yet passed the crossing point
/// (MSVehicle::adaptToJunctionLeader). With a gap it follows; overlapping, it stops before the
/// junction (`dist_to_entry_m` ahead). When the leader only crosses the path
/// (`dist_to_crossing_m` >= 0), it may still drive up to the crossing point as fast as arriving
/// there after the leader has left it allows, but not beyond stopping `min_gap_m` short of it.
inline double junction_leader_speed_mps(const KraussParams& kp, double speed_mps, double gap_m, double leader_speed_mps,
                                        double leader_decel_mps2, double dist_to_entry_m, double dist_to_crossing_m,
                                        double min_gap_m, double dt_s) {
  double v = 0.0;
  if (gap_m >= 0.0)
    v = follow_speed_mps(kp, speed_mps, gap_m, leader_speed_mps, leader_decel_mps2, dt_s);
  else
    v = stop_speed_mps(kp, speed_mps, dist_to_entry_m - kPositionEps_m, dt_s);
  if (dist_to_crossing_m >= 0.0) {
    const double v_stop = stop_speed_mps(kp, speed_mps, dist_to_crossing_m - min_gap_m, dt_s);
    const double leader_dist_to_crossing = dist_to_crossing_m - gap_m;
    // When the leader will have passed the crossing point; arriving there no sooner.
    const double leader_past_s = leader_dist_to_crossing / std::max(leader_speed_mps, kHaltingSpeed_mps);
    const double v_final = std::max(speed_mps, 2.0 * (dist_to_crossing_m - min_gap_m) / leader_past_s - speed_mps);
    const double v2 = speed_mps + (v_final - speed_mps) / leader_past_s * dt_s;
    v = std::max(v, std::min(v2, v_stop));
  }
  return v;
}

}  // namespace sasim::sim
