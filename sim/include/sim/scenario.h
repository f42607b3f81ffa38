#pragma once
// A scenario as plain data: network, signals, detectors, vehicle types, demand and run settings.
// Loaders (sim_io) fill it from files; the simulator only reads it.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/depart_lane.h"
#include "sim/fuel.h"
#include "sim/krauss.h"
#include "sim/lane_change.h"
#include "sim/time_gap_rule.h"

namespace sasim::sim {

/// Where an item was defined, so errors found later still name the file and line.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string element = {};  ///< for items read from XML (SUMO import): the element, e.g. <edge id="x">
};

struct NodeSpec {
  std::string id;
  double x_m = 0.0;
  double y_m = 0.0;
  SourceLocation where;
};

struct LinkSpec {
  std::string id;
  std::string from_node;
  std::string to_node;
  double length_m = 0.0;
  double speed_limit_mps = 13.89;
  int lanes = 1;
  SourceLocation where;
};

/// A permitted movement from one lane to a lane of the next link, optionally signal-controlled.
/// Where a movement's via crosses another movement's via, as SUMO places the crossing point
/// (MSLink::setRequestInformation, sim/junction_conflict.h). A vehicle approaching the crossing
/// treats a foe that has not yet passed it as a leader (MSLink::getLeaderInfo).
struct ViaCrossing {
  int foe = -1;           ///< index into Scenario::connections: the movement crossed
  double behind_m = 0.0;  ///< the own via's length beyond the crossing point
  double foe_at_m = 0.0;  ///< distance from the start of the foe's stretch (below) to the crossing point
  /// The stretch of the foe's via that SUMO holds as one internal lane: all of it, unless the foe
  /// waits inside its junction (its via then has a part before and a part after the waiting
  /// point). A stretch that ends before the via's end is one whose vehicles always block.
  double foe_from_m = 0.0;
  std::optional<double> foe_to_m{};  ///< absent: the via's end
};

struct ConnectionSpec {
  std::string from_link;
  int from_lane = 0;
  std::string to_link;
  int to_lane = 0;
  std::string signal;          ///< controlling signal id; empty for an uncontrolled movement
  int signal_index = -1;       ///< position of this movement in the signal's state string
  char direction = 's';        ///< r, s, l or t (turn-around); informational
  std::vector<int> yields_to;  ///< indices (into Scenario::connections) of the priority movements this one yields to
  SourceLocation where;
  /// The movement's way through the junction (SUMO's internal lane): its length and speed limit.
  /// Absent, the vehicle passes from the end of the from lane straight onto the to lane. (After
  /// `where`, with initializers, so that brace-initialised connections need not list them.)
  std::optional<double> via_length_m{};
  std::optional<double> via_speed_mps{};
  /// The junction must be kept clear on this movement (SUMO's MSVehicle::keepClear: the junction
  /// has foes and the connection's keepClear holds): a vehicle does not enter the via while the
  /// space beyond it, up to the last halting vehicle, cannot take it. Needs a via.
  bool keep_clear = false;
  /// SUMO lets this movement's vehicles into the junction to wait at an internal stop position
  /// (a `cont` link: the via splits at an internal junction). sasim keeps them at the line to
  /// find their gap, but does not slow them there to see their foes (the foe-visibility stop of
  /// other movements without priority, MSVehicle::processLinkApproaches skips cont links).
  bool waits_inside = false;
  /// The vias this movement's via crosses (needs a via; not for a movement that waits inside).
  std::vector<ViaCrossing> crossings{};
  /// The via's width: where a crossing point lies for the foe, and how far past it the foe is clear.
  double via_width_m = 3.2;
};

enum class ControllerKind : std::uint8_t {
  fixed_time,     ///< static program; phase at time t is (t - offset) mod cycle
  time_gap,       ///< the paper's time-gap actuated rule with a fixed cycle
  sumo_actuated,  ///< SUMO 1.15 type="actuated" (max-gap, detector-gap, passing-time)
};

enum class PhaseRole : std::uint8_t {
  fixed,        ///< runs its duration
  actuated,     ///< extends between min and max by its controller's rule
  coordinated,  ///< absorbs what the other phases leave so the cycle length holds
};

