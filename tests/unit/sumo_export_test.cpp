// The SUMO exporter: deterministic names and contents, what each scenario element becomes,
// scenarios SUMO cannot express, nothing half-written on failure, and (when netconvert is on
// PATH) a network that reads back into the same corridor model.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <string>
#include <unistd.h>

#include "sim/io/scenario_file.h"
#include "sim/io/sumo_export.h"
#include "sim/io/sumo_import.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

const fs::path kSibling = fs::path(SASIM_SOURCE_DIR) / "validation/scenarios/simple-intersection-sumo-actuated.toml";
const fs::path kTimeGap = fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml";

const std::string& file(const SumoExport& e, const std::string& name) {
  for (const SumoExportFile& f : e.files)
    if (f.name == name) return f.content;
  static const std::string none;
  ADD_FAILURE() << "no exported file " << name;
  return none;
}

pugi::xml_document parse(const std::string& text) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(text.c_str())) << text.substr(0, 200);
  return doc;
}

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("sasim-export-test-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(SumoExport, NamesAndContentsAreDeterministic) {
  const Scenario s = load_scenario_file(kSibling);
  const SumoExport a = export_sumo(s), b = export_sumo(s);
  ASSERT_EQ(a.files.size(), b.files.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    EXPECT_EQ(a.files[i].name, b.files[i].name);
    EXPECT_EQ(a.files[i].content, b.files[i].content) << a.files[i].name;
  }
  const std::string base = "simple-intersection-sumo-actuated";
  EXPECT_EQ(a.base, base);
  EXPECT_EQ(a.net_file, base + ".net.xml");
  EXPECT_EQ(a.netconvert_args, (std::vector<std::string>{"netconvert", "-c", base + ".netccfg"}));
  EXPECT_EQ(a.sumo_args, (std::vector<std::string>{"sumo", "-c", base + ".sumocfg"}));
  SumoExportOptions o;
  o.base = "x";
  EXPECT_EQ(export_sumo(s, o).files.front().name, "x.nod.xml");
}

