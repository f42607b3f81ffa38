#include "sas/advisor.h"

#include <algorithm>
#include <cmath>

namespace sasim::sas {
namespace {

bool near(double a_s, double b_s, double tol_s) { return a_s == b_s || std::abs(a_s - b_s) <= tol_s; }

// The arrival a window asks for: the margin after its start, but never past its end.
double target_of(const GreenWindow& w, const SasParams& p) {
  return std::max(w.start_s, std::min(w.start_s + p.arrival_margin_s, w.end_s));
}

}  // namespace

const char* to_string(Advice a) {
  switch (a) {
    case Advice::pass:
      return "pass";
    case Advice::wait:
      return "wait";
    case Advice::none:
      return "none";
  }
  return "?";
}

std::optional<GreenWindow> first_reachable_window(const VehicleState& v, std::span<const GreenWindow> greens) {
  const double earliest_s = earliest_arrival_s(v);
  for (const GreenWindow& w : greens) {
    if (earliest_s <= w.end_s) return w;
  }
  return std::nullopt;
}

Advisor::Advisor(SasParams p) : params_(p) {}

const Trajectory* Advisor::plan() const { return plan_ ? &*plan_ : nullptr; }

int Advisor::replans() const { return replans_; }

bool Advisor::constrained() const { return constrained_; }

void Advisor::report_driven_speed(double speed_mps) {
  constrained_ = speed_mps < free_speed_mps_ - params_.constrained_speed_tolerance_mps;
}

void Advisor::replan_(const VehicleState& now, bool pass, const std::optional<GreenWindow>& window) {
  if (pass || !window) {
    plan_ = plan_free_flow(now, params_);
    window_.reset();
  } else {
    const double target_s = target_of(*window, params_);
    // plan_arrival_at falls back to free flow when the start cannot be made: the vehicle then
    // arrives as soon as it can, still inside this window because the window was reachable.
    plan_ = plan_arrival_at(now, target_s, params_);
    window_ = window;
  }
  pass_mode_ = pass;
  ++replans_;
}

double Advisor::step(const VehicleState& now, Advice label, const std::vector<GreenWindow>& upcoming_greens,
                     double dt_s) {
  const double limit_mps = now.speed_limit_mps;
  const bool constrained_last_step = constrained_;
  constrained_ = false;
  if (now.distance_to_stopline_m <= 0.0) {
    free_speed_mps_ = kNoCap_mps;
    return kNoCap_mps;
  }

  double cap_mps = limit_mps;
  if (label == Advice::pass) {
    if (!plan_ || !pass_mode_) replan_(now, true, std::nullopt);
  } else {
    const double tol_s = params_.window_change_tolerance_s;
    const double earliest_s = earliest_arrival_s(now);
    // Keep the planned window (known by its start: windows are a cycle apart) while it is still
    // offered and still reachable within the tolerance, so that predictions jittering around a
    // boundary do not flip the choice back and forth.
    std::optional<GreenWindow> selected;
    if (window_ && !pass_mode_) {
      for (const GreenWindow& w : upcoming_greens) {
        if (near(w.start_s, window_->start_s, tol_s) && earliest_s <= w.end_s + tol_s) {
          selected = w;
          break;
        }
      }
    }
    if (!selected) selected = first_reachable_window(now, upcoming_greens);
    if (!selected) {
      // Nothing to aim at: no advice until the host offers a window again.
      plan_.reset();
      window_.reset();
      free_speed_mps_ = kNoCap_mps;
      return kNoCap_mps;
    }
    // A new end estimate alone changes nothing the plan depends on, unless it moves the target.
    const bool window_changed = !window_ || !near(selected->start_s, window_->start_s, tol_s) ||
                                !near(target_of(*selected, params_), target_of(*window_, params_), tol_s);

    const bool tracking = plan_ && plan_->shape != Shape::free_flow && now.time_s < plan_->target_s;
    bool off_plan = false;
    if (tracking) {
      const double travelled_m = plan_->distance0_m - now.distance_to_stopline_m;
      off_plan = std::abs(plan_->distance_travelled_m(now.time_s) - travelled_m) > params_.replan_position_tolerance_m;
    }
    // Off the plan while a leader still holds the vehicle back: wait for the release, since a plan
    // made now would be broken again by the same leader.
    if (!plan_ || pass_mode_ || window_changed || (off_plan && !constrained_last_step)) {
      replan_(now, false, selected);
      off_plan = false;
    }

    if (plan_->shape == Shape::free_flow || now.time_s >= plan_->target_s) {
      // Free flow, or the green has started: go as fast as allowed.
      cap_mps = limit_mps;
    } else if (off_plan) {
      // Held back: advise the planned speed rather than a catch-up speed, so the release is no surge.
      cap_mps = std::clamp(plan_->speed_mps(now.time_s + dt_s), 0.0, limit_mps);
    } else {
      cap_mps = speed_cap_mps(*plan_, now, dt_s);
    }
  }
  free_speed_mps_ = std::min({cap_mps, now.speed_mps + now.max_accel_mps2 * dt_s, limit_mps});
  return cap_mps;
}

}  // namespace sasim::sas
