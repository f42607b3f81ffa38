#include "sim/time_gap_rule.h"

#include <algorithm>
#include <cmath>

namespace sasim::sim {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::omit: return "omit";
    case Termination::gap_out: return "gap-out";
    case Termination::max_out: return "max-out";
  }
  return "?";
}

double ceil_to_step_s(double x_s) {
  // 1e-9 s is far below any physical resolution but above accumulated rounding of sums of
  // step-aligned times, so 41.000000000001 rounds to 41, not 42.
  return std::ceil(x_s - 1e-9);
}

ChainOutcome replay_time_gap_chain(std::span<const Actuation> xs, const TimeGapParams& p) {
  ChainOutcome out;
  std::size_t i = 0;
  // Before the chain: crossings below their threshold pass; the first one inside
  // [T_th, T_th + minGap] starts the chain; one beyond that window means no chain can start.
  for (; i < xs.size(); ++i) {
    const double th = actuation_threshold_s(p, xs[i].actuator_to_stopline_s);
    if (xs[i].time_s < th) continue;
    if (xs[i].time_s <= th + p.min_gap_s && xs[i].time_s <= p.max_dur_s - xs[i].actuator_to_stopline_s) {
      out.chain_started = true;
    }
    break;
  }
  out.pass_count = i;
  double end_s = p.min_dur_s;
  bool maxed = false;
  if (out.chain_started) {
    std::size_t last = i;
    for (std::size_t j = i + 1; j < xs.size(); ++j) {
      const bool within_gap = xs[j].time_s - xs[last].time_s <= p.min_gap_s;
      const bool within_max = xs[j].time_s <= p.max_dur_s - xs[j].actuator_to_stopline_s;
      if (!within_gap) break;
      if (!within_max) {
        maxed = true;
        break;
      }
      last = j;
    }
    out.last_in_chain = last;
    out.pass_count = last + 1;
    const Actuation& a = xs[last];
    const double tail_s = p.end_rule == GreenEndRule::last_vehicle_clears ? a.actuator_to_stopline_s : p.min_gap_s;
    end_s = std::max(p.min_dur_s, a.time_s + tail_s);
  }
  out.green_unrounded_s = std::min(end_s, p.max_dur_s);
  out.green_s = std::clamp(ceil_to_step_s(out.green_unrounded_s), p.min_dur_s, p.max_dur_s);
  if (out.chain_started && (maxed || out.green_s >= p.max_dur_s)) {
    out.termination = Termination::max_out;
  } else if (out.chain_started || (i < xs.size() && xs[i].time_s < out.green_s)) {
    // Without a chain, a crossing after the threshold but before the green ended still actuated.
    out.termination = Termination::gap_out;
  } else {
    out.termination = Termination::omit;
  }
  return out;
}

}  // namespace sasim::sim
