// The Montgomery County import: networks/montgomery.toml is what the importer makes of the
// shared SUMO files today, and what it makes of them has the structure docs/montgomery.md
// describes (actuated signals, the paper's detectors, conflict data, routable demand).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"
#include "sim/io/sumo_import.h"
#include "sim/world.h"
#include "study/twin.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SASIM_SHARED_DIR) / "networks" / "montgomery";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The files and options of validation/montgomery/import.sh.
SumoFiles montgomery_files() {
  SumoFiles f;
  f.net = kData / "moco.sumo115.net.xml";
  f.flows = kData / "moco.flows.xml";
  f.turns = kData / "moco.turn.xml";
  f.signals = kData / "actuated_signals_cfg.xml";
  return f;
}

/// As validation/montgomery/import.sh runs the importer (jtrrouter's routes of these flows use
/// departLane="free").
SumoImportOptions montgomery_import_options() {
  SumoImportOptions o;
  o.depart_lane = DepartLane{DepartLaneMode::free};
  return o;
}

SumoImport import_montgomery() {
  SumoImport imp = import_sumo(montgomery_files(), montgomery_import_options());
  imp.scenario.name = "montgomery";
  imp.scenario.run.duration_s = 4500;
  imp.scenario.run.seed = 42;
  return imp;
}

class Montgomery : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kData / "moco.sumo115.net.xml"))
      GTEST_SKIP() << "the shared Montgomery County data is not at " << kData.string()
                   << "; skipping the re-import checks";
  }
};

const SignalSpec& signal(const Scenario& s, const std::string& id) {
  for (const SignalSpec& g : s.signals)
    if (g.id == id) return g;
  throw std::runtime_error("no signal " + id);
}

const LinkSpec& link(const Scenario& s, const std::string& id) {
  for (const LinkSpec& l : s.links)
    if (l.id == id) return l;
  throw std::runtime_error("no link " + id);
}

TEST_F(Montgomery, CommittedScenarioIsWhatTheImporterProducesToday) {
  const SumoImport imp = import_montgomery();
  const std::string header = read(fs::path(SASIM_SOURCE_DIR) / "validation" / "montgomery" / "montgomery.header");
  ASSERT_FALSE(header.empty());
  const std::string text = write_scenario_text(imp.scenario, import_write_options(montgomery_files(), imp, header));
  const std::string committed = read(fs::path(SASIM_SOURCE_DIR) / "networks" / "montgomery.toml");
  // On a difference, report the first line that differs: regenerate with validation/montgomery/import.sh.
  if (text != committed) {
    std::istringstream a(text), b(committed);
    std::string la, lb;
    int line = 1;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    FAIL() << "networks/montgomery.toml differs from the import at line " << line << ":\n  import:    " << la
           << "\n  committed: " << lb << "\nregenerate it with validation/montgomery/import.sh";
  }
  // And it is a valid scenario.
  EXPECT_NO_THROW(load_scenario_text(committed, "montgomery.toml"));
}

TEST_F(Montgomery, InternalLanesBecomeVias) {
  SumoImportOptions o;
  o.junction_lane_changes = true;
  const Scenario s = import_sumo(montgomery_files(), o).scenario;
  const auto via = [&](const std::string& from, const std::string& to) -> const ConnectionSpec& {
    for (const ConnectionSpec& c : s.connections)
      if (c.from_link == from && c.to_link == to) return c;
    throw std::runtime_error("no connection " + from + " > " + to);
  };
  // Every movement of the network has internal lanes, and so a via (the added lane changes copy theirs).
  for (const ConnectionSpec& c : s.connections) {
    ASSERT_TRUE(c.via_length_m && c.via_speed_mps) << c.from_link << " > " << c.to_link;
    EXPECT_GT(*c.via_length_m, 0);
  }
  const ConnectionSpec& left = via("-142865467", "-142865480");  // one internal lane
  EXPECT_DOUBLE_EQ(*left.via_length_m, 9.30);
  EXPECT_DOUBLE_EQ(*left.via_speed_mps, 5.56);
  const ConnectionSpec& split = via("-5988429#2", "-143655135#1");  // waits at an internal junction
  EXPECT_DOUBLE_EQ(*split.via_length_m, 4.69 + 11.33);
  EXPECT_DOUBLE_EQ(*split.via_speed_mps, 9.72);
  // SUMO's cont links are those that wait at an internal junction (Towne Rd's left turn, link 13);
  // a movement on one internal lane is not one.
  EXPECT_TRUE(split.waits_inside);
  EXPECT_TRUE(via("-50846720#0", "-142530979").waits_inside);
  EXPECT_FALSE(left.waits_inside);
  EXPECT_TRUE(validate(s).empty());
  // Kept clear where the junction has foes (some response bit set): 49261925 has a side street;
  // 1559811808, where Montrose Rd narrows from three lanes to one, has no foes.
  EXPECT_TRUE(via("-50846720#4", "-50846720#3").keep_clear);
  EXPECT_FALSE(via("-50846720#1.35", "-50846720#0").keep_clear);
  // Dropped on request, and without vias nothing is kept clear.
  o.junction_vias = false;
  for (const ConnectionSpec& c : import_sumo(montgomery_files(), o).scenario.connections)
    EXPECT_FALSE(c.via_length_m || c.via_speed_mps || c.keep_clear || c.waits_inside);
}