struct PhaseSpec {
  std::string state;        ///< one of r y g G s o O per controlled movement
  double duration_s = 0.0;  ///< nominal duration (fixed phases; initial value elsewhere)
  double min_dur_s = 0.0;
  double max_dur_s = 0.0;
  PhaseRole role = PhaseRole::fixed;
  std::vector<std::string> actuators;  ///< detector ids that extend this phase (time_gap)
  double earliest_end_s = -1.0;        ///< sumo_actuated coordination: -1 for unset
  double latest_end_s = -1.0;
  SourceLocation where;
};

/// Parameters of SUMO's actuated logic (sumo-internals §4.1).
struct SumoActuatedParams {
  double max_gap_s = 3.0;
  double detector_gap_s = 2.0;
  double passing_time_s = 1.9;
  bool coordinated = false;
};

struct SignalSpec {
  std::string id;
  ControllerKind kind = ControllerKind::fixed_time;
  double cycle_s = 0.0;  ///< 0: the sum of phase durations
  double offset_s = 0.0;
  std::vector<PhaseSpec> phases;
  double min_gap_s = 3.0;  ///< time_gap: largest gap between actuations
  GreenEndRule green_end_rule = GreenEndRule::last_vehicle_clears;
  SumoActuatedParams sumo;
  SourceLocation where;
};

enum class DetectorRole : std::uint8_t {
  loop,      ///< plain induction loop (measurements only)
  stop_bar,  ///< at the stop line
  actuator,  ///< extends an actuated green
  counter,   ///< upstream detector feeding the predictor
};

struct DetectorSpec {
  std::string id;
  std::string link;
  int lane = 0;
  double pos_m = 0.0;  ///< distance of the loop from the link's start
  DetectorRole role = DetectorRole::loop;
  std::string signal;  ///< the signal an actuator or counter serves
  std::string note;    ///< e.g. why it sits on the upstream link
  SourceLocation where;
};

/// Maximum acceleration of the vehicles of a type: fixed, or drawn per vehicle from a range.
struct AccelSpec {
  double min_mps2 = 2.6;
  double max_mps2 = 2.6;  ///< equal to min: fixed
  bool is_fixed() const { return min_mps2 == max_mps2; }
};

struct VehicleTypeSpec {
  std::string id;
  KraussParams krauss;
  AccelSpec accel;  ///< overrides krauss.accel_mps2 per vehicle when it is a range
  double length_m = 5.0;
  double min_gap_m = 2.5;
  double speed_factor_mean = 1.0;
  double speed_factor_dev = 0.1;
  double speed_factor_min = 0.2;
  double speed_factor_max = 2.0;
  BodyParams body;
  bool changes_lanes = true;     ///< false: never changes lanes within a link (keeps the lane it entered on)
  LaneChangeParams lane_change;  ///< LC2013's lc* parameters (SUMO 1.15's defaults)
  SourceLocation where;
};

/// The lc_* keys of a vehicle type and the LaneChangeParams field each sets (one list for the
/// reader, the writer and validation).
struct LaneChangeKey {
  const char* key;
  double LaneChangeParams::*field;
};
inline constexpr std::array<LaneChangeKey, 10> kLaneChangeKeys{{
    {"lc_strategic", &LaneChangeParams::strategic},
    {"lc_cooperative", &LaneChangeParams::cooperative},
    {"lc_speed_gain", &LaneChangeParams::speed_gain},
    {"lc_keep_right", &LaneChangeParams::keep_right},
    {"lc_assertive", &LaneChangeParams::assertive},
    {"lc_lookahead_left", &LaneChangeParams::lookahead_left},
    {"lc_speed_gain_right", &LaneChangeParams::speed_gain_right},
    {"lc_keep_right_acceptance_time_s", &LaneChangeParams::keep_right_acceptance_time_s},
    {"lc_overtake_delta_speed_factor", &LaneChangeParams::overtake_delta_speed_factor},
    {"lc_cooperative_speed", &LaneChangeParams::cooperative_speed},
}};

struct RouteSpec {
  std::string id;
  std::vector<std::string> links;
  SourceLocation where;
};

