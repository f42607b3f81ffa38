#include "sim/time_gap_rule.h"

#include <algorithm>
#include <limits>
#include <cmath>

namespace sasim::sim {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::omit:
      return "omit";
    case Termination::gap_out:
      return "gap-out";
    case Termination::max_out:
      return "max-out";
  }
  return "?";
}

double ceil_to_step_s(double x_s) {
  // 1e-9 s is far below any physical resolution but above accumulated rounding of sums of
  // step-aligned times, so 41.000000000001 rounds to 41, not 42.
  return std::ceil(x_s - 1e-9);
}

namespace {

// Whether a crossing may actuate at all: enabled on its approach and not past its maximum.
bool counts_as_actuation(const Actuation& a, const TimeGapParams& p) {
  return a.time_s >= actuation_threshold_s(p, a.actuator_to_stopline_s) &&
         a.time_s <= p.max_dur_s - a.actuator_to_stopline_s;
}

// The instant the green would end if nothing extended it beyond `end_s`.
double realised_end_s(double end_s, const TimeGapParams& p) {
  return std::clamp(ceil_to_step_s(std::clamp(end_s, p.min_dur_s, p.max_dur_s)), p.min_dur_s, p.max_dur_s);
}

// End of green a chain member asks for under the chosen end rule.
double requested_end_s(const Actuation& a, const TimeGapParams& p) {
  return a.time_s + (p.end_rule == GreenEndRule::last_vehicle_clears ? a.actuator_to_stopline_s : p.min_gap_s);
}

}  // namespace

ChainOutcome replay_time_gap_chain(std::span<const Actuation> xs, const TimeGapParams& p) {
  ChainOutcome out;
  const std::size_t n = xs.size();
  // Before the chain: crossings below their threshold pass without actuating; the first crossing
  // inside its own window [T_th, T_th + minGap] starts the chain. With one T_a-i for all
  // approaches, a crossing beyond the window means every later one is beyond it too.
  std::size_t first_actuation = n;
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i) {
    const Actuation& a = xs[i];
    const double th = actuation_threshold_s(p, a.actuator_to_stopline_s);
    if (a.time_s < th) continue;
    if (first_actuation == n) first_actuation = i;
    if (a.time_s <= th + p.min_gap_s && counts_as_actuation(a, p)) {
      start = i;
      break;
    }
  }
  double end_s = p.min_dur_s;
  bool maxed = false;
  if (start < n) {
    out.chain_started = true;
    out.first_in_chain = start;
    std::size_t last = start;
    end_s = std::max(p.min_dur_s, requested_end_s(xs[start], p));
    for (std::size_t j = start + 1; j < n; ++j) {
      const Actuation& a = xs[j];
      // Crossings are in time order, so a broken gap holds for all later ones.
      if (a.time_s - xs[last].time_s > p.min_gap_s) break;
      if (a.time_s < actuation_threshold_s(p, a.actuator_to_stopline_s)) continue;
      if (!counts_as_actuation(a, p)) {
        maxed = true;
        continue;
      }
      last = j;
      // The maximum over the chain, not the last member: with different T_a-i an earlier
      // member from a longer approach can reach the stop line after a later one.
      end_s = std::max(end_s, requested_end_s(a, p));
    }
    out.last_in_chain = last;
    out.pass_count = last + 1;
  } else {
    out.pass_count = first_actuation;
  }
  out.green_unrounded_s = std::min(end_s, p.max_dur_s);
  out.green_s = realised_end_s(out.green_unrounded_s, p);
  // A controller running the rule online ends the green only once no later crossing could still
  // extend it: minGap after the last actuation, or, without any actuation, when the window of the
  // shortest approach closes. With T_a-i >= minGap that is never later than the end above; with
  // shorter approaches it is, and the green lasts until the first step past that instant.
  double decided_s = -std::numeric_limits<double>::infinity();
  if (out.chain_started) {
    decided_s = xs[out.last_in_chain].time_s + p.min_gap_s;
  } else if (std::isfinite(p.min_actuator_to_stopline_s)) {
    // A crossing too late for its own window does not close another approach's.
    decided_s = p.min_dur_s - p.min_actuator_to_stopline_s + p.min_gap_s;
  }
  if (decided_s >= out.green_s - 1e-9) out.green_s = std::min(p.max_dur_s, std::floor(decided_s + 1e-9) + 1.0);
  if (out.chain_started && (maxed || out.green_s >= p.max_dur_s)) {
    out.termination = Termination::max_out;
  } else if (out.chain_started || (first_actuation < n && xs[first_actuation].time_s < out.green_s)) {
    // Without a chain, a crossing after the threshold but before the green ended still actuated.
    out.termination = Termination::gap_out;
  } else {
    out.termination = Termination::omit;
  }
  return out;
}

bool crossing_passes(std::span<const Actuation> xs, std::size_t index, const ChainOutcome& outcome,
                     const TimeGapParams& p) {
  const Actuation& a = xs[index];
  // Chain members pass by definition (under the gap_timer reading they may reach the stop line
  // on yellow); members skipped inside the chain's span did not actuate.
  if (outcome.chain_started && index >= outcome.first_in_chain && index <= outcome.last_in_chain &&
      counts_as_actuation(a, p)) {
    return true;
  }
  return a.time_s + a.actuator_to_stopline_s <= outcome.green_s;
}

}  // namespace sasim::sim
