// Invariants of the lane-change stage, checked after every step over many seeds: on the
// three-lane approach of the lane-change validation (a 1-lane and a 2-lane entry feeding three
// turn lanes, so most vehicles must change) and on the shipped Montgomery network.
//  - no two vehicles overlap on a lane;
//  - every recorded change left the changer at least the secure gap (MSCFModel::getSecureGap,
//    recomputed here from the probe) behind its new leader and ahead of its new follower;
//  - changes are between adjacent lanes of one link, at most one per vehicle and step, and
//    every lane jump within a link seen by the probe is a recorded change;
//  - vehicles are conserved (generated = inserted + waiting, inserted = arrived + running);
//  - with run.lane_changing = false there are no changes, and the run equals one where every
//    vehicle type has lane_changing = false.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <pugixml.hpp>
#include <tuple>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/io/scenario_file.h"
#include "sim/io/sumo_export.h"
#include "sim/lane_change.h"
#include "sim/scenario.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

const std::string kThreeLane = std::string(SASIM_SOURCE_DIR) + "/validation/lane_changing/three-lane-approach.toml";
const std::string kControl =
    std::string(SASIM_SOURCE_DIR) + "/validation/lane_changing/three-lane-approach-control.toml";
const std::string kMontgomery = std::string(SASIM_SOURCE_DIR) + "/networks/montgomery.toml";

/// Counts violations of one kind and keeps the first, so a broken invariant gives one readable failure.
struct Violations {
  std::int64_t count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
};

struct Stats {
  std::int64_t steps = 0;
  std::int64_t pairs_checked = 0;  ///< same-lane leader/follower pairs looked at
  std::int64_t front_checked = 0;  ///< changes with a new leader on the target lane
  std::int64_t back_checked = 0;   ///< changes with a new follower on the target lane
  std::map<std::string, std::int64_t> by_reason;
  std::int64_t arrived = 0;
  std::int64_t overlaps_at_merges = 0;  ///< overlapping pairs where neither vehicle changed lanes in the step
  Violations overlap, overlap_after_change, secure_front, secure_back, adjacency, record_state, unrecorded,
      conservation;
};

std::string where(const Scenario& sc, std::int64_t k, std::uint64_t key) {
  return "step " + std::to_string(k) + ", vehicle " + vehicle_id(sc, key);
}

