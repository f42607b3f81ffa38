#pragma once
// Signal controller logs in the Indiana Traffic Signal Hi-Resolution Data Logger Enumerations,
// the high-resolution event format ATSPM reads: one row per event with the signal, a timestamp
// of 0.1 s resolution, the event code and its parameter (a phase or a detector channel).
//
// Phases are numbered by their place in the signal's program (program phase i is ATSPM phase
// i + 1); detector channels by the order of the signal's detectors in the scenario (channel 1
// first). The log is built from what the controller showed step by step (PhaseLog) and, after
// the run, its green records and the detector events.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario.h"
#include "sim/signal.h"

namespace sasim::sim {
class Simulation;
}

namespace sasim::sim::io {

/// The event codes written (Indiana enumerations).
enum AtspmCode : int {
  kBeginGreen = 1,
  kGapOut = 4,
  kMaxOut = 5,
  kForceOff = 6,  ///< a fixed green of a cycle-based program ended on schedule
  kGreenTermination = 7,
  kBeginYellow = 8,
  kEndYellow = 9,
  kBeginRedClearance = 10,
  kEndRedClearance = 11,
  kPhaseCall = 43,  ///< an actuation the controller counted (it extends an actuated green)
  kDetectorOff = 81,
  kDetectorOn = 82,
  kCoordPatternChange = 131,
  kCycleLengthChange = 132,   ///< parameter: cycle length in s
  kOffsetLengthChange = 133,  ///< parameter: offset in s
};

struct AtspmEvent {
  std::string signal;
  std::int64_t time_ds = 0;  ///< tenths of a second since the run's start
  int code = 0;
  int param = 0;
  bool operator==(const AtspmEvent&) const = default;
};

/// Phase changes of every signal of a run, as seen at the start of each step.
class PhaseLog {
 public:
  /// Call once per step, after the signals switched (a StepHook's before_plan).
  void observe(const Simulation& sim);
  /// Per signal: (phase start, phase index) of every phase shown, in order.
  const std::vector<std::vector<std::pair<double, int>>>& changes() const { return changes_; }

 private:
  std::vector<std::vector<std::pair<double, int>>> changes_;
};

/// Every signal's controller log of a finished run, in time order (ties in the order a
/// controller emits them: termination, green end, yellow, then the next phase).
std::vector<AtspmEvent> atspm_events(const Scenario& sc, const Simulation& sim, const PhaseLog& log);

/// Tenths of a second for a time in s (nearest).
std::int64_t atspm_time_ds(double time_s);

/// CSV as ATSPM imports it: `SignalID,Timestamp,EventCode,EventParam`, timestamps
/// `YYYY-MM-DD hh:mm:ss.f` counted from midnight of 2000-01-01 at the run's time 0.
void write_atspm_csv(std::ostream& os, const std::vector<AtspmEvent>& events);
/// Reads that CSV back; throws ScenarioError (`file:line: field: message`) on a bad row.
std::vector<AtspmEvent> read_atspm_csv(std::istream& is, const std::string& file);

/// What a log says about one run: the terminated greens (as greens.csv lists them, actuation
/// times to 0.1 s) and the detector events (as detector_events.csv lists them, times to 0.1 s).
struct AtspmRebuilt {
  struct Green {
    std::string signal;
    GreenRecord record;
  };
  struct Detection {
    std::string detector;
    std::int64_t time_ds = 0;
    bool entered = false;
  };
  std::vector<Green> greens;          ///< by signal in scenario order, then in time order
  std::vector<Detection> detections;  ///< in log order
};
AtspmRebuilt rebuild_from_atspm(const Scenario& sc, const Simulation& sim, const std::vector<AtspmEvent>& events);

}  // namespace sasim::sim::io