TEST(SumoExport, ActuatedProgramDetectorsTypesAndRouteDistributions) {
  const Scenario s = load_scenario_file(kSibling);
  const SumoExport e = export_sumo(s);
  const std::string b = e.base;
  EXPECT_TRUE(e.warnings.empty()) << e.warnings.front();

  const pugi::xml_document tll = parse(file(e, b + ".tll.xml"));
  const pugi::xml_node tl = tll.child("tlLogics").child("tlLogic");
  EXPECT_STREQ(tl.attribute("type").as_string(), "actuated");
  std::map<std::string, std::string> params;
  for (const pugi::xml_node p : tl.children("param"))
    params[p.attribute("key").as_string()] = p.attribute("value").as_string();
  EXPECT_EQ(params["max-gap"], "3");
  EXPECT_EQ(params["detector-gap"], "2");
  EXPECT_EQ(params["passing-time"], "1.9");
  EXPECT_EQ(params["coordinated"], "true");
  EXPECT_EQ(params["cycleTime"], "90");
  std::vector<pugi::xml_node> phases(tl.children("phase").begin(), tl.children("phase").end());
  ASSERT_EQ(phases.size(), 4u);
  EXPECT_STREQ(phases[0].attribute("state").as_string(), "rrrGGGrrrGGG");
  EXPECT_EQ(phases[0].attribute("minDur").as_double(), 39.0);
  EXPECT_EQ(phases[0].attribute("maxDur").as_double(), 48.0);
  EXPECT_FALSE(phases[1].attribute("minDur"));
  EXPECT_EQ(phases[2].attribute("earliestEnd").as_double(), 84.0);
  EXPECT_EQ(phases[2].attribute("latestEnd").as_double(), 84.0);
  int indexed = 0;
  for (const pugi::xml_node c : tll.child("tlLogics").children("connection")) {
    ++indexed;
    if (std::string(c.attribute("from").as_string()) == "WC" && std::string(c.attribute("to").as_string()) == "CE") {
      EXPECT_EQ(c.attribute("linkIndex").as_int(), 4);
    }
  }
  EXPECT_EQ(indexed, 12);

  const pugi::xml_document add = parse(file(e, b + ".add.xml"));
  bool found = false;
  for (const pugi::xml_node d : add.child("additional").children("inductionLoop"))
    if (std::string(d.attribute("id").as_string()) == "adv_W") {
      found = true;
      EXPECT_STREQ(d.attribute("lane").as_string(), "WC_0");
      EXPECT_EQ(d.attribute("pos").as_double(), 520.0);
    }
  EXPECT_TRUE(found);

  const pugi::xml_document rou = parse(file(e, b + ".rou.xml"));
  const pugi::xml_node routes = rou.child("routes");
  const pugi::xml_node vt = routes.child("vType");
  EXPECT_EQ(vt.attribute("accel").as_double(), 2.5);
  EXPECT_STREQ(vt.attribute("speedFactor").as_string(), "normc(1,0.1,0.2,2)");
  EXPECT_STREQ(vt.attribute("carFollowModel").as_string(), "Krauss");
  // Flows stay in scenario order (SUMO draws their arrivals in file order), each with its
  // turning fractions as a route distribution.
  std::vector<std::string> flow_ids;
  for (const pugi::xml_node f : routes.children("flow")) {
    flow_ids.push_back(f.attribute("id").as_string());
    EXPECT_EQ(f.attribute("probability").as_double(), 0.1);
    EXPECT_EQ(f.attribute("end").as_double(), 3600.0);
    EXPECT_EQ(std::string(f.attribute("route").as_string()), flow_ids.back() + "_routes");
  }
  EXPECT_EQ(flow_ids, (std::vector<std::string>{"N", "E", "S", "W"}));
  int distributions = 0;
  for (const pugi::xml_node d : routes.children("routeDistribution")) {
    ++distributions;
    double total = 0.0;
    for (const pugi::xml_node r : d.children("route")) total += r.attribute("probability").as_double();
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  EXPECT_EQ(distributions, 4);

  const pugi::xml_document edg = parse(file(e, b + ".edg.xml"));
  for (const pugi::xml_node ed : edg.child("edges").children("edge"))
    EXPECT_EQ(ed.attribute("length").as_double(), 600.0);
  const pugi::xml_document nod = parse(file(e, b + ".nod.xml"));
  EXPECT_STREQ(nod.child("nodes").find_child_by_attribute("node", "id", "C").attribute("type").as_string(),
               "traffic_light");
}

TEST(SumoExport, FlowPerRouteSplitsTheRate) {
  const Scenario s = load_scenario_file(kSibling);
  SumoExportOptions o;
  o.route_choice = SumoRouteChoice::flow_per_route;
  const SumoExport e = export_sumo(s, o);
  const pugi::xml_document rou = parse(file(e, e.base + ".rou.xml"));
  double total = 0.0;
  int n = 0;
  for (const pugi::xml_node f : rou.child("routes").children("flow")) {
    ++n;
    total += f.attribute("probability").as_double();
  }
  EXPECT_EQ(n, 12);
  EXPECT_NEAR(total, 0.4, 1e-12);
  EXPECT_FALSE(rou.child("routes").child("routeDistribution"));
}

TEST(SumoExport, TimeGapSignalBecomesAStaticProgramWithANote) {
  const SumoExport e = export_sumo(load_scenario_file(kTimeGap));
  ASSERT_FALSE(e.warnings.empty());
  EXPECT_NE(e.warnings.front().find("time_gap"), std::string::npos);
  const pugi::xml_document tll = parse(file(e, e.base + ".tll.xml"));
  const pugi::xml_node tl = tll.child("tlLogics").child("tlLogic");
  EXPECT_STREQ(tl.attribute("type").as_string(), "static");
  double cycle = 0.0;
  for (const pugi::xml_node p : tl.children("phase")) cycle += p.attribute("duration").as_double();
  EXPECT_EQ(cycle, 90.0);  // 39 + 6 + 39 + 6: the coordinated N-S phase fills the cycle
}

const char* kCorridor = R"(
[run]
duration_s = 600
[[nodes]]
id = "A"
[[nodes]]
id = "B"
x_m = 300
[[nodes]]
id = "C"
x_m = 500
[[links]]
id = "ab"
from = "A"
to = "B"
length_m = 300.125
speed_mps = 13.888889
[[links]]
id = "bc"
from = "B"
to = "C"
length_m = 200
speed_mps = 13.89
[[connections]]
from = "ab"
to = "bc"
signal = "B"
link_index = 0
[[signals]]
id = "B"
offset_s = 5
phases = [ { state = "G", duration_s = 30 }, { state = "y", duration_s = 3 }, { state = "r", duration_s = 27 } ]
[[vehicle_types]]
id = "car"
[[routes]]
id = "r"
links = ["ab", "bc"]
[[flows]]
id = "p"
type = "car"
from = "ab"
period_s = 7
number = 20
end_s = 100
routes = "r"
)";