TEST_F(Montgomery, EverySignalIsTimeGapWithActuatedPhaseZeroAndOneCoordinatedLastGreen) {
  const Scenario s = import_montgomery().scenario;
  ASSERT_EQ(s.signals.size(), 10u);
  for (const SignalSpec& g : s.signals) {
    SCOPED_TRACE(g.id);
    EXPECT_EQ(g.kind, ControllerKind::time_gap);
    EXPECT_EQ(g.phases.front().role, PhaseRole::actuated);
    EXPECT_FALSE(g.phases.front().actuators.empty());
    int coordinated = -1, last_non_fixed = -1;
    for (std::size_t p = 0; p < g.phases.size(); ++p) {
      if (g.phases[p].role == PhaseRole::coordinated) {
        EXPECT_EQ(coordinated, -1);
        coordinated = static_cast<int>(p);
      }
      if (g.phases[p].role != PhaseRole::fixed) last_non_fixed = static_cast<int>(p);
    }
    EXPECT_EQ(coordinated, last_non_fixed);
    EXPECT_GT(coordinated, 0);
  }
  // The settings' cycle and offset, not the network's fixed program (which has 150 s and 30 s).
  const SignalSpec& lower_jefferson = signal(s, "cluster_2511020102_2511020103_290051922_298135886");
  EXPECT_EQ(lower_jefferson.cycle_s, 120);
  EXPECT_EQ(lower_jefferson.offset_s, 6);
  EXPECT_EQ(lower_jefferson.phases[0].min_dur_s, 40);
  EXPECT_EQ(lower_jefferson.phases[0].max_dur_s, 55);
  // Upper Jefferson: the settings file says its second last phase coordinates.
  const SignalSpec& upper_jefferson = signal(s, "cluster_2511020106_49297289");
  EXPECT_EQ(upper_jefferson.phases[6].role, PhaseRole::coordinated);
  // East end without settings: max = programmed green, min = 0.7 / 0.5 of it.
  const SignalSpec& east = signal(s, "cluster_648538756_648538758");
  EXPECT_EQ(east.cycle_s, 90);
  EXPECT_EQ(east.phases[0].max_dur_s, 30);
  EXPECT_EQ(east.phases[0].min_dur_s, 21);
  EXPECT_EQ(east.phases[2].max_dur_s, 12);
  EXPECT_EQ(east.phases[2].min_dur_s, 6);
  EXPECT_EQ(east.phases[4].role, PhaseRole::coordinated);
}

