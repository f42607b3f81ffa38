#include "sas/trajectory.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/fuel.h"

namespace sasim::sas {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance covered by the first segment: the mean of its end speeds times its length.
double first_segment_distance_m(const Trajectory& t) {
  return 0.5 * (t.v0_mps + (t.shape == Shape::brake_to_stop ? 0.0 : t.v_cruise_mps)) * (t.t_switch_s - t.t0_s);
}

// Stop-line arrival of a constant-rate-then-cruise plan. If the line comes within the first segment,
// D = v0*tau + r*tau^2/2 gives tau = 2D / (v0 + sqrt(v0^2 + 2 r D)), the root that does not cancel
// when r is small; otherwise the cruise covers the rest at v_cruise.
double arrival_of(const Trajectory& t) {
  const double d_m = t.distance0_m;
  if (d_m <= 0.0) return t.t0_s;
  const double d1_m = first_segment_distance_m(t);
  if (d1_m >= d_m) {
    const double v_line_mps = std::sqrt(std::max(0.0, t.v0_mps * t.v0_mps + 2.0 * t.rate_mps2 * d_m));
    const double denom = t.v0_mps + v_line_mps;
    return denom > 0.0 ? t.t0_s + 2.0 * d_m / denom : kInf;
  }
  if (t.v_cruise_mps <= 0.0) return kInf;
  return t.t_switch_s + (d_m - d1_m) / t.v_cruise_mps;
}

// Free flow without its price: full acceleration (or braking, above the limit) to the limit.
Trajectory free_flow_kinematics(const VehicleState& v) {
  Trajectory t;
  t.shape = Shape::free_flow;
  t.t0_s = v.time_s;
  t.distance0_m = std::max(0.0, v.distance_to_stopline_m);
  t.v0_mps = v.speed_mps;
  t.v_cruise_mps = v.speed_limit_mps;
  if (v.speed_mps < v.speed_limit_mps) t.rate_mps2 = v.max_accel_mps2;
  if (v.speed_mps > v.speed_limit_mps) t.rate_mps2 = -v.decel_mps2;
  t.t_switch_s = t.rate_mps2 == 0.0 ? v.time_s : v.time_s + (t.v_cruise_mps - t.v0_mps) / t.rate_mps2;
  t.arrival_s = arrival_of(t);
  t.target_s = t.arrival_s;
  return t;
}

// A plan from the vehicle's state: constant signed rate until the speed reaches v_cruise, then cruise.
Trajectory make_plan(Shape shape, const VehicleState& v, double rate_mps2, double v_cruise_mps, double target_s,
                     const SasParams& p) {
  Trajectory t;
  t.shape = shape;
  t.t0_s = v.time_s;
  t.distance0_m = std::max(0.0, v.distance_to_stopline_m);
  t.v0_mps = v.speed_mps;
  t.rate_mps2 = rate_mps2;
  t.v_cruise_mps = v_cruise_mps;
  const double dv_mps = std::abs(v_cruise_mps - v.speed_mps);
  t.t_switch_s = (rate_mps2 == 0.0 || dv_mps == 0.0) ? v.time_s : v.time_s + dv_mps / std::abs(rate_mps2);
  t.arrival_s = shape == Shape::brake_to_stop ? kInf : arrival_of(t);
  t.target_s = shape == Shape::free_flow ? t.arrival_s : target_s;
  const double until_s = shape == Shape::brake_to_stop ? std::max(t.target_s, t.t_switch_s) : t.arrival_s;
  t.fuel_mg = std::isfinite(until_s) ? trajectory_fuel_mg(t, until_s, p) : kInf;
  return t;
}

// Cruise speed that meets the target with a first segment of rate magnitude r. Write u = |v_c - v0|
// and e = |D - v0*tau| (the distance to gain or shed against holding v0). The first segment lasts u/r
// and covers v0*u/r +- u^2/(2r); the cruise covers v_c*(tau - u/r). Summing to D gives
// u^2 - 2 r tau u + 2 r e = 0, whose smaller root (the one with u/r <= tau) is
// u = 2e / (tau + sqrt(tau^2 - 2e/r)). No root means rate r cannot gain or shed e within tau.
std::optional<double> solve_cruise_speed_mps(double v0_mps, double d_m, double tau_s, double r_mps2, bool faster) {
  if (tau_s <= 0.0 || r_mps2 <= 0.0) return std::nullopt;
  const double e_m = std::abs(d_m - v0_mps * tau_s);
  double disc_s2 = tau_s * tau_s - 2.0 * e_m / r_mps2;
  // The pure-segment boundary (rate exactly 2e/tau^2) lands here within rounding of zero.
  if (disc_s2 < 0.0 && disc_s2 > -1e-9 * tau_s * tau_s) disc_s2 = 0.0;
  if (disc_s2 < 0.0) return std::nullopt;
  const double u_mps = 2.0 * e_m / (tau_s + std::sqrt(disc_s2));
  return faster ? v0_mps + u_mps : v0_mps - u_mps;
}

std::optional<Trajectory> accelerate_cruise_at(const VehicleState& v, double target_s, const SasParams& p) {
  const double tau_s = target_s - v.time_s;
  const double d_m = v.distance_to_stopline_m;
  if (d_m < v.speed_mps * tau_s) return std::nullopt;
  const auto vc = solve_cruise_speed_mps(v.speed_mps, d_m, tau_s, v.max_accel_mps2, true);
  if (!vc || *vc < p.min_cruise_speed_mps || *vc > v.speed_limit_mps * (1.0 + 1e-9)) return std::nullopt;
  return make_plan(Shape::accelerate_cruise, v, v.max_accel_mps2, std::min(*vc, v.speed_limit_mps), target_s, p);
}

std::optional<Trajectory> slow_cruise_at(Shape shape, const VehicleState& v, double target_s, double rate_mps2,
                                         const SasParams& p) {
  const double tau_s = target_s - v.time_s;
  const double d_m = v.distance_to_stopline_m;
  if (d_m >= v.speed_mps * tau_s) return std::nullopt;
  const auto vc = solve_cruise_speed_mps(v.speed_mps, d_m, tau_s, rate_mps2, false);
  if (!vc || *vc < p.min_cruise_speed_mps) return std::nullopt;
  return make_plan(shape, v, -rate_mps2, *vc, target_s, p);
}

// Cheapest braking rate in (glide, decel]. Fuel against rate has a downward jump where the rate first
// exceeds the coasting deceleration at v0 (from there HBEFA3 cuts fuel for the whole braking), so that
// rate is tried explicitly beside a grid dense near the low end, and the best grid cell is refined by
// golden section.
std::optional<Trajectory> cheapest_brake_cruise_at(const VehicleState& v, double target_s, const SasParams& p) {
  const double tau_s = target_s - v.time_s;
  const double d_m = v.distance_to_stopline_m;
  if (tau_s <= 0.0 || d_m >= v.speed_mps * tau_s) return std::nullopt;
  // A constant rate below 2e/tau^2 cannot shed e within tau even without a cruise.
  const double pure_rate_mps2 = 2.0 * (v.speed_mps * tau_s - d_m) / (tau_s * tau_s);
  const double glide_mps2 = p.glide_decel_mps2;
  const double lo_mps2 = std::max(glide_mps2, pure_rate_mps2);
  const double hi_mps2 = v.decel_mps2;
  if (lo_mps2 > hi_mps2) return std::nullopt;

  std::optional<Trajectory> best;
  auto cost = [&](double b_mps2) {
    if (b_mps2 <= glide_mps2) return kInf;
    const auto t = slow_cruise_at(Shape::brake_cruise, v, target_s, b_mps2, p);
    if (!t) return kInf;
    if (!best || t->fuel_mg < best->fuel_mg) best = t;
    return t->fuel_mg;
  };

  const int n = std::max(1, p.brake_rate_samples);
  std::vector<double> rates_mps2(static_cast<std::size_t>(n) + 1);
  std::vector<double> costs_mg(rates_mps2.size());
  std::size_t best_k = 0;
  for (std::size_t k = 0; k < rates_mps2.size(); ++k) {
    const double s = static_cast<double>(k) / n;
    rates_mps2[k] = lo_mps2 + (hi_mps2 - lo_mps2) * s * s;
    costs_mg[k] = cost(rates_mps2[k]);
    if (costs_mg[k] < costs_mg[best_k]) best_k = k;
  }
  const double cutoff_mps2 = -sim::coasting_decel_mps2(v.speed_mps) * (1.0 + 1e-9) + 1e-12;
  if (cutoff_mps2 > lo_mps2 && cutoff_mps2 <= hi_mps2) cost(cutoff_mps2);

  if (std::isfinite(costs_mg[best_k])) {
    double a = rates_mps2[best_k == 0 ? 0 : best_k - 1];
    double b = rates_mps2[std::min(best_k + 1, rates_mps2.size() - 1)];
    const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - inv_phi * (b - a);
    double d = a + inv_phi * (b - a);
    double fc = cost(c);
    double fd = cost(d);
    for (int i = 0; i < 40; ++i) {
      if (fc <= fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - inv_phi * (b - a);
        fc = cost(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + inv_phi * (b - a);
        fd = cost(d);
      }
    }
  }
  return best;
}

}  // namespace

std::vector<std::string> SasParams::validate() const {
  std::vector<std::string> errors;
  if (!(glide_decel_mps2 > 0.0)) errors.emplace_back("glide_decel_mps2 must be positive");
  if (!(arrival_margin_s >= 0.0)) errors.emplace_back("arrival_margin_s must be non-negative");
  if (!(replan_position_tolerance_m > 0.0)) errors.emplace_back("replan_position_tolerance_m must be positive");
  if (!(min_cruise_speed_mps >= 0.0)) errors.emplace_back("min_cruise_speed_mps must be non-negative");
  if (!(fuel_quadrature_step_s > 0.0)) errors.emplace_back("fuel_quadrature_step_s must be positive");
  if (brake_rate_samples < 1) errors.emplace_back("brake_rate_samples must be at least 1");
  if (!(window_change_tolerance_s >= 0.0)) errors.emplace_back("window_change_tolerance_s must be non-negative");
  if (!(constrained_speed_tolerance_mps >= 0.0)) {
    errors.emplace_back("constrained_speed_tolerance_mps must be non-negative");
  }
  return errors;
}

const char* to_string(Shape s) {
  switch (s) {
    case Shape::free_flow:
      return "free_flow";
    case Shape::accelerate_cruise:
      return "accelerate_cruise";
    case Shape::glide_cruise:
      return "glide_cruise";
    case Shape::brake_cruise:
      return "brake_cruise";
    case Shape::brake_to_stop:
      return "brake_to_stop";
  }
  return "?";
}

double Trajectory::distance_travelled_m(double t_s) const {
  const double tau_s = t_s - t0_s;
  if (tau_s <= 0.0) return 0.0;
  const double tau1_s = t_switch_s - t0_s;
  if (tau_s < tau1_s) return v0_mps * tau_s + 0.5 * rate_mps2 * tau_s * tau_s;
  return first_segment_distance_m(*this) + v_cruise_mps * (tau_s - tau1_s);
}

double Trajectory::speed_mps(double t_s) const {
  const double tau_s = t_s - t0_s;
  if (tau_s <= 0.0) return v0_mps;
  if (t_s < t_switch_s) return v0_mps + rate_mps2 * tau_s;
  return v_cruise_mps;
}

double trajectory_fuel_mg(const Trajectory& t, double until_s, const SasParams& p) {
  double fuel_mg = 0.0;
  const sim::Hbefa3Model model;  // fuel_rate_mgps's default body, its constants worked out once
  // First segment: the rate varies with speed (and jumps at the coasting cut-off), so integrate it
  // with the midpoint rule on a grid that ends exactly at the segment end.
  const double len1_s = std::max(0.0, std::min(t.t_switch_s, until_s) - t.t0_s);
  if (len1_s > 0.0) {
    const int n = std::max(1, static_cast<int>(std::ceil(len1_s / p.fuel_quadrature_step_s)));
    const double h_s = len1_s / n;
    const auto midpoint_mps = [&](int k) { return std::max(0.0, t.v0_mps + t.rate_mps2 * (k + 0.5) * h_s); };
    // Most candidate brake plans decelerate harder than coasting all the way: every term is then
    // HBEFA3's zero and the sum stays 0. The two ends decide for all: the computed midpoint speeds
    // are monotone in k and the computed coasting deceleration does not rise with speed (IEEE
    // rounding is monotone), so if both ends are cut off so is every midpoint between them.
    if (!(model.cut_off(midpoint_mps(0), t.rate_mps2) && model.cut_off(midpoint_mps(n - 1), t.rate_mps2)))
      for (int k = 0; k < n; ++k) fuel_mg += model.fuel_mgps(midpoint_mps(k), t.rate_mps2) * h_s;
  }
  // Cruise (or standstill): constant speed, constant rate, integrated exactly.
  const double len2_s = std::max(0.0, until_s - std::max(t.t_switch_s, t.t0_s));
  if (len2_s > 0.0) fuel_mg += model.fuel_mgps(t.v_cruise_mps, 0.0) * len2_s;
  return fuel_mg;
}

double earliest_arrival_s(const VehicleState& v) { return free_flow_kinematics(v).arrival_s; }

Trajectory plan_free_flow(const VehicleState& v, const SasParams& p) {
  Trajectory t = free_flow_kinematics(v);
  t.fuel_mg = std::isfinite(t.arrival_s) ? trajectory_fuel_mg(t, t.arrival_s, p) : kInf;
  return t;
}

std::optional<Trajectory> plan_brake_cruise_at(const VehicleState& v, double target_s, double brake_mps2,
                                               const SasParams& p) {
  return slow_cruise_at(Shape::brake_cruise, v, target_s, brake_mps2, p);
}

std::vector<Trajectory> feasible_arrivals_at(const VehicleState& v, double target_s, const SasParams& p) {
  std::vector<Trajectory> out;
  if (v.distance_to_stopline_m <= 0.0) return out;
  if (target_s < earliest_arrival_s(v)) return out;
  if (auto t = accelerate_cruise_at(v, target_s, p)) out.push_back(*t);
  if (auto t = slow_cruise_at(Shape::glide_cruise, v, target_s, p.glide_decel_mps2, p)) out.push_back(*t);
  if (auto t = cheapest_brake_cruise_at(v, target_s, p)) out.push_back(*t);
  return out;
}

Trajectory plan_arrival_at(const VehicleState& v, double target_s, const SasParams& p) {
  // Within rounding of the earliest arrival the cruise speed is the limit: that is free flow.
  const double earliest_s = earliest_arrival_s(v);
  if (v.distance_to_stopline_m <= 0.0 || target_s <= earliest_s + 1e-9) return plan_free_flow(v, p);

  if (p.shape_choice == ShapeChoice::paper_order) {
    // The paper's order takes the first feasible shape of accelerate, glide, brake: the later
    // ones need not be planned (the brake shape's search for the cheapest rate integrates the
    // fuel of some hundred candidate plans). Same options as feasible_arrivals_at, in its order.
    if (auto t = accelerate_cruise_at(v, target_s, p)) return *t;
    if (auto t = slow_cruise_at(Shape::glide_cruise, v, target_s, p.glide_decel_mps2, p)) return *t;
    if (auto t = cheapest_brake_cruise_at(v, target_s, p)) return *t;
  } else {
    const std::vector<Trajectory> options = feasible_arrivals_at(v, target_s, p);
    if (!options.empty())
      return *std::min_element(options.begin(), options.end(),
                               [](const Trajectory& a, const Trajectory& b) { return a.fuel_mg < b.fuel_mg; });
  }

  // No cruise meets the target: it is later than the slowest allowed cruise can make it. Stopping at
  // the line at the constant rate v0^2 / (2D) is then required, if the vehicle can brake that hard.
  const double d_m = v.distance_to_stopline_m;
  const double v0_mps = v.speed_mps;
  const double stop_rate_mps2 = v0_mps * v0_mps / (2.0 * d_m);
  if (stop_rate_mps2 <= v.decel_mps2 * (1.0 + 1e-12)) {
    return make_plan(Shape::brake_to_stop, v, -stop_rate_mps2, 0.0, target_s, p);
  }
  // Too fast to stop in time: braking as hard as allowed the whole way is the latest it can arrive.
  const double v_line_mps = std::sqrt(std::max(0.0, v0_mps * v0_mps - 2.0 * v.decel_mps2 * d_m));
  return make_plan(Shape::brake_cruise, v, -v.decel_mps2, v_line_mps, target_s, p);
}

double speed_cap_mps(const Trajectory& t, const VehicleState& now, double dt_s) {
  const double limit_mps = now.speed_limit_mps;
  if (t.shape == Shape::free_flow || !(dt_s > 0.0)) return limit_mps;
  // The host moves x += v_new*dt, so the speed that lands on the planned position at t+dt is the
  // gap to it over dt; tracking position rather than planned speed keeps errors from accumulating.
  const double travelled_m = t.distance0_m - now.distance_to_stopline_m;
  const double planned_next_m = t.distance_travelled_m(now.time_s + dt_s);
  double cap_mps = (planned_next_m - travelled_m) / dt_s;
  // A stop plan ends exactly at the line; rounding in the planned distance must not carry it over.
  if (t.shape == Shape::brake_to_stop) cap_mps = std::min(cap_mps, now.distance_to_stopline_m / dt_s);
  return std::clamp(cap_mps, 0.0, limit_mps);
}

}  // namespace sasim::sas
