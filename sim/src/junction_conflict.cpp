#include "sim/junction_conflict.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sasim::sim {

bool segments_meet(const Point2& p11, const Point2& p12, const Point2& p21, const Point2& p22, Point2& at) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double denominator = (p22.y - p21.y) * (p12.x - p11.x) - (p22.x - p21.x) * (p12.y - p11.y);
  const double numera = (p22.x - p21.x) * (p11.y - p21.y) - (p22.y - p21.y) * (p11.x - p21.x);
  const double numerb = (p12.x - p11.x) * (p11.y - p21.y) - (p12.y - p11.y) * (p11.x - p21.x);
  if (std::fabs(numera) < eps && std::fabs(numerb) < eps && std::fabs(denominator) < eps) {
    // On one line: the middle of the overlap, along x unless the first segment is vertical.
    const bool along_x = p11.x != p12.x;
    const double a1 = along_x ? std::min(p11.x, p12.x) : std::min(p11.y, p12.y);
    const double a2 = along_x ? std::max(p11.x, p12.x) : std::max(p11.y, p12.y);
    const double a3 = along_x ? std::min(p21.x, p22.x) : std::min(p21.y, p22.y);
    const double a4 = along_x ? std::max(p21.x, p22.x) : std::max(p21.y, p22.y);
    constexpr double kNone = -1e12;
    double a = kNone;
    if (a1 <= a3 && a3 <= a2) a = a4 < a2 ? (a3 + a4) / 2 : (a2 + a3) / 2;
    if (a3 <= a1 && a1 <= a4) a = a2 < a4 ? (a1 + a2) / 2 : (a1 + a4) / 2;
    if (a == kNone) return false;
    if (along_x) {
      const double mu = (a - p11.x) / (p12.x - p11.x);
      at = {a, p11.y + mu * (p12.y - p11.y)};
    } else {
      at = {p11.x, a};
    }
    return true;
  }
  if (std::fabs(denominator) < eps) return false;  // parallel
  double mua = numera / denominator;
  // Segments ending in the same point meet there (SUMO's guard against rounding).
  if (std::fabs(p12.x - p22.x) < eps && std::fabs(p12.y - p22.y) < eps) {
    mua = 1.0;
  } else {
    const double mub = numerb / denominator;
    if (mua < 0.0 || mua > 1.0 || mub < 0.0 || mub > 1.0) return false;
  }
  at = {p11.x + mua * (p12.x - p11.x), p11.y + mua * (p12.y - p11.y)};
  return true;
}

std::vector<double> intersections_at_lengths(const std::vector<Point2>& shape, const std::vector<Point2>& other) {
  std::vector<double> out;
  if (shape.size() < 2) return out;
  for (std::size_t j = 0; j + 1 < other.size(); ++j) {
    double pos = 0.0;
    for (std::size_t i = 0; i + 1 < shape.size(); ++i) {
      Point2 at;
      if (segments_meet(shape[i], shape[i + 1], other[j], other[j + 1], at))
        out.push_back(distance_2d(at, shape[i]) + pos);
      pos += distance_2d(shape[i], shape[i + 1]);
    }
  }
  return out;
}

namespace {
/// MSLane::interpolateGeometryPosToLanePos: lane positions run over the lane's length, not the
/// shape's (myLengthGeometryFactor, the shape's length at least POSITION_EPS).
double lane_pos(const ViaGeometry& v, double geometry_pos) {
  return geometry_pos / (std::max(kPositionEps_m, shape_length_m(v.shape)) / v.length_m);
}
}  // namespace

CrossingLengths crossing_lengths(const ViaGeometry& own, const ViaGeometry& foe) {
  std::vector<double> on_own = intersections_at_lengths(own.shape, foe.shape);
  CrossingLengths r;
  if (on_own.empty()) return r;
  std::sort(on_own.begin(), on_own.end());
  std::vector<double> on_foe = intersections_at_lengths(foe.shape, own.shape);
  if (on_foe.empty()) on_foe.push_back(0.0);
  std::sort(on_foe.begin(), on_foe.end());
  // The last crossing counts; each lane's crossing point lies half the other's width earlier.
  const double own_at = lane_pos(own, std::max(0.0, on_own.back() - foe.width_m / 2));
  const double foe_at = lane_pos(foe, std::max(0.0, on_foe.back() - own.width_m / 2));
  r.crosses = true;
  r.behind_m = own.length_m - own_at;
  r.foe_behind_m = foe.length_m - foe_at;
  return r;
}

}  // namespace sasim::sim
