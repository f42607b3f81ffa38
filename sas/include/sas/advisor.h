#pragma once
// The vehicle side of the advisory (paper Sec. III, "Combining predictions and SAS"): a PASS label means
// go as fast as allowed; WAIT, or no label at all, means reach the stop line when the next green
// starts. The plan is kept until something it depends on changes, so the advice does not jerk.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sas/trajectory.h"

namespace sasim::sas {

/// A green interval at the vehicle's signal, in absolute time; end_s may be +inf when unknown.
struct GreenWindow {
  double start_s = 0.0;  ///< green start
  double end_s = 0.0;    ///< green end (the yellow onset)
};

/// The label the infrastructure gives the vehicle.
enum class Advice : std::uint8_t {
  pass,  ///< predicted to make the current green: go as fast as allowed
  wait,  ///< predicted to miss it: arrive when the next green starts
  none,  ///< no label (e.g. crossed the counter outside the green): treated as wait
};

/// Name of an advice label for logs and tables.
const char* to_string(Advice a);

/// First window, in the given order, whose end the vehicle can reach at full performance.
std::optional<GreenWindow> first_reachable_window(const VehicleState& v, std::span<const GreenWindow> greens);

/// Per-vehicle advisory state: holds one plan and replans only when the label or the green window
/// changes, or when a leader forced the vehicle off the plan and has released it.
class Advisor {
 public:
  /// An advisor with no plan yet.
  explicit Advisor(SasParams p = {});

  /// Speed cap for [now, now+dt] over car following (+inf: none); greens in time order, the current one included.
  double step(const VehicleState& now, Advice label, const std::vector<GreenWindow>& upcoming_greens, double dt_s);

  /// The speed the host actually drove in the step just advised, after car following.
  void report_driven_speed(double speed_mps);

  /// Current plan, or nullptr when there is none.
  const Trajectory* plan() const;

  /// How many plans were computed so far, the first one included.
  int replans() const;

  /// True if the last driven speed was held below what the vehicle was free to drive.
  bool constrained() const;

 private:
  void replan_(const VehicleState& now, bool pass, const std::optional<GreenWindow>& window);

  SasParams params_;
  std::optional<Trajectory> plan_;
  bool pass_mode_ = false;
  std::optional<GreenWindow> window_;
  int replans_ = 0;
  double free_speed_mps_ = kNoCap_mps;
  bool constrained_ = false;
};

}  // namespace sasim::sas