TEST(SumoExport, PeriodFlowGetsTheNumberOfDeparturesBeforeItsEnd) {
  const Scenario s = load_scenario_text(kCorridor, "corridor.toml");
  const SumoExport e = export_sumo(s);
  const pugi::xml_document rou = parse(file(e, e.base + ".rou.xml"));
  const pugi::xml_node f = rou.child("routes").child("flow");
  // Departures 0, 7, ..., 98 are before the end: 15 of the 20 allowed, so the end decides.
  EXPECT_FALSE(f.attribute("number"));
  EXPECT_EQ(f.attribute("end").as_double(), 100.0);
  EXPECT_EQ(f.attribute("period").as_double(), 7.0);
  Scenario t = s;
  t.flows[0].number = 10;
  const pugi::xml_document rou2 = parse(file(export_sumo(t), e.base + ".rou.xml"));
  EXPECT_EQ(rou2.child("routes").child("flow").attribute("number").as_int(), 10);
  EXPECT_FALSE(rou2.child("routes").child("flow").attribute("end"));
  // Lengths and speeds need more than netconvert's default 2 decimals to survive.
  EXPECT_NE(file(e, e.base + ".netccfg").find("<precision value=\"6\"/>"), std::string::npos);
}

TEST(SumoExport, ScenariosSumoCannotExpressAreRejected) {
  Scenario s = load_scenario_text(kCorridor, "corridor.toml");
  Scenario same_place = s;
  same_place.nodes[1].x_m = 0.0;
  EXPECT_THROW(export_sumo(same_place), std::invalid_argument);
  Scenario unsignalled = s;
  ConnectionSpec extra = unsignalled.connections[0];
  extra.signal.clear();
  extra.signal_index = -1;
  extra.to_link = "ab";  // not a real movement: only the node matters to the exporter
  unsignalled.connections.push_back(extra);
  EXPECT_THROW(export_sumo(unsignalled), std::invalid_argument);
  Scenario two = s;
  two.signals.push_back(two.signals[0]);
  two.signals[1].id = "B2";
  ConnectionSpec second = two.connections[0];
  second.signal = "B2";
  two.connections.push_back(second);
  EXPECT_THROW(export_sumo(two), std::invalid_argument);
}

TEST(SumoExport, NothingIsWrittenWhenTheFolderCannotBeCreated) {
  const fs::path blocker = fresh_dir("blocker");
  { std::ofstream(blocker) << "a file, not a folder"; }
  const SumoExport e = export_sumo(load_scenario_text(kCorridor, "corridor.toml"));
  EXPECT_THROW(write_sumo_export(e, blocker / "out", false), std::runtime_error);
  EXPECT_FALSE(fs::exists(blocker / "out"));
  fs::remove(blocker);
}

