#pragma once
// Twin runs on sasim's own simulator: one scenario run with the speed advisory active on the
// equipped vehicles and once with it off, on the same keyed random streams, then every
// vehicle's crossing cycle compared signal by signal (ALGORITHMS.md §6).
#include <array>
#include <cstdint>
#include <limits>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "sas/corridor_advisory.h"
#include "sim/io/atspm.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace sasim::study {

/// How vehicles' maximum accelerations are drawn and what the predictor knows of them.
enum class AccelScenario : std::uint8_t {
  fixed,           ///< every vehicle 2.5 m/s^2, known
  random_known,    ///< U[2, 3.5] per vehicle; the predictor uses each vehicle's true value
  random_unknown,  ///< U[2, 3.5] per vehicle; the predictor assumes 2.75 for all
};
const char* to_string(AccelScenario a);

struct AccelSettings {
  double fixed_mps2 = 2.5;
  double random_min_mps2 = 2.0;
  double random_max_mps2 = 3.5;
  double assumed_mps2 = 2.75;
};

struct TwinConfig {
  std::uint64_t seed = 1;
  std::uint64_t replication = 0;
  double penetration = 0.0;  ///< share of equipped vehicles
  AccelScenario accel = AccelScenario::fixed;
  AccelSettings accel_settings;
  sas::PredictorChoice predictor;
  sas::SasParams sas;
  sas::AdvisoryOptions advisory;
  std::vector<double> prior_green_s;  ///< Algorithm B's prior (empty: minDur only)
  /// Per served signal (in discovery order): its own prior, used instead of the pooled one.
  std::vector<std::vector<double>> prior_green_by_signal_s;
  double duration_s = -1.0;    ///< < 0: the scenario's
  bool record_spat = false;    ///< keep every step's SPaT broadcasts in RunRecord::spat
  bool record_events = false;  ///< keep the ATSPM controller log in RunRecord::events (native host)
};

/// One row of predictions.csv: a predictor's SPaT broadcast for a running actuated green at one
/// step, with the green's actual end joined after it ended (NaN while it had not).
struct SpatRow {
  std::size_t signal = 0;  ///< served-signal index
  double time_s = 0.0;     ///< the step the broadcast is for
  double green_start_s = 0.0;
  char predictor = 'A';  ///< 'A' or 'B'
  sas::GreenEndBroadcast end;
  double actual_end_s = std::numeric_limits<double>::quiet_NaN();
};

/// One run's records, kept for the measures.
struct RunRecord {
  std::vector<sim::TripRecord> trips;      ///< finished and unfinished (arrival_s < 0)
  std::vector<sim::GreenRecord> greens;    ///< actuated greens of every served signal, in order
  std::vector<std::size_t> greens_signal;  ///< served-signal index of each entry of `greens`
  std::vector<sas::FinalLabel> labels;
  std::vector<std::uint64_t> advised;  ///< equipped vehicles that received advice
  std::vector<sas::GreenOutcome> predictions;
  /// Projected undelayed stop-line arrivals (counter time + distance / limit), per served signal.
  std::vector<std::vector<double>> arrivals_s;
  /// Per served signal: every vehicle that crossed one of its counters, with the fuel it had
  /// burnt by the end of that step (NaN where the host does not know it).
  std::vector<std::map<std::uint64_t, sim::FuelSoFar>> counted;
  /// Per served signal: start of each cycle by cycle index (NaN for cycles not seen).
  std::vector<std::vector<double>> cycle_starts_s;
  /// Per served signal: every phase the controller showed, as (start time, phase index).
  std::vector<std::vector<std::pair<double, int>>> phases;
  std::vector<SpatRow> spat;                ///< filled when TwinConfig::record_spat
  std::vector<sim::io::AtspmEvent> events;  ///< filled when TwinConfig::record_events
  std::int64_t replans = 0;
  std::int64_t vehicle_steps = 0;
};

/// One equipped vehicle that crossed a served signal in both twins, as the mismatch count sees it
/// (its last crossing of the signal in each twin): twin_crossings.csv of the detail replication.
struct VehicleCrossing {
  std::uint64_t key = 0;
  std::int64_t cycle[2] = {0, 0};  ///< [0] SAS twin, [1] no-SAS twin
  double time_s[2] = {0.0, 0.0};
  std::int32_t phase[2] = {0, 0};
  char state[2] = {'G', 'G'};  ///< the vehicle's movement state when it crossed
  std::int8_t counted = 0;     ///< crossed a counter of the signal in the SAS twin
  std::int8_t label = -1;      ///< the SAS twin's final label: -1 none, 0 WAIT, 1 PASS
  std::int64_t label_cycle = -1;
  double label_issued_s = std::numeric_limits<double>::quiet_NaN();
};