/// Runs `sc` to its end and checks every invariant after every step.
Stats run_and_check(const Scenario& sc, RunOptions opt) {
  Simulation sim(sc, opt);
  const auto& lanes = sim.lanes();
  Stats st;
  std::unordered_map<std::uint64_t, int> lane_before;  // vehicle -> lane after the previous step
  std::size_t records_seen = 0;
  using Row = Simulation::Probe::Row;
  std::vector<std::vector<const Row*>> on_lane(lanes.size());
  while (!sim.done()) {
    const std::int64_t k = sim.next_step();
    sim.step();
    ++st.steps;
    const Simulation::Probe& probe = sim.probe();

    // Each lane's vehicles, front first, and where each vehicle stands in its lane's list.
    for (auto& list : on_lane) list.clear();
    for (const Row& r : probe.rows) on_lane[static_cast<std::size_t>(r.lane)].push_back(&r);
    // Where each vehicle stands, only needed to look up this step's changers.
    const bool changes_now = records_seen < sim.lane_changes().size();
    std::unordered_map<std::uint64_t, std::pair<int, std::size_t>> at;
    std::vector<std::pair<const Row*, const Row*>> overlapping;  // (leader, follower)
    for (std::size_t l = 0; l < on_lane.size(); ++l) {
      auto& list = on_lane[l];
      std::stable_sort(list.begin(), list.end(), [](const Row* a, const Row* b) { return a->pos_m > b->pos_m; });
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (changes_now) at[list[i]->key] = {static_cast<int>(l), i};
        if (i == 0) continue;
        ++st.pairs_checked;
        const Row& lead = *list[i - 1];
        const Row& fol = *list[i];
        if (lead.pos_m - lead.length_m - fol.pos_m < 0.0) overlapping.push_back({&lead, &fol});
      }
    }

    // The changes of this step.
    const auto& records = sim.lane_changes();
    const std::size_t step_first = records_seen;
    std::set<std::uint64_t> changed_now;
    for (; records_seen < records.size(); ++records_seen) {
      const LaneChangeRecord& c = records[records_seen];
      ++st.by_reason[c.reason];
      const LaneInfo& from = lanes[static_cast<std::size_t>(c.from_lane)];
      const LaneInfo& to = lanes[static_cast<std::size_t>(c.to_lane)];
      if (c.step != k || from.link != c.link || to.link != c.link || std::abs(from.index - to.index) != 1 ||
          !changed_now.insert(c.key).second) {
        std::ostringstream os;
        os << where(sc, c.step, c.key) << ": change " << from.id << " -> " << to.id << " recorded in step " << k
           << (changed_now.count(c.key) ? " (a second change in the step?)" : "");
        st.adjacency.add(os.str());
      }
      const auto me = at.find(c.key);
      if (me == at.end() || me->second.first != c.to_lane ||
          on_lane[static_cast<std::size_t>(c.to_lane)][me->second.second]->pos_m != c.pos_m) {
        st.record_state.add(where(sc, k, c.key) + ": the probe does not show it at the recorded lane and position");
        continue;
      }
      const auto& list = on_lane[static_cast<std::size_t>(c.to_lane)];
      const std::size_t i = me->second.second;
      const Row& ego = *list[i];
      // MSLaneChanger::checkChange: the follower's secure gap behind the leader, from both speeds
      // and the leader's maximum deceleration.
      const auto check = [&](const Row& fol, const Row& lead, const char* side, const Row& other, Violations& out,
                             std::int64_t& checked) {
        const double gap = lead.pos_m - lead.length_m - fol.pos_m - fol.min_gap_m;
        const double secure = secure_gap_m(vehicle_type(sc, fol.key).krauss, fol.speed_mps, lead.speed_mps,
                                           vehicle_type(sc, lead.key).krauss.decel_mps2, 1.0);
        ++checked;
        if (gap < secure - 1e-9) {
          std::ostringstream os;
          os << where(sc, k, c.key) << " changed to " << to.id << " (" << c.reason << "): gap " << gap << " m " << side
             << ' ' << vehicle_id(sc, other.key) << ", secure gap " << secure << " m";
          out.add(os.str());
        }
      };
      // Neighbours that were there at the change: vehicles inserted in this step came later.
      const auto was_there = [&](const Row* r) { return lane_before.count(r->key) != 0; };
      for (std::size_t j = i; j-- > 0;)
        if (was_there(list[j])) {
          check(ego, *list[j], "behind its leader", *list[j], st.secure_front, st.front_checked);
          break;
        }
      // The follower the change was checked against may itself have changed away later in the
      // step (the changer goes front to back): then the one now behind was not checked.
      const auto left_between = [&](const Row& fol) {
        for (std::size_t r = step_first; r < records.size(); ++r)
          if (r > records_seen && records[r].from_lane == c.to_lane && records[r].pos_m < ego.pos_m &&
              records[r].pos_m > fol.pos_m)
            return true;
        return false;
      };
      for (std::size_t j = i + 1; j < list.size(); ++j)
        if (was_there(list[j])) {
          if (!left_between(*list[j]))
            check(*list[j], ego, "ahead of its follower", *list[j], st.secure_back, st.back_checked);
          break;
        }
    }

    for (const auto& [lead, fol] : overlapping) {
      std::ostringstream os;
      os << where(sc, k, fol->key) << " at " << fol->pos_m << " m overlaps " << vehicle_id(sc, lead->key)
         << " (back at " << lead->pos_m - lead->length_m << " m) on " << lanes[static_cast<std::size_t>(fol->lane)].id;
      st.overlap.add(os.str());
      if (changed_now.count(lead->key) || changed_now.count(fol->key))
        st.overlap_after_change.add(os.str());
      else
        ++st.overlaps_at_merges;
    }

    // A vehicle that stayed on its link but is on another lane must have changed by record.
    std::unordered_map<std::uint64_t, int> lane_now;
    lane_now.reserve(probe.rows.size());
    for (const Row& r : probe.rows) {
      lane_now[r.key] = r.lane;
      const auto b = lane_before.find(r.key);
      if (b == lane_before.end() || b->second == r.lane) continue;
      if (lanes[static_cast<std::size_t>(b->second)].internal || lanes[static_cast<std::size_t>(r.lane)].internal)
        continue;  // onto or off a junction's via
      if (lanes[static_cast<std::size_t>(b->second)].link != lanes[static_cast<std::size_t>(r.lane)].link) continue;
      if (!changed_now.count(r.key))
        st.unrecorded.add(where(sc, k, r.key) + ": moved from " + lanes[static_cast<std::size_t>(b->second)].id +
                          " to " + lanes[static_cast<std::size_t>(r.lane)].id + " without a recorded change");
    }
    lane_before.swap(lane_now);

    const Simulation::Counters c = sim.counters();
    if (c.generated != c.inserted + c.waiting_to_enter || c.inserted != c.arrived + c.running ||
        c.running - c.teleporting != static_cast<std::int64_t>(probe.rows.size()) ||
        c.lane_changes != static_cast<std::int64_t>(records.size())) {
      std::ostringstream os;
      os << "step " << k << ": generated " << c.generated << ", inserted " << c.inserted << ", waiting "
         << c.waiting_to_enter << ", arrived " << c.arrived << ", running " << c.running << ", probe rows "
         << probe.rows.size() << ", lane changes " << c.lane_changes << " counted, " << records.size() << " recorded";
      st.conservation.add(os.str());
    }
  }
  st.arrived = sim.counters().arrived;
  return st;
}

