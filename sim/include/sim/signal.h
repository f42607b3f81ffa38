#pragma once
// Signal controllers behind one interface. A controller sees only detector states and events
// and the clock; hosts (the native simulator, or SUMO through libsumo) feed it and read its
// state, so the same controller code runs in both.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "sim/time_gap_rule.h"

namespace sasim::sim {

/// Something a loop saw during the last movement step.
struct LoopEvent {
  int detector = 0;           ///< index into the host's detector list
  std::uint64_t vehicle = 0;  ///< vehicle key
  double time_s = 0.0;        ///< interpolated time of the crossing
  double speed_mps = 0.0;     ///< vehicle speed over the step
  bool entered = true;        ///< true: the front reached the loop; false: the back left it
};

/// What a loop shows now.
struct LoopState {
  int vehicles_on = 0;  ///< vehicles currently over the loop
  double last_enter_s = -std::numeric_limits<double>::infinity();
  double last_leave_s = -std::numeric_limits<double>::infinity();
};

/// What the controller gets at the start of each step.
struct DetectorInput {
  std::span<const LoopState> loops;   ///< by detector index
  std::span<const LoopEvent> events;  ///< from the movement step just finished, in time order
};

/// One green interval of one phase.
struct GreenRecord {
  std::int64_t cycle = 0;  ///< cycle index (0 = the first cycle)
  int phase = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  Termination termination = Termination::omit;  ///< meaningful for actuated phases
  bool actuated = false;
  std::vector<double> actuations_s;  ///< actuation times since green start (actuated phases)
};

/// Static description of a phase as the controller runs it.
struct PhaseInfo {
  std::string state;
  double min_dur_s;
  double max_dur_s;
  PhaseRole role;
};

class SignalController {
 public:
  virtual ~SignalController() = default;
  /// Called at the beginning of step `step` (time = step * dt): may switch phase.
  virtual void begin_step(std::int64_t step, const DetectorInput& in) = 0;
  /// Current state string, one character per controlled movement.
  const std::string& state() const { return phases_[phase_].state; }
  /// State of movement `index`.
  char link_state(int index) const { return phases_[phase_].state[static_cast<std::size_t>(index)]; }
  int phase() const { return phase_; }
  /// Time the current phase started.
  double phase_start_s() const { return phase_start_s_; }
  /// Start of the current cycle (the start of phase 0 for cycle-locked controllers).
  double cycle_start_s() const { return cycle_start_s_; }
  std::int64_t cycle_index() const { return cycle_index_; }
  double cycle_s() const { return cycle_s_; }
  double offset_s() const { return offset_s_; }
  const std::vector<PhaseInfo>& phases() const { return phases_; }
  /// Completed green intervals, in order.
  const std::vector<GreenRecord>& greens() const { return greens_; }
  /// Closes the green that is running at the end of the run (not a real termination).
  void finish(double time_s);
  const std::string& id() const { return id_; }

 protected:
  SignalController(const SignalSpec& spec, double cycle_s);
  /// Switches to `next` at `time_s`, closing a running green interval.
  void switch_to(int next, double time_s, Termination how = Termination::omit);
  /// Starts the green record of the current phase if it is a green phase.
  void open_green_record();
  /// Records an actuation in the running green.
  void note_actuation(double since_green_start_s);
  bool is_green_phase(int p) const;

  std::string id_;
  std::vector<PhaseInfo> phases_;
  int phase_ = 0;
  double phase_start_s_ = 0.0;
  double cycle_start_s_ = 0.0;
  std::int64_t cycle_index_ = 0;
  double cycle_s_ = 0.0;
  double offset_s_ = 0.0;
  std::vector<GreenRecord> greens_;
  GreenRecord running_;
  bool green_running_ = false;
};

/// Detector indices a controller needs, resolved by the host from detector ids.
struct ControllerWiring {
  /// per phase: indices of the detectors that actuate it (time_gap) or control it (sumo_actuated)
  std::vector<std::vector<int>> phase_detectors;
  /// per detector index used above: its actuator-to-stop-line travel time T_a-i (time_gap)
  std::vector<double> detector_tai_s;
};

/// Builds the controller for a signal. `wiring` maps phases to detector indices.
std::unique_ptr<SignalController> make_controller(const SignalSpec& spec, const ControllerWiring& wiring, double dt_s);

/// A signal's cycle length: the given cycle, or the sum of phase durations.
double effective_cycle_s(const SignalSpec& spec);

/// True for state characters that let traffic go (G, g, s, o, O).
inline bool is_go(char c) { return c == 'G' || c == 'g' || c == 's' || c == 'o' || c == 'O'; }
/// True for the yellow state.
inline bool is_yellow(char c) { return c == 'y'; }
/// True for the red states (u: red-yellow, still red for the driver).
inline bool is_red(char c) { return c == 'r' || c == 'u'; }

}  // namespace sasim::sim
