#pragma once
// The lane a vehicle is inserted on, as SUMO 1.15 chooses it from the vehicle's departLane
// (MSEdge::getDepartLane and the functions it calls). The functions are pure: the caller reads
// each lane of the departure link into plain data (allowed, occupancy, its rearmost vehicle, does
// it lead to the next link of the route, its bestLanes length) and gets a lane index back.
//
// SUMO 1.15 calls getDepartLane anew at every insertion attempt (MSEdge::insertVehicle); when the
// insertion on the chosen lane fails, no other lane is tried in that step: the vehicle waits and
// chooses again next step ("random" draws again). A lane refused once in a step refuses every
// later vehicle of that edge in the same step (MSEdge::myFailedInsertionMemory), while vehicles
// choosing another lane are still tried.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sasim::sim {

/// SUMO's DepartLaneDefinition as a scenario gives it (departLane="...").
enum class DepartLaneMode {
  own,      ///< not given: sasim's own choice (least occupied lane that follows the route; README "lane choice")
  index,    ///< a lane index: DepartLaneDefinition::GIVEN
  first,    ///< "first": the first (rightmost) allowed lane, FIRST_ALLOWED (also SUMO's default)
  free,     ///< "free": getFreeLane over all allowed lanes, FREE
  best,     ///< "best": getFreeLane over the lanes with the longest bestLanes continuation, BEST_FREE
  random,   ///< "random": a uniformly drawn allowed lane, RANDOM
  allowed,  ///< "allowed": getFreeLane over the lanes with a link to the next route link, ALLOWED_FREE
};

struct DepartLane {
  DepartLaneMode mode = DepartLaneMode::own;
  int index = -1;  ///< for DepartLaneMode::index: the lane index (0 = rightmost)
  bool operator==(const DepartLane&) const = default;
};

/// "first", "free", "best", "random", "allowed" or a non-negative integer; nullopt otherwise.
std::optional<DepartLane> parse_depart_lane(std::string_view text);

/// The departLane text of `d` ("2", "free", ...); empty for DepartLaneMode::own.
std::string depart_lane_text(const DepartLane& d);

/// MSLane::getBruttoOccupancy: (length + minGap of the vehicles on the lane, plus the part of the
/// lane a vehicle on the next lane still covers with its back, less the part of the rearmost
/// vehicle that sticks out behind the lane start) / lane length, capped at 1.
/// `partial_back_m` is that covering vehicle's back in this lane's coordinates (none: nullopt);
/// `rear_pos_m` / `rear_length_m` the front position and length of the rearmost vehicle on the lane.
double brutto_occupancy(double brutto_length_sum_m, double lane_length_m, std::optional<double> partial_back_m,
                        bool has_rear, double rear_pos_m, double rear_length_m);

/// One lane of the departure link, index 0 = rightmost.
struct DepartLaneInput {
  bool allowed = true;            ///< the vehicle's class may use the lane (MSLane::allowsVehicleClass)
  double brutto_occupancy = 0.0;  ///< MSLane::getBruttoOccupancy (a fraction; see brutto_occupancy())
  bool has_last = false;          ///< a vehicle is fully on the lane (getLastFullVehicle != nullptr)
  double last_pos_m = 0.0;        ///< front position of the rearmost vehicle fully on the lane
  bool leads_to_next = true;      ///< the lane has a link to the next link of the route (allowedLanes(next))
  double best_length_m = 0.0;     ///< MSVehicle::LaneQ::length from updateBestLanes (only for "best")
};

/// MSEdge::getFreeLane over `candidates` (lane indices in ascending order): the lane whose rearmost
/// vehicle is furthest ahead of `depart_pos_m` (an empty lane counts as `edge_length_m` ahead; the
/// gap must exceed 0; the first lane wins ties); if no lane has a positive gap, the lane with the
/// least brutto occupancy (the first on ties). -1 when `candidates` is empty.
int free_lane(const std::vector<DepartLaneInput>& lanes, const std::vector<int>& candidates, double edge_length_m,
              double depart_pos_m);

/// The "best" candidates of MSEdge::getDepartLane (BEST_FREE): lanes whose bestLanes length is the
/// largest; beyond BEST_LANE_LOOKAHEAD (3000 m) every lane that reaches 3000 m past
/// `depart_pos_upper_m` qualifies.
std::vector<int> best_candidates(const std::vector<DepartLaneInput>& lanes, double depart_pos_upper_m);

/// SUMO's BEST_LANE_LOOKAHEAD (MSEdge.cpp).
inline constexpr double kBestLaneLookahead_m = 3000.0;

/// What getDepartLane needs besides the lanes.
struct DepartLaneQuery {
  DepartLane lane;
  double edge_length_m = 0.0;
  /// MSEdge::getDepartPosBound(veh, false): the given departPos, or 0 for the default ("base").
  double depart_pos_lower_m = 0.0;
  /// MSEdge::getDepartPosBound(veh, true): the given departPos, or the edge length for the default.
  double depart_pos_upper_m = 0.0;
  bool route_has_next = false;  ///< the route continues after this link ("allowed" then filters by it)
  /// For "random": RandHelper::getRandomFrom's index into the allowed lanes, drawn by the caller
  /// with random_index() (-1: not drawn).
  int random_draw = -1;
};

/// MSEdge::getDepartLane (SUMO 1.15, microsim): the lane index to insert on, or -1 when there is
/// none (a given index beyond the lanes or not allowed, or no candidate): the insertion then fails
/// this step. Not for DepartLaneMode::own (returns -1).
int depart_lane(const DepartLaneQuery& q, const std::vector<DepartLaneInput>& lanes);

/// Number of allowed lanes: the `n` random_index() draws below for "random".
int allowed_lane_count(const std::vector<DepartLaneInput>& lanes);

/// RandHelper::rand(int n): 32-bit words masked to the smallest power of two above n - 1, drawn
/// until one is below n. `next_word` returns the next 32-bit word of the generator.
template <class WordSource>
int random_index(int n, WordSource&& next_word) {
  std::uint32_t used = static_cast<std::uint32_t>(n - 1);
  used |= used >> 1;
  used |= used >> 2;
  used |= used >> 4;
  used |= used >> 8;
  used |= used >> 16;
  int result = 0;
  do {
    result = static_cast<int>(static_cast<std::uint32_t>(next_word()) & used);
  } while (result >= n);
  return result;
}

}  // namespace sasim::sim
