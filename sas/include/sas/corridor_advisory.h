#pragma once
// The advisory layer between a host (sasim's simulator or SUMO) and the algorithms: it feeds
// counter crossings and signal states to a predictor (Algorithm A, Algorithm B or the oracle),
// turns the predictions into labels and green windows, and runs one Advisor per equipped
// vehicle. It sees only detector events, signal states and vehicle kinematics, so both hosts
// use this same code.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "predictor/algorithm_a.h"
#include "predictor/algorithm_b.h"
#include "predictor/oracle.h"
#include "sas/advisor.h"

namespace sasim::sas {

enum class PredictorKind : std::uint8_t { algorithm_a, algorithm_b, oracle };

/// Which predictor feeds the advisory.
struct PredictorChoice {
  PredictorKind kind = PredictorKind::algorithm_a;
  double eta = 0.8;  ///< Algorithm B's reliability level
  predictor::AlgorithmAOptions a_options;
};

/// How the layer turns green windows into arrival targets.
struct AdvisoryOptions {
  /// Aim at the moment the queue ahead has cleared the stop line rather than at the green start
  /// (an extension beyond the paper, which aims at the green start: behind a queue that makes an
  /// advised vehicle arrive early and stop, or hold back and waste the green). Needs stop-bar
  /// counts (SignalSetup::counts_queue); approaches without them aim at the green start.
  bool queue_aware_targets = true;
  double startup_lost_s = 2.0;       ///< before the first queued vehicle crosses
  double discharge_headway_s = 2.0;  ///< between queued vehicles crossing the stop line
  /// Offer a vehicle every green its approach gets (SignalSetup::serving_phases: a lagging or
  /// leading green of the same road), timed at the shortest the program allows, besides the
  /// actuated one. Off, the paper's model: one green per cycle, so a vehicle that misses the
  /// actuated green is slowed for the next cycle's even while its own light shows green.
  bool approach_greens = true;
};

/// One actuated signal served by the layer.
struct SignalSetup {
  int actuated_phase = 0;                     ///< index of the actuated green in the signal's program
  predictor::ActuatedPhase phase;             ///< approaches keyed 0..n-1, in the order of `counter_to_stopline_m`
  std::vector<double> counter_to_stopline_m;  ///< per approach
  /// Per approach: whether the host reports stop-line crossings (a stop-bar loop), so that the
  /// vehicles standing between counter and stop line can be counted for the queue model.
  std::vector<bool> counts_queue;
  /// Per phase of the signal's program, its shortest and longest duration (a fixed phase: its
  /// duration both), and the phase that takes the rest of the cycle (-1: none); they time
  /// `serving_phases`.
  std::vector<double> phase_min_s, phase_max_s;
  int coordinated_phase = -1;
  /// Per approach: the phases other than the actuated one in which every movement the approach
  /// has in the actuated green is green as well, in program order (empty: none).
  std::vector<std::vector<int>> serving_phases;
  /// Per movement of the signal (its link index, the position in the phase state strings):
  /// whether the actuated green serves it, and the other phases in which it is green, in program
  /// order. A vehicle whose movement the host reports is timed by its own movement's greens
  /// rather than by its approach's `serving_phases` (one lane may carry a through movement of the
  /// actuated green and a turn that is green in every phase). Empty: movements not known.
  std::vector<bool> movement_actuated;
  std::vector<std::vector<int>> movement_phases;
  std::vector<double> prior_green_s;   ///< Algorithm B's prior (past green lengths)
  std::vector<double> oracle_green_s;  ///< by cycle: the greens of the no-SAS twin (oracle only)
};

/// Whether the advisory has anything to tell a vehicle taking `movement` (its link index) at a
/// signal of `setup`: not when the actuated green does not serve the movement (the vehicle is
/// another phase's), nor when the movement is green in every phase (a free right turn). True for
/// an unknown movement (-1) or a setup without movements.
bool advises_movement(const SignalSetup& setup, int movement);

/// What the host reports about a served signal at the start of each step.
struct SignalObservation {
  int phase = 0;
  double phase_start_s = 0.0;
  std::int64_t cycle = 0;
  double cycle_start_s = 0.0;
};

/// An equipped vehicle heading for a served signal, as the host sees it this step.
struct ApproachingVehicle {
  std::uint64_t key = 0;
  int handle = 0;          ///< host's handle for the speed command
  std::size_t signal = 0;  ///< index into the layer's setups
  double distance_to_stopline_m = 0.0;
  double speed_mps = 0.0;
  double speed_limit_mps = 13.89;  ///< the limit the vehicle drives to (lane limit times its speed factor)
  double max_accel_mps2 = 2.5;
  double decel_mps2 = 4.5;
  int movement = -1;  ///< its movement at the signal (SignalSetup::movement_phases), -1 not known
};

struct SpeedCommand {
  int handle = 0;
  double speed_mps = 0.0;
};

/// The label a vehicle held when it crossed the stop line (the one it acted on).
struct FinalLabel {
  std::uint64_t key = 0;
  std::size_t signal = 0;
  std::int64_t cycle = 0;  ///< the green the label is about
  predictor::Label label = predictor::Label::wait;
  double issued_at_s = 0.0;
};

/// One actuated green: the predictors' estimates and what happened.
struct GreenOutcome {
  std::size_t signal = 0;
  std::int64_t cycle = 0;
  double start_s = 0.0;
  double actual_s = 0.0;
  double algorithm_a_s = 0.0;    ///< Algorithm A's estimate in force when the green ended
  double algorithm_b08_s = 0.0;  ///< Algorithm B (eta 0.8): prediction made at the green's start
  double algorithm_b01_s = 0.0;  ///< Algorithm B (eta 0.1)
  double oracle_s = 0.0;         ///< the no-SAS twin's green of the same cycle (NaN if unknown)
};

/// When the running green will end, as a SAE J2735 SPaT message states it (absolute times in s).
struct GreenEndBroadcast {
  double min_end_s = 0.0;     ///< minEndTime
  double max_end_s = 0.0;     ///< maxEndTime
  double likely_end_s = 0.0;  ///< likelyTime
  /// Probability that the end lies in [min_end_s, max_end_s] as the predictor sees it (J2735's
  /// optional confidence); NaN when the predictor states none.
  double confidence = 0.0;
};

/// The running actuated green of one served signal and both predictors' broadcasts for it.
struct GreenEndPredictions {
  double green_start_s = 0.0;
  /// Algorithm A: likelyTime from the replayed chain; minEndTime and maxEndTime the controller's
  /// minimum and maximum green until no vehicle crossing a counter now could reach an actuator
  /// before the chain's end, then all three the replayed end.
  GreenEndBroadcast a;
  /// Algorithm B: the 10, 50 and 90 % quantiles of its green-length distribution given the
  /// green has lasted until now; confidence the probability between the outer two.
  GreenEndBroadcast b;
};

class CorridorAdvisory {
 public:
  CorridorAdvisory(std::vector<SignalSetup> setups, PredictorChoice choice, SasParams params = {},
                   AdvisoryOptions options = {});