/// `merges_may_overlap`: the network has streams from different links merging into one lane,
/// where vehicles that do not change lanes may overlap (a limit of the merge model, not of lane
/// changing; see the Montgomery test).
void expect_invariants(const Stats& st, const std::string& what, bool merges_may_overlap = false) {
  if (!merges_may_overlap) {
    EXPECT_EQ(st.overlap.count, 0) << what << ": " << st.overlap.first;
  }
  EXPECT_EQ(st.overlap_after_change.count, 0) << what << ": " << st.overlap_after_change.first;
  EXPECT_EQ(st.secure_front.count, 0) << what << ": " << st.secure_front.first;
  EXPECT_EQ(st.secure_back.count, 0) << what << ": " << st.secure_back.first;
  EXPECT_EQ(st.adjacency.count, 0) << what << ": " << st.adjacency.first;
  EXPECT_EQ(st.record_state.count, 0) << what << ": " << st.record_state.first;
  EXPECT_EQ(st.unrecorded.count, 0) << what << ": " << st.unrecorded.first;
  EXPECT_EQ(st.conservation.count, 0) << what << ": " << st.conservation.first;
}

std::int64_t total_changes(const Stats& st) {
  std::int64_t n = 0;
  for (const auto& [reason, count] : st.by_reason) n += count;
  return n;
}

RunOptions options(std::uint64_t seed, RngMode rng) {
  RunOptions o;
  o.seed = seed;
  o.rng = rng;
  return o;
}

Scenario shortened(const std::string& file, double duration_s) {
  Scenario sc = io::load_scenario_file(file);
  sc.run.duration_s = duration_s;
  return sc;
}

// Ten seeds of the three-lane approach, keyed and SUMO random numbers.
TEST(LaneChangeInvariants, ThreeLaneApproachTenSeeds) {
  const Scenario sc = shortened(kThreeLane, 900);
  for (RngMode rng : {RngMode::keyed, RngMode::sumo}) {
    std::int64_t changes = 0, front = 0, back = 0, arrived = 0, pairs = 0;
    std::map<std::string, std::int64_t> reasons;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Stats st = run_and_check(sc, options(seed, rng));
      expect_invariants(st, std::string(rng == RngMode::keyed ? "keyed" : "sumo") + " seed " + std::to_string(seed));
      changes += total_changes(st);
      front += st.front_checked;
      back += st.back_checked;
      arrived += st.arrived;
      pairs += st.pairs_checked;
      for (const auto& [r, n] : st.by_reason) reasons[r] += n;
    }
    // The checks were exercised: most of the ~225 vehicles per run need a change, and changes
    // happened both in front of and behind other vehicles, strategic and urgent ones included.
    EXPECT_GT(arrived, 10 * 150);
    EXPECT_GT(pairs, 10 * 900 * 5);  // queues: several followers per lane in most steps
    EXPECT_GT(changes, 10 * 100);
    EXPECT_GT(front, 10 * 20);
    EXPECT_GT(back, 10 * 20);
    EXPECT_GT(reasons["strategic"] + reasons["strategic|urgent"], 10 * 50);
    EXPECT_GT(reasons["strategic|urgent"], 0);
  }
}