TEST_F(Montgomery, PaperDetectorsServeEverySignal) {
  const Scenario s = import_montgomery().scenario;
  std::map<std::string, const DetectorSpec*> det;
  for (const DetectorSpec& d : s.detectors) det[d.id] = &d;
  int short_notes = 0;
  for (const SignalSpec& g : s.signals) {
    for (const std::string& a : g.phases.front().actuators) {
      const DetectorSpec& d = *det.at(a);
      EXPECT_EQ(d.role, DetectorRole::actuator);
      EXPECT_EQ(d.signal, g.id);
      // Every phase-0 actuator is 40-100 m before the line (along the approach and its upstream
      // continuation), or its note says why not.
      const std::string tag = "paper actuator, ";
      ASSERT_EQ(d.note.rfind(tag, 0), 0u) << a;
      const double to_line_m = std::stod(d.note.substr(tag.size()));
      EXPECT_GE(to_line_m, link(s, d.link).length_m - d.pos_m - 0.05) << a;
      if (d.note.find("short of the paper") != std::string::npos) {
        ++short_notes;
        EXPECT_LT(to_line_m, 40.0) << a;
      } else {
        EXPECT_GE(to_line_m, 40.0 - 0.05) << a;
        EXPECT_LE(to_line_m, 100.0 + 0.05) << a;
      }
    }
  }
  EXPECT_GE(short_notes, 2);  // the 36 m entry link at the east end, as the import warns
  // The study finds a counter for the approaches of all ten signals.
  const std::vector<std::string> served = study::served_signals(s);
  EXPECT_EQ(served.size(), 10u);
}

TEST_F(Montgomery, PermissiveLeftYieldsToTheOpposingThrough) {
  const Scenario s = import_montgomery().scenario;
  // Tildenwood: the eastbound left from lane 4 of 116069075#1.338 is 'g' in phase 0.
  const ConnectionSpec* left = nullptr;
  for (const ConnectionSpec& c : s.connections)
    if (c.from_link == "116069075#1.338" && c.from_lane == 4 && c.to_link == "5968215#2") left = &c;
  ASSERT_NE(left, nullptr);
  std::set<std::string> foes;
  for (int j : left->yields_to) foes.insert(movement_name(s.connections[static_cast<std::size_t>(j)]));
  for (int lane = 1; lane <= 3; ++lane)
    EXPECT_TRUE(foes.count("116069186#1.128_" + std::to_string(lane) + ">5982169#0_" + std::to_string(lane - 1)))
        << lane;
  // The through movements themselves are never permissive, so they get no yields_to.
  for (const ConnectionSpec& c : s.connections) {
    if (c.from_link == "116069075#1.338" && c.to_link == "26467810") {
      EXPECT_TRUE(c.yields_to.empty()) << movement_name(c);
    }
  }
}

TEST_F(Montgomery, DemandIsThePublishedFlowsWithTurnDefaultsWhereTheRatiosStop) {
  const Scenario s = import_montgomery().scenario;
  ASSERT_EQ(s.flows.size(), 12u);
  std::int64_t vehicles = 0;
  for (const FlowSpec& f : s.flows) vehicles += f.number.value_or(0);
  EXPECT_EQ(vehicles, 4094);
  // 46 vehicles in 3600 s: SUMO's whole-millisecond headway, 3600000 / 46 rounded down.
  const auto f1 = std::find_if(s.flows.begin(), s.flows.end(), [](const FlowSpec& f) { return f.id == "1"; });
  ASSERT_NE(f1, s.flows.end());
  EXPECT_EQ(f1->period_s, 78.26);
  std::map<std::string, std::map<std::string, double>> turns;
  for (const TurnSpec& t : s.turns)
    for (const auto& [to, fr] : t.to) turns[t.at_link][to] = fr;
  // From the turn file, scaled to sum 1 (it sums to 0.99).
  EXPECT_NEAR(turns["116069075#1.338"]["26467810"], 0.96 / 0.99, 1e-12);
  // No ratios: jtrrouter's 30/50/20 over two followers in SUMO's order gives 0.55 / 0.45.
  EXPECT_NEAR(turns["-5968215#0"]["5971039#1"], 0.55, 1e-12);
  EXPECT_NEAR(turns["-5968215#0"]["-5971039#0"], 0.45, 1e-12);
  // Ratios that sum to 0 fall back to the defaults, as in jtrrouter: one follower takes all.
  EXPECT_NEAR(turns["142530980"]["-50846713#1"], 1.0, 1e-12);
}