/// Measures of one twin pair at one served signal.
struct SignalMeasures {
  std::string signal;
  std::int64_t equipped_crossing = 0;  ///< equipped vehicles that crossed in both twins
  std::int64_t mismatches = 0;         ///< SAS twin crossed in a later cycle than the no-SAS twin
  std::int64_t earlier = 0;            ///< SAS twin crossed in an earlier cycle
  std::int64_t labelled = 0;           ///< vehicles with a PASS/WAIT label at crossing
  std::int64_t correct = 0;
  std::int64_t false_pass = 0;     ///< told PASS, crossed in a later cycle
  std::int64_t false_wait = 0;     ///< told WAIT, though the no-SAS twin passed in that cycle
  double accuracy = 0.0;           ///< correct / labelled (NaN without labels)
  double mismatch_accuracy = 0.0;  ///< the paper's figure: 1 - mismatches / equipped_crossing
  /// The same over the vehicles the signal advised (crossed one of its counters in the SAS twin).
  std::int64_t advised_crossing = 0, advised_mismatches = 0;
  double advised_accuracy = 0.0;  ///< 1 - advised_mismatches / advised_crossing (NaN without any)
  // green-length errors, predicted minus actual, one per completed actuated green (SAS twin)
  std::vector<double> err_a_s, err_b08_s, err_b01_s, err_oracle_s;
  // phase termination counts (SAS twin, then no-SAS twin)
  std::int64_t omit = 0, gap_out = 0, max_out = 0, greens = 0;
  std::int64_t omit_off = 0, gap_out_off = 0, max_out_off = 0, greens_off = 0;
  /// Percent on green per cycle (ATSPM arrival on green): a counted vehicle arrives when it first
  /// stops on the approach, or else reaches the stop line, and is on green if the actuated green shows then.
  std::vector<double> pog, pog_off;
  /// Percent on green per cycle of the projected undelayed arrivals (counter time + distance / limit).
  std::vector<double> pog_projected, pog_projected_off;
  /// Purdue Coordination Diagram of the run (only when compare() is asked for detail): per
  /// arrival {cycle start, arrival - cycle start, on green}, per cycle {cycle start, green start,
  /// green end, yellow end} relative to the cycle start; [0] SAS twin, [1] no-SAS twin.
  std::array<std::vector<std::array<double, 3>>, 2> pcd_arrivals;
  std::array<std::vector<std::array<double, 4>>, 2> pcd_cycles;
  /// Every equipped vehicle that crossed the signal in both twins, advised there or not
  /// (VehicleCrossing::counted), only when compare() is asked for detail.
  std::vector<VehicleCrossing> crossings;
  /// Error of Algorithm A's and B's likelyTime against the actual green end (SAS twin), by time
  /// to green end in bins of kSpatBin_s: sums of |error| and counts.
  std::array<std::array<double, 8>, 2> spat_abs_err_s{};
  std::array<std::array<std::int64_t, 8>, 2> spat_n{};
  double mean_green_s = 0.0, mean_green_off_s = 0.0;
};

/// Width of the time-to-green-end bins of SignalMeasures::spat_abs_err_s (the last is open).
inline constexpr double kSpatBin_s = 5.0;

/// Fuel of one group of vehicles over three stretches, under both HBEFA3 cut-off rules:
/// g[segment][rule][twin], twin 0 the SAS twin, 1 the no-SAS twin.
struct FuelBySegment {
  enum Segment {
    trip = 0,
    approach = 1,
    through_exit = 2
  };  ///< whole trip; counter to stop line; counter to the exit link's end
  std::array<std::array<std::array<double, 2>, sim::kFuelCutoffs>, 3> g{};
  std::int64_t vehicles = 0;           ///< in the trip totals
  std::int64_t approach_vehicles = 0;  ///< vehicle-approaches in the segment totals
};

struct TwinMeasures {
  std::vector<SignalMeasures> signals;
  FuelBySegment fuel_advised, fuel_ordinary;
  std::int64_t equipped = 0, ordinary = 0;  ///< finished in both twins
  double fuel_equipped_sas_g = 0, fuel_equipped_off_g = 0;
  double fuel_ordinary_sas_g = 0, fuel_ordinary_off_g = 0;
  std::int64_t advised = 0;  ///< equipped vehicles that received advice and finished in both twins
  double fuel_advised_sas_g = 0, fuel_advised_off_g = 0;
  double tt_equipped_sas_s = 0, tt_equipped_off_s = 0;  ///< mean travel times
  double tt_ordinary_sas_s = 0, tt_ordinary_off_s = 0;
  std::int64_t replans = 0;
  std::int64_t vehicle_steps = 0;
  /// Saving in percent: 100 (1 - with / without); NaN when there is nothing to compare.
  static double saving_pct(double with, double without);
};