  /// The state of served signal `s` at the start of step `now_s` (after it switched).
  void observe_signal(std::size_t s, const SignalObservation& obs, double now_s);
  /// A vehicle's front reached the counter of approach `approach` of signal `s`. Every vehicle
  /// counts (the infrastructure sees all of them); `max_accel_mps2` is what the predictor assumes.
  void on_counter(std::size_t s, int approach, std::uint64_t key, double time_s, double speed_mps,
                  double max_accel_mps2, bool equipped);
  /// A vehicle's front reached the actuator of approach `approach` of signal `s` (every vehicle).
  void on_actuator(std::size_t s, int approach, std::uint64_t key, double time_s);
  /// A vehicle's front reached the stop-bar loop of approach `approach` of signal `s` (every vehicle).
  void on_stop_line(std::size_t s, int approach);
  /// Speed commands for this step. Vehicles that have not crossed a counter of their signal
  /// yet get none.
  std::vector<SpeedCommand> advise(double now_s, std::span<const ApproachingVehicle> vehicles);
  /// The speed a vehicle drove in the last step (detects a leader holding it back).
  void report_driven(std::uint64_t key, double speed_mps);
  /// The vehicle crossed the stop line of signal `s` (or left): its advice ends, its label is kept.
  void crossed(std::uint64_t key, std::size_t s);

