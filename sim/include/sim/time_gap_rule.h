#pragma once
// The paper's time-gap actuation rule (Burov, Arcak, Kurzhanskiy, Sec. II-B), as a pure function.
// The actuated controller applies it online to real actuator crossings; Algorithm A replays it on
// estimated crossings. Sharing one implementation is what lets the two agree exactly when the
// estimates are exact.
#include <cstdint>
#include <limits>
#include <span>

namespace sasim::sim {

/// How a green phase ended.
enum class Termination : std::uint8_t {
  omit,     ///< no vehicle reached an actuator while actuation was enabled
  gap_out,  ///< actuated, then the chain of actuations broke before the maximum
  max_out,  ///< the chain reached the maximum duration
};

const char* to_string(Termination t);

/// Which instant ends the green once the chain of actuations is known. (reading)
enum class GreenEndRule : std::uint8_t {
  last_vehicle_clears,  ///< max(minDur, t + T_a-i over the chain): every actuating vehicle reaches the stop line
  gap_timer,            ///< max(minDur, t_last + minGap): the green ends when the gap timer expires
};

/// Parameters of one actuated phase under the time-gap rule.
struct TimeGapParams {
  double min_dur_s = 39.0;  ///< minimum green
  double max_dur_s = 48.0;  ///< maximum green
  double min_gap_s = 3.0;   ///< largest allowed gap between consecutive actuations
  GreenEndRule end_rule = GreenEndRule::last_vehicle_clears;
  /// The shortest T_a-i among the phase's approaches: when it is below minGap the first-actuation
  /// window stays open past minDur, and the green cannot end before it closes. Infinity: unknown.
  double min_actuator_to_stopline_s = std::numeric_limits<double>::infinity();
};

/// One crossing of an actuator: time since green start, and that approach's actuator-to-stop-line
/// travel time T_a-i = ceil(D / SL).
struct Actuation {
  double time_s = 0.0;
  double actuator_to_stopline_s = 0.0;
};

/// Result of replaying the rule over a set of crossings.
struct ChainOutcome {
  /// Number of leading crossings (in time order) up to the end of the chain, or up to the first
  /// actuation when no chain started. When all approaches share one T_a-i (and minGap >= 1 s),
  /// exactly the crossings at index < pass_count pass; in general ask crossing_passes.
  std::size_t pass_count = 0;
  /// True if a chain started (a first actuation fell in [T_th, T_th + minGap]).
  bool chain_started = false;
  /// Index of the crossing that started the chain (valid when chain_started).
  std::size_t first_in_chain = 0;
  /// Index of the last crossing in the chain (valid when chain_started).
  std::size_t last_in_chain = 0;
  /// Green length before rounding to whole steps.
  double green_unrounded_s = 0.0;
  /// Green length the controller realises: rounded up to a whole second, within [min, max].
  double green_s = 0.0;
  Termination termination = Termination::omit;
};

/// Threshold after which actuation is enabled for an approach: T_th = minDur - T_a-i.
inline double actuation_threshold_s(const TimeGapParams& p, double actuator_to_stopline_s) {
  return p.min_dur_s - actuator_to_stopline_s;
}

/// Replays the rule over crossings sorted by time (ties in any fixed order). Any crossing at or
/// after its threshold counts as an actuation for the termination reason, even if the chain had
/// already broken. Approaches may differ in T_a-i: each crossing is judged against its own
/// threshold and maximum, and a crossing that cannot count (too late to start the chain, not yet
/// enabled, or past its maximum) is skipped rather than ending the chain.
ChainOutcome replay_time_gap_chain(std::span<const Actuation> sorted_crossings, const TimeGapParams& p);

/// Whether crossing `index` of the replayed sequence gets through in this green: it actuated as
/// part of the chain, or it reaches the stop line (time + T_a-i) no later than the green ends.
bool crossing_passes(std::span<const Actuation> sorted_crossings, std::size_t index, const ChainOutcome& outcome,
                     const TimeGapParams& p);

/// Whole-second rounding used for green ends: the smallest integer >= x, robust to x being a
/// hair above an integer because of floating-point noise.
double ceil_to_step_s(double x_s);

}  // namespace sasim::sim