// The Montgomery corridor (imported from SUMO), 900 s of ten seeds. Where two signalised streams
// from different links enter one lane in the same step (e.g. 7.0 and 8.5 onto 50846720#0_0 at
// t = 240, seed 1), their vehicles can overlap whether or not lane changing is on: only overlaps
// involving a vehicle that changed lanes in the step count against the stage.
TEST(LaneChangeInvariants, MontgomeryTenSeeds) {
  const Scenario sc = shortened(kMontgomery, 900);
  std::int64_t changes = 0, front = 0, back = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Stats st = run_and_check(sc, options(seed, RngMode::keyed));
    expect_invariants(st, "seed " + std::to_string(seed), true);
    changes += total_changes(st);
    front += st.front_checked;
    back += st.back_checked;
  }
  EXPECT_GT(changes, 10 * 50);
  EXPECT_GT(front, 0);
  EXPECT_GT(back, 0);
}

std::vector<std::string> trip_lines(const Simulation& sim) {
  std::vector<std::string> out;
  for (const TripRecord& t : sim.trips()) {
    std::ostringstream os;
    os.precision(17);
    os << t.id << ' ' << t.depart_s << ' ' << t.arrival_s << ' ' << t.travel_time_s << ' ' << t.time_loss_s << ' '
       << t.fuel_mg;
    out.push_back(os.str());
  }
  return out;
}

// Switched off for the scenario: no changes at all, the other invariants still hold, and the run
// is the one where no vehicle type changes lanes.
TEST(LaneChangeInvariants, SwitchedOffMeansNoChanges) {
  // Vehicles that keep their lanes take sasim's own lane choice at the entries ("free" could put
  // them on a lane that does not follow their turns).
  Scenario off = shortened(kMontgomery, 600);
  off.run.lane_changing = false;
  for (FlowSpec& f : off.flows) f.depart_lane = {};
  ASSERT_TRUE(validate(off).empty()) << to_string(validate(off).front());
  Scenario types_off = shortened(kMontgomery, 600);
  for (VehicleTypeSpec& t : types_off.vehicle_types) t.changes_lanes = false;
  for (FlowSpec& f : types_off.flows) f.depart_lane = {};
  for (std::uint64_t seed : {1, 2, 3}) {
    for (RngMode rng : {RngMode::keyed, RngMode::sumo}) {
      const Stats st = run_and_check(off, options(seed, rng));
      expect_invariants(st, "seed " + std::to_string(seed), true);
      EXPECT_EQ(total_changes(st), 0);
      EXPECT_GT(st.arrived, 0);
      Simulation a(off, options(seed, rng));
      a.run();
      Simulation b(types_off, options(seed, rng));
      b.run();
      EXPECT_TRUE(a.lane_changes().empty());
      EXPECT_TRUE(b.lane_changes().empty());
      EXPECT_EQ(trip_lines(a), trip_lines(b)) << "seed " << seed;
    }
  }
}

