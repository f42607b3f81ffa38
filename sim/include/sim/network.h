#pragma once
// A scenario's network as plain data, built once: lanes, links, connections, detectors with their
// distances along the lanes to the stop line they serve, and every signal's controller wiring
// (the detectors of each phase and each detector's T_a-i). The native simulator steps over it and
// the SUMO hosts wire their controllers from it, so no host computes any of this a second time.
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/scenario.h"
#include "sim/signal.h"

namespace sasim::sim {

/// One lane. Lanes are numbered link by link in scenario order, lane 0 (rightmost) first; the
/// internal lanes (one per connection with a via, in connection order) follow all of them.
struct LaneInfo {
  int link = 0;
  int index = 0;  ///< within its link
  double length_m = 0.0;
  double speed_mps = 0.0;
  std::string id;        ///< link id + "_" + lane index (SUMO's lane id)
  std::vector<int> out;  ///< connections leaving this lane, in scenario order
  std::vector<int> in;   ///< lanes with a connection into this one, in scenario order
  int sumo_index = 0;    ///< position in netconvert's lane order (internal edges first, edges sorted by id)
  /// The way through a junction of connection `via_of` (SUMO's internal lane): not in its link's
  /// lane list; `link` and `index` are those of the connection's from lane, `id` SUMO-like
  /// (":<node>_<n>_<k>").
  bool internal = false;
  int via_of = -1;
};

struct LinkInfo {
  std::string id;
  std::vector<int> lanes;  ///< lane numbers, rightmost first
  int turn = -1;           ///< index into Scenario::turns, -1 without turning fractions
  bool sink = true;        ///< no connection leaves the link
};

/// A movement from one lane into a lane of the next link (index = position in Scenario::connections).
struct ConnectionInfo {
  int from_lane = -1;
  int to_lane = -1;
  int signal = -1;               ///< controlling signal, -1 uncontrolled
  int signal_index = -1;         ///< position of the movement in the signal's state string
  std::vector<int> yields_to;    ///< priority movements a permissive one must find a gap in
  std::vector<int> merge_peers;  ///< other connections from another lane into the same lane
  int via_lane = -1;             ///< its internal lane (LaneInfo::internal), -1 without a via
  bool keep_clear = false;       ///< ConnectionSpec::keep_clear (only with a via)
  bool waits_inside = false;     ///< ConnectionSpec::waits_inside
  std::vector<ViaCrossing> crossings;  ///< ConnectionSpec::crossings
  double via_width_m = 3.2;            ///< ConnectionSpec::via_width_m
};

struct DetectorInfo {
  std::string id;
  int lane = 0;
  double pos_m = 0.0;
  DetectorRole role = DetectorRole::loop;
  int signal = -1;
  bool automatic = false;  ///< placed by the SUMO-actuated rule, not by the scenario
  /// Distance along the lanes to the stop line of `signal` (the loop may sit on an upstream
  /// link); NaN without a signal, infinite when no lane sequence reaches that stop line.
  double to_stop_line_m = std::numeric_limits<double>::quiet_NaN();
};

struct Network {
  std::vector<LinkInfo> links;
  std::vector<LaneInfo> lanes;
  std::vector<ConnectionInfo> connections;
  /// The scenario's detectors at their scenario index, then SUMO-actuated signals' automatic loops.
  std::vector<DetectorInfo> detectors;
  /// Per signal, what its controller is built with (sim::make_controller).
  std::vector<ControllerWiring> wiring;
  std::unordered_map<std::string, int> link_index, signal_index, detector_index;

  /// Lane number of lane `index` of link `link_id`; -1 when there is no such lane.
  int lane(const std::string& link_id, int index) const;
  /// Length from the start of `lane` to the next stop line of `signal` along the connections
  /// (the shortest way, at most five links, vias of the junctions on the way included); infinity
  /// when none is reached. A stop line is at the end of its approach lane, before any via.
  double lane_start_to_line_m(int lane, int signal) const;
};

/// The network of a scenario that passed validate().
Network describe_network(const Scenario& scenario);

/// A detector's distance along the lanes to its signal's stop line; to its own lane's end when no
/// lane sequence reaches one.
double distance_to_stop_line_m(const DetectorInfo& detector, const LaneInfo& lane);

/// The paper's T_a-i = ceil(D / SL) for a detector: D its distance along the lanes to its
/// signal's stop line (distance_to_stop_line_m), SL the limit of the detector's lane.
double actuator_to_stop_line_s(const DetectorInfo& detector, const LaneInfo& lane);

}  // namespace sasim::sim
