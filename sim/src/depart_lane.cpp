#include "sim/depart_lane.h"

#include <algorithm>
#include <charconv>
#include <limits>

namespace sasim::sim {

std::optional<DepartLane> parse_depart_lane(std::string_view text) {
  if (text == "first") return DepartLane{DepartLaneMode::first};
  if (text == "free") return DepartLane{DepartLaneMode::free};
  if (text == "best") return DepartLane{DepartLaneMode::best};
  if (text == "random") return DepartLane{DepartLaneMode::random};
  if (text == "allowed") return DepartLane{DepartLaneMode::allowed};
  int index = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || index < 0) return std::nullopt;
  return DepartLane{DepartLaneMode::index, index};
}

std::string depart_lane_text(const DepartLane& d) {
  switch (d.mode) {
    case DepartLaneMode::own:
      return "";
    case DepartLaneMode::index:
      return std::to_string(d.index);
    case DepartLaneMode::first:
      return "first";
    case DepartLaneMode::free:
      return "free";
    case DepartLaneMode::best:
      return "best";
    case DepartLaneMode::random:
      return "random";
    case DepartLaneMode::allowed:
      return "allowed";
  }
  return "";
}

double brutto_occupancy(double brutto_length_sum_m, double lane_length_m, std::optional<double> partial_back_m,
                        bool has_rear, double rear_pos_m, double rear_length_m) {
  double fractions = partial_back_m ? std::min(lane_length_m, lane_length_m - *partial_back_m) : 0.0;
  if (has_rear && rear_pos_m < rear_length_m) fractions -= rear_length_m - rear_pos_m;
  return std::min(1.0, (brutto_length_sum_m + fractions) / lane_length_m);
}

int free_lane(const std::vector<DepartLaneInput>& lanes, const std::vector<int>& candidates, double edge_length_m,
              double depart_pos_m) {
  int res = -1;
  int by_gap = -1;
  double largest_gap = 0.0;
  double least_occupancy = std::numeric_limits<double>::max();
  for (int i : candidates) {
    const DepartLaneInput& l = lanes[static_cast<std::size_t>(i)];
    if (l.brutto_occupancy < least_occupancy) {
      res = i;
      least_occupancy = l.brutto_occupancy;
    }
    // The gap is measured from the lower bound of the departure position to the rearmost
    // vehicle's front (not its back): SUMO's choice, kept as it is.
    const double gap = (l.has_last ? l.last_pos_m : edge_length_m) - depart_pos_m;
    if (gap > largest_gap) {
      largest_gap = gap;
      by_gap = i;
    }
  }
  return by_gap >= 0 ? by_gap : res;
}

std::vector<int> best_candidates(const std::vector<DepartLaneInput>& lanes, double depart_pos_upper_m) {
  double best_length = -1;
  for (const DepartLaneInput& l : lanes) best_length = std::max(best_length, l.best_length_m);
  // Beyond the look-ahead every lane is as good, as long as it reaches that far past the
  // departure position.
  double depart_pos = 0;
  if (best_length > kBestLaneLookahead_m) {
    depart_pos = depart_pos_upper_m;
    best_length = std::min(best_length - depart_pos, kBestLaneLookahead_m);
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (lanes[i].best_length_m - depart_pos >= best_length) out.push_back(static_cast<int>(i));
  return out;
}

int allowed_lane_count(const std::vector<DepartLaneInput>& lanes) {
  return static_cast<int>(
      std::count_if(lanes.begin(), lanes.end(), [](const DepartLaneInput& l) { return l.allowed; }));
}

int depart_lane(const DepartLaneQuery& q, const std::vector<DepartLaneInput>& lanes) {
  const int n = static_cast<int>(lanes.size());
  std::vector<int> candidates;
  auto allowed_where = [&](auto&& keep) {
    for (int i = 0; i < n; ++i)
      if (lanes[static_cast<std::size_t>(i)].allowed && keep(lanes[static_cast<std::size_t>(i)]))
        candidates.push_back(i);
  };
  switch (q.lane.mode) {
    case DepartLaneMode::own:
      return -1;
    case DepartLaneMode::index:
      return q.lane.index < n && lanes[static_cast<std::size_t>(q.lane.index)].allowed ? q.lane.index : -1;
    case DepartLaneMode::first:
      for (int i = 0; i < n; ++i)
        if (lanes[static_cast<std::size_t>(i)].allowed) return i;
      return -1;
    case DepartLaneMode::random: {
      allowed_where([](const DepartLaneInput&) { return true; });
      if (q.random_draw < 0 || q.random_draw >= static_cast<int>(candidates.size())) return -1;
      return candidates[static_cast<std::size_t>(q.random_draw)];
    }
    case DepartLaneMode::free:
      allowed_where([](const DepartLaneInput&) { return true; });
      break;
    case DepartLaneMode::allowed:
      // allowedLanes(next edge): lanes with a link to it; none (a broken route) falls back to all.
      if (q.route_has_next) allowed_where([](const DepartLaneInput& l) { return l.leads_to_next; });
      if (candidates.empty()) allowed_where([](const DepartLaneInput&) { return true; });
      break;
    case DepartLaneMode::best:
      // An explicit candidate list is not filtered by permissions again (getFreeLane's `allowed`).
      candidates = best_candidates(lanes, q.depart_pos_upper_m);
      break;
  }
  return free_lane(lanes, candidates, q.edge_length_m, q.depart_pos_lower_m);
}

}  // namespace sasim::sim