TEST(SumoExport, NothingIsWrittenWhenNetconvertFails) {
  const fs::path dir = fresh_dir("nonet");
  const SumoExport e = export_sumo(load_scenario_text(kCorridor, "corridor.toml"));
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_THROW(write_sumo_export(e, dir, true), std::runtime_error);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(!fs::exists(dir) || fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(SumoExport, WritesEveryFileWithoutTheNetwork) {
  const fs::path dir = fresh_dir("plain");
  const SumoExport e = export_sumo(load_scenario_text(kCorridor, "corridor.toml"));
  write_sumo_export(e, dir, false);
  for (const SumoExportFile& f : e.files) EXPECT_TRUE(fs::exists(dir / f.name)) << f.name;
  EXPECT_FALSE(fs::exists(dir / e.net_file));
  fs::remove_all(dir);
}

class SumoExportNetwork : public ::testing::TestWithParam<int> {};

TEST_P(SumoExportNetwork, ReadsBackAsTheSameCorridorModel) {
  if (!program_on_path("netconvert")) GTEST_SKIP() << "netconvert is not on PATH";
  const Scenario s = GetParam() == 0 ? load_scenario_file(kSibling) : load_scenario_text(kCorridor, "corridor.toml");
  const fs::path dir = fresh_dir("net" + std::to_string(GetParam()));
  const SumoExport e = export_sumo(s);
  write_sumo_export(e, dir, true);
  SumoFiles files;
  files.net = dir / e.net_file;
  const SumoImport back = import_sumo(files);
  ASSERT_EQ(back.scenario.links.size(), s.links.size());
  for (const LinkSpec& l : s.links) {
    const auto it = std::find_if(back.scenario.links.begin(), back.scenario.links.end(),
                                 [&](const LinkSpec& b) { return b.id == l.id; });
    ASSERT_NE(it, back.scenario.links.end()) << l.id;
    EXPECT_EQ(it->length_m, l.length_m) << l.id;
    EXPECT_EQ(it->speed_limit_mps, l.speed_limit_mps) << l.id;
    EXPECT_EQ(it->lanes, l.lanes) << l.id;
  }
  // Every movement with its signal index, and nothing more (no turnarounds, no internal lanes).
  ASSERT_EQ(back.scenario.connections.size(), s.connections.size());
  for (const ConnectionSpec& c : s.connections) {
    const auto it =
        std::find_if(back.scenario.connections.begin(), back.scenario.connections.end(), [&](const ConnectionSpec& b) {
          return b.from_link == c.from_link && b.to_link == c.to_link && b.from_lane == c.from_lane &&
                 b.to_lane == c.to_lane;
        });
    ASSERT_NE(it, back.scenario.connections.end()) << c.from_link << "->" << c.to_link;
    EXPECT_EQ(it->signal, c.signal);
    EXPECT_EQ(it->signal_index, c.signal_index);
  }
  ASSERT_EQ(back.scenario.signals.size(), 1u);
  EXPECT_EQ(back.scenario.signals[0].kind, s.signals[0].kind);
  EXPECT_EQ(back.scenario.signals[0].offset_s, s.signals[0].offset_s);
  ASSERT_EQ(back.scenario.signals[0].phases.size(), s.signals[0].phases.size());
  for (std::size_t p = 0; p < s.signals[0].phases.size(); ++p)
    EXPECT_EQ(back.scenario.signals[0].phases[p].state, s.signals[0].phases[p].state);
  // The date header is gone, so a rebuild gives the same bytes.
  std::ifstream in(dir / e.net_file);
  const std::string net((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(net.find("generated on"), std::string::npos);
  fs::remove_all(dir);
}

// The simple network, and a corridor whose length and speed need 6 decimals in the .net.xml.
INSTANTIATE_TEST_SUITE_P(Scenarios, SumoExportNetwork, ::testing::Values(0, 1));

}  // namespace
}  // namespace sasim::sim::io