/// Runs one scenario once, with the advisory layer observing (and, if `advise`, advising).
RunRecord run_once(const sim::Scenario& sc, const TwinConfig& cfg, bool advise,
                   const std::vector<double>& oracle_green_s);

/// The same on a simulation the caller made (and reads afterwards), calling `extra` (if any)
/// at every step before the advisory layer plans and after it took the step's events.
RunRecord run_with_advisory(sim::Simulation& sim, const sim::Scenario& sc, const TwinConfig& cfg, bool advise,
                            const std::vector<double>& oracle_green_s, sim::StepHook* extra);

/// predictions.csv: one row per SPaT broadcast (see docs/study-format.md), optionally after
/// leading columns (`lead_header` like "cell,", `lead_value` like "3,").
void write_predictions(std::ostream& os, const std::vector<SpatRow>& rows, const std::vector<std::string>& signal_names,
                       const std::string& lead_header, const std::string& lead_value, bool header);

/// Runs both twins and compares them.
TwinMeasures run_twin(const sim::Scenario& sc, const TwinConfig& cfg);

/// Compares two records (SAS twin, no-SAS twin).
TwinMeasures compare(const sim::Scenario& sc, const RunRecord& sas_on, const RunRecord& sas_off,
                     const std::vector<std::string>& signal_names, bool detail = false);

/// The phases other than `actuated_phase` of signal `sig` (the simulator's signal index `signal`)
/// in which every movement that the actuated green gives the approach of these actuator
/// detectors is green as well: SignalSetup::serving_phases of the approach.
std::vector<int> serving_phases(const sim::SignalSpec& sig, const sim::Network& net, int signal, int actuated_phase,
                                const std::vector<int>& actuators);

/// Names of the signals the advisory serves in a scenario (actuated signals with counters).
std::vector<std::string> served_signals(const sim::Scenario& sc);

// The pieces of the native host that another host (validation/host, SUMO through libsumo) needs
// to feed the advisory layer exactly as the native host does.

/// Distance ahead within which an equipped vehicle is advised about its next signal.
inline constexpr double kAdviceHorizon_m = 2000.0;

/// One approach of a served signal: counters and the actuators the counted vehicles reach. A
/// counter on an upstream link may feed several actuator lanes, and several counter lanes one
/// actuator lane; each connected group is one approach, so every counted vehicle is expected at
/// the approach's actuators and leaves its queue over the approach's stop bars.
struct ServedApproach {
  std::vector<int> counters;   ///< counter detectors
  std::vector<int> actuators;  ///< actuator detectors, one per lane
  std::vector<int> stop_bars;  ///< stop-bar detectors downstream of the actuators
};

/// One served signal: an actuated time-gap signal whose actuators have counters upstream.
/// Signal and detector indices are the simulator's, which for scenario detectors are their
/// positions in `Scenario::detectors` and for signals their positions in `Scenario::signals`.
struct Served {
  int signal = 0;
  std::string name;
  int actuated_phase = 0;
  std::vector<ServedApproach> approaches;  ///< keyed 0..n-1 as in `setup.phase` (distances and limits there)
  sas::SignalSetup setup;
  /// Lanes ending at the signal none of whose movements the actuated green serves (e.g. a
  /// left-turn lane of a protected left phase on an approach of the actuated one): their vehicles
  /// are not the actuated phase's, so the advisory lets them go (sorted).
  std::vector<int> unserved_lanes;
};

/// Finds, for each time-gap signal, its actuated phase and the approaches (counters feeding actuators) of it.
std::vector<Served> discover(const sim::Scenario& sc, const sim::Network& net);

/// The advisory layer's setups for the served signals, with the prior of `cfg` and the oracle
/// greens unpacked from `packed_oracle` (see pack_greens).
std::vector<sas::SignalSetup> advisory_setups(const std::vector<Served>& served, const TwinConfig& cfg,
                                              const std::vector<double>& packed_oracle);

/// The maximum acceleration the predictor assumes for a vehicle whose true value is `true_mps2`.
double assumed_accel_mps2(const TwinConfig& cfg, double true_mps2);

/// Simulator options of one twin: seed, replication, equipped share and acceleration draw.
sim::RunOptions run_options(const TwinConfig& cfg);

/// Greens of each served signal packed as [n, g0, g1, ...], one series per signal (the oracle's input).
std::vector<double> pack_greens(const RunRecord& r, std::size_t served);

/// Projected undelayed stop-line arrival of a counter crossing: counter time + distance / limit (the POG input).
double projected_arrival_s(const Served& s, int approach, double counter_time_s);

}  // namespace sasim::study