/// Turning fractions at the downstream end of a link.
struct TurnSpec {
  std::string at_link;
  std::vector<std::pair<std::string, double>> to;  ///< (next link, fraction), fractions sum to 1
  SourceLocation where;
};

enum class FlowMode : std::uint8_t { period, probability };

struct FlowSpec {
  std::string id;
  std::string type;
  std::string from_link;  ///< entry link (first link of every route of the flow)
  FlowMode mode = FlowMode::probability;
  double period_s = 0.0;           ///< period mode: headway between departures
  double probability_per_s = 0.0;  ///< probability mode: chance of a departure each second
  double begin_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  std::optional<std::int64_t> number;                  ///< period mode: stop after this many vehicles
  std::vector<std::pair<std::string, double>> routes;  ///< (route id, weight); empty: draw by turning fractions
  SourceLocation where;
  DepartLane depart_lane{};   ///< lane on the entry link (SUMO's departLane)
  double depart_speed_mps{};  ///< speed at insertion (SUMO's departSpeed)
  bool depart_speed_max{};    ///< insert at the highest safe speed up to the lane's limit
};

/// One explicitly listed vehicle (a trip with its own route and departure).
struct VehicleSpec {
  std::string id;
  std::string type;
  std::string route;
  double depart_s = 0.0;
  double depart_pos_m = -1.0;     ///< front position at insertion; < 0: length + 0.1 ("base")
  double depart_speed_mps = 0.0;  ///< speed at insertion
  bool depart_speed_max = false;  ///< insert at the highest safe speed up to the lane's limit
  SourceLocation where;
  DepartLane depart_lane{};  ///< lane on the first link of its route (SUMO's departLane)
};

struct RunSpec {
  double duration_s = 3600.0;
  std::uint64_t seed = 42;
  double step_s = 1.0;  ///< the simulator is built for 1 s; other values are rejected
  /// Lane changes within links (SUMO 1.15's LC2013). Off: a vehicle keeps the lane it took when it
  /// entered a link, which the simulator then chooses so that the route can be followed.
  bool lane_changing = true;
  SourceLocation where;
};

struct Scenario {
  std::string name;
  std::string source_file;
  std::vector<NodeSpec> nodes;
  std::vector<LinkSpec> links;
  std::vector<ConnectionSpec> connections;
  std::vector<SignalSpec> signals;
  std::vector<DetectorSpec> detectors;
  std::vector<VehicleTypeSpec> vehicle_types;
  std::vector<RouteSpec> routes;
  std::vector<TurnSpec> turns;
  std::vector<FlowSpec> flows;
  std::vector<VehicleSpec> vehicles;  ///< in departure order
  RunSpec run;
};

/// One problem found in a scenario: where, which field, what is wrong.
struct ScenarioIssue {
  SourceLocation where;
  std::string field;
  std::string message;
};

/// Bounds of the numbers a scenario may hold. Beyond them the model means nothing, and times in
/// integer milliseconds or positions in doubles would overflow or lose their resolution.
inline constexpr double kMaxTime_s = 1e7;        ///< durations, times and offsets (about 115 days)
inline constexpr double kMaxLength_m = 1e6;      ///< link lengths
inline constexpr double kMaxSpeed_mps = 1000.0;  ///< speed limits and top speeds
inline constexpr int kMaxLanes = 64;

/// Whether normal(mean, dev) draws fall into [min, max] often enough (at least 1e-4 of them)
/// for the re-drawing of a truncated speed factor to end; always true without spread.
bool speed_factor_reachable(double mean, double dev, double min, double max);

/// Checks a scenario for consistency (references resolve, durations and lengths make sense,
/// phases fill the cycle, detectors lie on their links, every route is connected). Returns
/// every issue found, in definition order; empty means valid.
std::vector<ScenarioIssue> validate(const Scenario& s);

/// What is legal but probably not meant: no demand, no signal. The commands print these as
/// warnings; a command that cannot do its job without the thing refuses on its own.
std::vector<ScenarioIssue> scenario_warnings(const Scenario& s);

/// Formats an issue as `file:line: field: message`.
std::string to_string(const ScenarioIssue& issue);

/// A detector role as scenario files and outputs spell it (loop, stop_bar, actuator, counter).
const char* to_string(DetectorRole role);

}  // namespace sasim::sim
