#pragma once
// Near-optimal speed trajectories of the Speed Advisory System (Burov, Arcak, Kurzhanskiy, Sec. II-C,
// "Speed Advisory System Modification"): one constant-rate segment (full acceleration, engine-off glide
// or constant braking) followed by a cruise, chosen to reach the stop line when the green starts.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sasim::sas {

/// How the planner chooses among shapes that all meet the arrival target. (reading)
enum class ShapeChoice : std::uint8_t {
  paper_order,  ///< accelerate or glide when either meets the target; brake only when neither does
  least_fuel,   ///< whichever feasible shape the HBEFA3 model prices lowest (it favours mild braking)
};

/// Parameters of the advisory, shared by the planner and the Advisor.
struct SasParams {
  /// Engine-off deceleration of the glide shape; the paper rounds 0.146..0.148 up (unit: m/s^2).
  double glide_decel_mps2 = 0.15;
  /// Aim this long after the green start, as a safety margin against prediction error (unit: s).
  double arrival_margin_s = 0.0;
  /// Distance between planned and actual position beyond which the vehicle counts as forced off its plan (unit: m).
  double replan_position_tolerance_m = 5.0;
  /// Slowest cruise the planner will hold; a later target stops the vehicle at the line instead. Below
  /// 0.5 m/s the fuel model prices a moving car like an idling one, so a crawl saves nothing (unit: m/s).
  double min_cruise_speed_mps = 1.0;
  /// Step of the midpoint rule that integrates the fuel rate along a constant-rate segment (unit: s).
  double fuel_quadrature_step_s = 0.1;
  /// Number of braking rates sampled in (glide, decel] before refining the cheapest one.
  int brake_rate_samples = 64;
  /// A green window whose start, and the target it implies, moved less than this is the same window (unit: s).
  double window_change_tolerance_s = 0.5;
  /// Driven speed this far below the speed the vehicle was free to drive means a leader held it back (unit: m/s).
  double constrained_speed_tolerance_mps = 0.01;
  /// Which shape wins when several meet the target.
  ShapeChoice shape_choice = ShapeChoice::paper_order;

  /// Human-readable problems with the parameters; empty when they are usable.
  std::vector<std::string> validate() const;
};

/// What the vehicle knows of itself, independent of the host simulator.
struct VehicleState {
  double time_s = 0.0;                  ///< absolute simulation time of this observation
  double distance_to_stopline_m = 0.0;  ///< distance still to drive to the stop line
  double speed_mps = 0.0;               ///< current speed
  double speed_limit_mps = 13.89;       ///< the highest speed the vehicle may drive (lane limit times speed factor)
  double max_accel_mps2 = 2.5;          ///< a_max, the acceleration of the accelerate shape
  double decel_mps2 = 4.5;              ///< the hardest comfortable braking
};

/// Which of the paper's shapes a trajectory is.
enum class Shape : std::uint8_t {
  free_flow,          ///< accelerate at a_max to the speed limit and cruise: the earliest arrival
  accelerate_cruise,  ///< accelerate at a_max to a cruise speed below the limit, then cruise
  glide_cruise,       ///< glide with the engine off down to a cruise speed, then cruise
  brake_cruise,       ///< brake at a constant rate in (glide, decel] down to a cruise speed, then cruise
  brake_to_stop,      ///< brake at a constant rate to stand exactly at the stop line, then wait
};

/// Name of a shape for logs and tables.
const char* to_string(Shape s);

/// A planned approach: from (t0, v0) at constant rate until t_switch, then constant speed v_cruise.
struct Trajectory {
  Shape shape = Shape::free_flow;  ///< which shape this is
  double t0_s = 0.0;               ///< absolute time the plan starts
  double distance0_m = 0.0;        ///< distance to the stop line at t0
  double v0_mps = 0.0;             ///< speed at t0
  double rate_mps2 = 0.0;          ///< signed acceleration of the first segment (negative when slowing)
  double t_switch_s = 0.0;         ///< absolute time the first segment ends and the cruise (or standstill) begins
  double v_cruise_mps = 0.0;       ///< speed after t_switch; 0 for brake_to_stop
  double target_s = 0.0;           ///< arrival time the plan was asked for (the earliest arrival for free_flow)
  double arrival_s = 0.0;          ///< planned stop-line arrival; +inf when the plan stops at the line
  double fuel_mg = 0.0;            ///< planned fuel to the stop line, idling at the line counted until target_s

  /// Planned distance driven since t0 at absolute time t (0 before t0).
  double distance_travelled_m(double t_s) const;
  /// Planned speed at absolute time t.
  double speed_mps(double t_s) const;
};

/// Absolute time of the earliest possible stop-line arrival (the free-flow arrival), without pricing fuel.
double earliest_arrival_s(const VehicleState& v);

/// Earliest arrival: accelerate at a_max to the speed limit, then cruise.
Trajectory plan_free_flow(const VehicleState& v, const SasParams& p = {});

/// Cheapest shape reaching the stop line no earlier than target_s, as close to it as the vehicle can.
Trajectory plan_arrival_at(const VehicleState& v, double target_s, const SasParams& p = {});

/// Every shape that meets target_s, each with its best parameters; empty when none does (for comparisons).
std::vector<Trajectory> feasible_arrivals_at(const VehicleState& v, double target_s, const SasParams& p = {});

/// The brake_cruise plan with braking rate brake_mps2 meeting target_s, if its cruise speed is allowed.
std::optional<Trajectory> plan_brake_cruise_at(const VehicleState& v, double target_s, double brake_mps2,
                                               const SasParams& p = {});

/// Fuel of a plan from t0 to until_s (unit: mg), standing time priced at the idle rate.
double trajectory_fuel_mg(const Trajectory& t, double until_s, const SasParams& p = {});

/// Speed for the step [t, t+dt] that, under x += v_new*dt, puts the vehicle back on the planned
/// position at t+dt, clamped to [0, speed limit]; the speed limit for free_flow.
double speed_cap_mps(const Trajectory& t, const VehicleState& now, double dt_s);

/// +inf, the "no cap" value.
inline constexpr double kNoCap_mps = std::numeric_limits<double>::infinity();

}  // namespace sasim::sas