// The three-lane approach needs changes: most routes cannot be followed lane by lane, so with
// lane changing off (for the scenario or for every type) validation refuses it.
TEST(LaneChangeInvariants, RoutesNeedingChangesAreRefusedWithoutLaneChanging) {
  Scenario on = io::load_scenario_file(kThreeLane);
  EXPECT_TRUE(validate(on).empty());
  const auto unfollowable = [](const Scenario& s) {
    int n = 0;
    for (const ScenarioIssue& i : validate(s))
      n += i.message.find("no sequence of connected lanes") != std::string::npos;
    return n;
  };
  Scenario off = on;
  off.run.lane_changing = false;
  // E1 reaches only lane 0 of M (the right turn), E2 only lanes 1 and 2 (straight, left): E1's
  // straight and left routes and E2's right route need changes.
  EXPECT_EQ(unfollowable(off), 3);
  Scenario types_off = on;
  for (VehicleTypeSpec& t : types_off.vehicle_types) t.changes_lanes = false;
  EXPECT_EQ(unfollowable(types_off), 3);
  // A type that keeps its lane makes the routes it drives rigid, and only those.
  Scenario mixed = on;
  VehicleTypeSpec rigid = on.vehicle_types.front();
  rigid.id = "rigid";
  rigid.changes_lanes = false;
  mixed.vehicle_types.push_back(rigid);
  FlowSpec f = on.flows.front();
  f.id = "rigid_left";
  f.type = "rigid";
  f.routes = {{"E1_left", 1.0}};
  mixed.flows.push_back(f);
  const std::vector<ScenarioIssue> issues = validate(mixed);
  ASSERT_EQ(unfollowable(mixed), 1);
  EXPECT_NE(
      std::find_if(issues.begin(), issues.end(), [](const ScenarioIssue& i) { return i.field == "routes[2].links"; }),
      issues.end());
}

// SUMO 1.15 itself on the control case of the three-lane approach, seed 9, over its first 58 s
// (until a keepRight on E2 comes 2 s earlier in sasim, validation/lane_changing/README.md): the
// same lane changes at the same steps. At t = 56, E1_straight.1 changes from M_0 onto M_1 first;
// E1_left.0, behind it on M_0, then changes onto M_1 too (strategic|urgent), because SUMO's
// getRealFollower does not take the vehicle that hopped ahead of it for its new follower.
TEST(LaneChangeAgainstSumo, SameChangesAsSumoOnTheControlApproach) {
  if (!io::program_on_path("sumo") || !io::program_on_path("netconvert"))
    GTEST_SKIP() << "sumo or netconvert is not on PATH: comparison with SUMO skipped";
  Scenario sc = io::load_scenario_file(kControl);
  sc.run.duration_s = 58;
  sc.run.seed = 9;
  io::SumoExportOptions eo;
  eo.tripinfo = false;
  eo.tls_outputs = false;
  const io::SumoExport ex = io::export_sumo(sc, eo);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sasim-lc-control-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  io::write_sumo_export(ex, dir, true);
  const std::filesystem::path lc_file = dir / "lanechanges.xml";
  const io::ProgramRun run =
      io::run_program({"sumo", "-c", (dir / ex.sumo_config).string(), "--lanechange-output", lc_file.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;

  using Change = std::tuple<long, std::string, std::string, std::string, std::string>;
  std::vector<Change> theirs, ours;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(lc_file.c_str()));
  for (const auto& c : doc.child("lanechanges").children("change"))
    theirs.emplace_back(std::lround(c.attribute("time").as_double()), c.attribute("id").as_string(),
                        c.attribute("from").as_string(), c.attribute("to").as_string(),
                        c.attribute("reason").as_string());
  std::filesystem::remove_all(dir);

  RunOptions ro = options(9, RngMode::sumo);
  ro.merge = MergeModel::none;
  Simulation sim(sc, ro);
  sim.run();
  for (const LaneChangeRecord& c : sim.lane_changes())
    ours.emplace_back(c.step, vehicle_id(sc, c.key), sim.lanes()[static_cast<std::size_t>(c.from_lane)].id,
                      sim.lanes()[static_cast<std::size_t>(c.to_lane)].id, c.reason);
  EXPECT_GT(theirs.size(), 5u);
  EXPECT_EQ(ours, theirs);
  EXPECT_NE(std::find(theirs.begin(), theirs.end(), Change{56, "E1_left.0", "M_0", "M_1", "strategic|urgent"}),
            theirs.end());
}

}  // namespace
}  // namespace sasim::sim
