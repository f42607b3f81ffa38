#pragma once
// Algorithm A (Burov, Arcak, Kurzhanskiy, Sec. II-D): from counter crossings during the actuated
// green, estimate each vehicle's actuator time, replay the time-gap rule over the estimates and
// label every vehicle PASS or WAIT; the replayed chain also gives the green-length estimate.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "predictor/kinematics.h"
#include "predictor/label.h"
#include "sim/time_gap_rule.h"

namespace sasim::predictor {

/// One actuated approach of the predicted phase.
struct ApproachSpec {
  int approach = 0;                   ///< key of the approach within the phase, matched by CounterEvent::approach
  double counter_to_actuator_m = 0;   ///< d_k: the stretch on which the travel time is estimated
  double actuator_to_stopline_m = 0;  ///< D_k: gives T_a-i and so the actuation threshold
  double speed_limit_mps = 13.89;     ///< SL_k: the speed vehicles are assumed to reach
  /// Parallel lanes the approach's counted vehicles reach the actuators on (a counter on an
  /// upstream link may feed several); QueueModel::fifo lets them arrive this many times as often.
  int lanes = 1;
};

/// T_a-i = ceil(D_k / SL_k) as a whole number of seconds.
double actuator_to_stopline_s(const ApproachSpec& approach);

/// Which estimates one chain is replayed over. (reading)
enum class SortScope : std::uint8_t {
  phase,     ///< all approaches of the phase in one chain, as the controller sees its actuators
  approach,  ///< each approach alone; the green estimate is the longest of the per-approach greens
};

/// Readings of the paper that a study may vary; the defaults are the paper's.
/// How the travel time to the actuator accounts for the vehicles ahead. (extension beyond the paper)
enum class QueueModel : std::uint8_t {
  none,  ///< the paper: every vehicle accelerates to the limit and cruises, whatever is ahead
  fifo,  ///< vehicles of an approach reach the actuator in counter order, at least a discharge
         ///< headway (divided by the approach's lanes) apart, behind the queue that stood
         ///< between counter and stop line at green start
};

struct AlgorithmAOptions {
  SortScope sort_scope = SortScope::phase;                 ///< how estimates are grouped into chains
  OverspeedTravel overspeed = OverspeedTravel::own_speed;  ///< travel time of a vehicle at or above SL
  /// true: every counter event re-labels every stored vehicle (labels follow the chain); false:
  /// a vehicle is labelled once, when it crosses the counter, and keeps that label.
  bool relabel_stored = true;
  QueueModel queue_model = QueueModel::none;  ///< the paper's free-flow estimate by default
  double discharge_headway_s = 2.0;           ///< fifo: least time between two actuations of an approach
  double startup_lost_s = 2.0;                ///< fifo: delay before the first queued vehicle moves at green
  /// Scale travel times by what the actuator has been observing: the median ratio of measured to
  /// estimated counter-to-actuator times of recent free-flowing vehicles (drivers who dawdle, or
  /// drive below the limit, arrive later than the paper's formula says). (extension beyond the paper)
  bool calibrate_travel = false;
  std::size_t calibration_window = 31;  ///< recent vehicles in the median, per approach
};

/// The actuated phase being predicted.
struct ActuatedPhase {
  sim::TimeGapParams gap;                ///< min/max/minGap/end rule of the actuated green
  double cycle_s = 90.0;                 ///< fixed cycle length: the next green starts this long after the last
  std::vector<ApproachSpec> approaches;  ///< the phase's actuated approaches, distinct keys
};

/// Problems with a phase description, empty when it is usable.
std::vector<std::string> validate(const ActuatedPhase& spec);

/// A vehicle crossing the counter (what the infrastructure records).
struct CounterEvent {
  std::uint64_t vehicle = 0;    ///< vehicle key
  int approach = 0;             ///< key of the approach whose counter was crossed
  double time_s = 0;            ///< absolute simulation time of the crossing (fractional)
  double speed_mps = 0;         ///< speed measured at the counter
  double max_accel_mps2 = 2.5;  ///< a_max assumed for this vehicle (its true value, or 2.75 when unknown)
};

/// One label as issued, kept so accuracy can be judged after the run.
struct LabelRecord {
  std::uint64_t vehicle = 0;    ///< vehicle key
  int approach = 0;             ///< approach key of the vehicle's counter
  double issued_at_s = 0;       ///< absolute time of the counter event that caused the record
  Label label = Label::wait;    ///< the verdict
  double t_est_s = 0;           ///< estimated actuator time, since green start
  double green_estimate_s = 0;  ///< T_green estimate when the record was issued
  std::int64_t cycle = 0;       ///< index of the cycle (green) the label is about
};

/// Algorithm A for one actuated phase of one signal.
class AlgorithmA {
 public:
  /// Throws std::invalid_argument when validate(spec) reports a problem.
  explicit AlgorithmA(ActuatedPhase spec, AlgorithmAOptions options = {});

