#pragma once
// Twin runs on sasim's own simulator: one scenario run with the speed advisory active on the
// equipped vehicles and once with it off, on the same keyed random streams, then every
// vehicle's crossing cycle compared signal by signal (ALGORITHMS.md §6).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sas/corridor_advisory.h"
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
  std::vector<double> prior_green_s;  ///< Algorithm B's prior (empty: minDur only)
  /// Per served signal (in discovery order): its own prior, used instead of the pooled one.
  std::vector<std::vector<double>> prior_green_by_signal_s;
  double duration_s = -1.0;           ///< < 0: the scenario's
};

/// One run's records, kept for the measures.
struct RunRecord {
  std::vector<sim::TripRecord> trips;  ///< finished and unfinished (arrival_s < 0)
  std::vector<sim::GreenRecord> greens;  ///< actuated greens of every served signal, in order
  std::vector<std::size_t> greens_signal;  ///< served-signal index of each entry of `greens`
  std::vector<sas::FinalLabel> labels;
  std::vector<std::uint64_t> advised;  ///< equipped vehicles that received advice
  std::vector<sas::GreenOutcome> predictions;
  /// Projected undelayed stop-line arrivals (counter time + distance / limit), per served signal.
  std::vector<std::vector<double>> arrivals_s;
  std::int64_t replans = 0;
  std::int64_t vehicle_steps = 0;
};

/// Measures of one twin pair at one served signal.
struct SignalMeasures {
  std::string signal;
  std::int64_t equipped_crossing = 0;  ///< equipped vehicles that crossed in both twins
  std::int64_t mismatches = 0;         ///< SAS twin crossed in a later cycle than the no-SAS twin
  std::int64_t earlier = 0;            ///< SAS twin crossed in an earlier cycle
  std::int64_t labelled = 0;           ///< vehicles with a PASS/WAIT label at crossing
  std::int64_t correct = 0;
  std::int64_t false_pass = 0;         ///< told PASS, crossed in a later cycle
  std::int64_t false_wait = 0;         ///< told WAIT, though the no-SAS twin passed in that cycle
  double accuracy = 0.0;               ///< correct / labelled (NaN without labels)
  double mismatch_accuracy = 0.0;      ///< the paper's figure: 1 - mismatches / equipped_crossing
  // green-length errors, predicted minus actual, one per completed actuated green (SAS twin)
  std::vector<double> err_a_s, err_b08_s, err_b01_s, err_oracle_s;
  // phase termination counts (SAS twin, then no-SAS twin)
  std::int64_t omit = 0, gap_out = 0, max_out = 0, greens = 0;
  std::int64_t omit_off = 0, gap_out_off = 0, max_out_off = 0, greens_off = 0;
  std::vector<double> pog, pog_off;  ///< percent on green per cycle
  double mean_green_s = 0.0, mean_green_off_s = 0.0;
};

struct TwinMeasures {
  std::vector<SignalMeasures> signals;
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
RunRecord run_once(const sim::Scenario& sc, const TwinConfig& cfg, bool advise, const std::vector<double>& oracle_green_s);

/// Runs both twins and compares them.
TwinMeasures run_twin(const sim::Scenario& sc, const TwinConfig& cfg);

/// Compares two records (SAS twin, no-SAS twin).
TwinMeasures compare(const sim::Scenario& sc, const RunRecord& sas_on, const RunRecord& sas_off,
                     const std::vector<std::string>& signal_names);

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