  const std::vector<FinalLabel>& final_labels() const { return final_labels_; }
  /// Every equipped vehicle that received advice (crossed a counter of a served signal), in order.
  const std::vector<std::uint64_t>& advised() const { return advised_; }
  const std::vector<GreenOutcome>& greens() const { return greens_; }
  /// Both predictors' broadcasts for the running actuated green of signal `s` at `now_s` (after
  /// observe_signal of this step); none outside that green. Times never lie before `now_s`.
  std::optional<GreenEndPredictions> green_end(std::size_t s, double now_s) const;
  /// Labels issued by Algorithm A (its full history), per served signal.
  const std::vector<predictor::LabelRecord>& algorithm_a_history(std::size_t s) const;
  /// Total number of plans computed by all advisors (jerkiness measure).
  std::int64_t total_replans() const;
  std::size_t signal_count() const { return signals_.size(); }

 private:
  struct Tracked {
    std::size_t signal = 0;
    std::optional<predictor::Label> label;  ///< none: crossed outside the green
    std::int64_t cycle = 0;
    double issued_at_s = 0.0;
    double counter_time_s = 0.0;
    int approach = 0;
    std::int64_t sequence = 0;  ///< position among the approach's counter crossings
    std::unique_ptr<Advisor> advisor;
  };
  struct SignalState {
    SignalSetup setup;
    std::unique_ptr<predictor::AlgorithmA> a;
    std::unique_ptr<predictor::AlgorithmB> b;  ///< one empirical CDF; predictions at any eta
    std::unique_ptr<predictor::OraclePredictor> oracle;
    bool in_green = false;
    double green_start_s = 0.0;
    int phase = -1;  ///< the phase shown, and since when
    double phase_start_s = 0.0;
    std::int64_t cycle = -1;
    double cycle_start_s = 0.0;
    double b_prediction_s = 0.0;              ///< at the chosen eta, for the running green
    std::vector<int> in_segment;              ///< per approach: vehicles between counter and stop line
    std::vector<std::int64_t> entered, left;  ///< per approach: counter and stop-line crossings so far
    double b08_s = 0.0, b01_s = 0.0;
  };

  /// Predicted length of the running green of signal s.
  double predicted_green_s(const SignalState& st) const;
  /// The greens a vehicle may aim at, in time order: the actuated ones (the running one only with
  /// `include_current`) and, with AdvisoryOptions::approach_greens, the other greens `serve` of
  /// this cycle and the next.
  std::vector<GreenWindow> windows(const SignalState& st, const std::vector<int>& serve, bool include_current,
                                   double now_s) const;
  /// The other greens `serve` (phases of the program) alone, merged with actuated greens they run into.
  std::vector<GreenWindow> serving_windows(const SignalState& st, const std::vector<int>& serve, bool include_current,
                                           double now_s) const;
  /// The phases other than the actuated one that let vehicle `v` of approach `approach` cross:
  /// its movement's when known, else its approach's.
  const std::vector<int>& serving(const SignalState& st, int approach, int movement) const;
  /// Time after a green's start until the vehicles now ahead of `t` have crossed the stop line.
  double queue_delay_s(const SignalState& st, const Tracked& t) const;
  predictor::Label label_for(const SignalState& st, std::uint64_t key, double distance_m, double speed_mps,
                             double limit_mps, double max_accel_mps2, double now_s) const;

  std::vector<SignalState> signals_;
  PredictorChoice choice_;
  SasParams params_;
  AdvisoryOptions options_;
  std::map<std::uint64_t, Tracked> tracked_;
  std::vector<FinalLabel> final_labels_;
  std::vector<std::uint64_t> advised_;
  std::vector<GreenOutcome> greens_;
  std::int64_t retired_replans_ = 0;
};

}  // namespace sasim::sas