TEST_F(Montgomery, PublishedRoutesAreFollowableWithLaneChanges) {
  SumoFiles f;
  f.net = kData / "moco.sumo115.net.xml";
  f.routes = {kData / "moco_jtr.rou.xml"};
  // With lane changing within links (the default) the published routes are followable as they are.
  const SumoImport plain = import_sumo(f);
  EXPECT_EQ(plain.scenario.vehicles.size(), 4094u);
  EXPECT_TRUE(validate(plain.scenario).empty());
  // Without it many routes need a change no connection makes ...
  Scenario off = plain.scenario;
  off.run.lane_changing = false;
  int unfollowable = 0;
  for (const ScenarioIssue& i : validate(off))
    unfollowable += i.message.find("no sequence of connected lanes") != std::string::npos;
  EXPECT_GT(unfollowable, 1000);
  // ... which the import's junction lane changes stand in for.
  SumoImportOptions o;
  o.junction_lane_changes = true;
  Scenario with = import_sumo(f, o).scenario;
  with.run.lane_changing = false;
  for (const ScenarioIssue& i : validate(with))
    EXPECT_EQ(i.message.find("no sequence of connected lanes"), std::string::npos) << i.field << ": " << i.message;
}

TEST_F(Montgomery, RunsAnHourWithoutGridlock) {
  const Scenario s = import_montgomery().scenario;
  RunOptions ro;
  ro.seed = 1;
  Simulation sim(s, ro);
  std::int64_t arrived_before_last_quarter = 0;
  while (!sim.done()) {
    if (sim.next_step() == 3600) arrived_before_last_quarter = sim.counters().arrived;
    sim.step();
  }
  const Simulation::Counters c = sim.counters();
  EXPECT_EQ(c.generated, 4094);
  EXPECT_EQ(c.arrived + c.running + c.waiting_to_enter, c.generated);
  // Vehicles still leave the network in the last quarter of an hour: no gridlock.
  EXPECT_GT(c.arrived - arrived_before_last_quarter, 200);
}

TEST(SumoImport, LanesClosedToCarsAreDroppedAndRenumbered) {
  const fs::path dir =
      fs::temp_directory_path() / ("sasim_import_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  std::ofstream(dir / "n.net.xml") << R"(<net version="1.9">
  <location netOffset="0,0"/>
  <edge id="a" from="A" to="B"><lane id="a_0" index="0" allow="pedestrian" speed="2" length="100"/><lane id="a_1" index="1" speed="13.89" length="100"/></edge>
  <edge id="b" from="B" to="C"><lane id="b_0" index="0" disallow="passenger" speed="13.89" length="50"/><lane id="b_1" index="1" speed="13.89" length="50"/><lane id="b_2" index="2" speed="13.89" length="50"/></edge>
  <junction id="A" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="B" type="priority" x="100" y="0" incLanes="a_0 a_1" intLanes=""/>
  <junction id="C" type="dead_end" x="150" y="0" incLanes="b_0 b_1 b_2" intLanes=""/>
  <connection from="a" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
  <connection from="a" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
  <connection from="a" to="b" fromLane="1" toLane="2" dir="s" state="M"/>
  <roundabout nodes="B" edges="a"/>
</net>
)";
  SumoFiles f;
  f.net = dir / "n.net.xml";
  const SumoImport imp = import_sumo(f);
  fs::remove_all(dir);
  ASSERT_EQ(imp.scenario.links.size(), 2u);
  EXPECT_EQ(imp.scenario.links[0].lanes, 1);  // the sidewalk is gone
  EXPECT_EQ(imp.scenario.links[1].lanes, 2);  // so is the lane closed to cars
  ASSERT_EQ(imp.scenario.connections.size(), 2u);
  EXPECT_EQ(movement_name(imp.scenario.connections[0]), "a_0>b_0");
  EXPECT_EQ(movement_name(imp.scenario.connections[1]), "a_0>b_1");
  auto warned = [&](const std::string& what) {
    return std::any_of(imp.warnings.begin(), imp.warnings.end(),
                       [&](const std::string& w) { return w.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(warned("lanes closed to passenger cars dropped"));
  EXPECT_TRUE(warned("connections from or to dropped lanes dropped"));
  EXPECT_TRUE(warned("<roundabout> x1"));
  EXPECT_TRUE(validate(imp.scenario).empty());
}

}  // namespace
}  // namespace sasim::sim::io