  /// The actuated green started at `time_s` (cycle boundary): the next cycle index, records cleared.
  void on_green_start(double time_s);
  /// As above, with the host's own cycle index (later starts count on from it).
  void on_green_start(double time_s, std::int64_t cycle);
  /// Green start with the number of vehicles standing between counter and stop line on each
  /// approach (by approach key order of the spec); used by QueueModel::fifo.
  void on_green_start(double time_s, std::int64_t cycle, const std::vector<int>& queued);
  /// The actuated green ended (yellow starts): later counter crossings get no prediction.
  void on_green_end(double time_s);
  /// A counter crossing. During the green it stores T_est, re-labels and records every label or
  /// green estimate that changed; outside the green it is ignored. Throws std::out_of_range for an
  /// unknown approach key.
  void on_counter(const CounterEvent& event);
  /// A vehicle's front reached the actuator of `approach` (used by calibrate_travel).
  void on_actuator(std::uint64_t vehicle, int approach, double time_s);
  /// Current travel-time scale of an approach (1 without calibration).
  double travel_scale(int approach) const;

  /// Current label of a vehicle, if it was labelled in this cycle.
  std::optional<Label> label(std::uint64_t vehicle) const;
  /// Stored actuator-time estimate of a vehicle (since green start), if it crossed in this green.
  std::optional<double> t_est_s(std::uint64_t vehicle) const;
  /// T_green = max(T*_est + T_a-i, minDur), rounded to whole steps by the shared rule.
  double green_estimate_s() const { return green_estimate_s_; }
  /// Termination the replayed chain predicts (phase scope: of the one chain; approach scope: of the
  /// approach giving the longest green).
  sim::Termination predicted_termination() const { return predicted_termination_; }
  /// Absolute start time of the current (or last) actuated green.
  double green_start_s() const { return green_start_s_; }
  /// Start of the next actuated green (absolute time): green start + cycle.
  double next_green_start_s() const { return green_start_s_ + spec_.cycle_s; }
  /// T_res = cycLen - T_count: time from `now_s` to the next green start.
  double residual_to_next_green_s(double now_s) const { return next_green_start_s() - now_s; }
  /// True between on_green_start and on_green_end.
  bool in_green() const { return in_green_; }
  /// Index of the current cycle; -1 before the first green.
  std::int64_t cycle() const { return cycle_; }
  /// Every record issued so far, in issue order.
  const std::vector<LabelRecord>& history() const { return history_; }
  /// The phase this predictor was built for.
  const ActuatedPhase& spec() const { return spec_; }

 private:
  struct Stored {
    std::uint64_t vehicle = 0;
    int approach = 0;
    double t_est_s = 0;
    double t_free_s = 0;   ///< the paper's free-flow estimate
    double counter_s = 0;  ///< counter time since green start (FIFO order)
    double tai_s = 0;
    std::optional<Label> label;
    double green_estimate_s = 0;
    bool queued = false;  ///< a vehicle of the red queue (fifo): actuates, but is not labelled
  };

  const ApproachSpec& approach_spec(int approach) const;
  void relabel(std::uint64_t new_vehicle, double now_s);
  /// QueueModel::fifo: pushes estimates back behind the vehicles ahead on the same approach.
  void apply_queue();

  ActuatedPhase spec_;
  AlgorithmAOptions options_;
  std::vector<Stored> stored_;        // sorted by (t_est_s, vehicle)
  std::vector<double> queue_tail_s_;  // per approach (spec order): actuator time of the last queued vehicle
  struct Pending {
    std::uint64_t vehicle;
    int approach;
    double counter_time_s;
    double travel_s;  ///< unscaled estimate
  };
  std::vector<Pending> pending_;             // counted, not yet at the actuator
  std::vector<std::vector<double>> ratios_;  // per approach (spec order): recent measured / estimated
  std::vector<double> scale_;                // per approach: current median ratio
  std::vector<LabelRecord> history_;
  double green_start_s_ = 0;
  double green_estimate_s_ = 0;
  sim::Termination predicted_termination_ = sim::Termination::omit;
  std::int64_t cycle_ = -1;
  bool in_green_ = false;
};

}  // namespace sasim::predictor
