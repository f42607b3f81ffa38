// The scenario writer: what it writes loads back into the same scenario, field by field, and
// writing that again gives the same text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

/// Every field the writer is meant to keep (source locations are not: they name the new file).
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.run.duration_s, b.run.duration_s);
  EXPECT_EQ(a.run.seed, b.run.seed);
  EXPECT_EQ(a.run.step_s, b.run.step_s);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].id, b.nodes[i].id);
    EXPECT_EQ(a.nodes[i].x_m, b.nodes[i].x_m);
    EXPECT_EQ(a.nodes[i].y_m, b.nodes[i].y_m);
  }
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    const LinkSpec &x = a.links[i], &y = b.links[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.from_node, y.from_node);
    EXPECT_EQ(x.to_node, y.to_node);
    EXPECT_EQ(x.length_m, y.length_m) << x.id;
    EXPECT_EQ(x.speed_limit_mps, y.speed_limit_mps);
    EXPECT_EQ(x.lanes, y.lanes);
  }
  ASSERT_EQ(a.connections.size(), b.connections.size());
  for (std::size_t i = 0; i < a.connections.size(); ++i) {
    const ConnectionSpec &x = a.connections[i], &y = b.connections[i];
    EXPECT_EQ(movement_name(x), movement_name(y));
    EXPECT_EQ(x.signal, y.signal);
    EXPECT_EQ(x.signal_index, y.signal_index);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(x.yields_to, y.yields_to) << movement_name(x);
    EXPECT_EQ(x.via_length_m, y.via_length_m) << movement_name(x);
    EXPECT_EQ(x.via_speed_mps, y.via_speed_mps) << movement_name(x);
    EXPECT_EQ(x.keep_clear, y.keep_clear) << movement_name(x);
    EXPECT_EQ(x.waits_inside, y.waits_inside) << movement_name(x);
    EXPECT_EQ(x.via_width_m, y.via_width_m) << movement_name(x);
    ASSERT_EQ(x.crossings.size(), y.crossings.size()) << movement_name(x);
    for (std::size_t k = 0; k < x.crossings.size(); ++k) {
      EXPECT_EQ(x.crossings[k].foe, y.crossings[k].foe);
      EXPECT_EQ(x.crossings[k].behind_m, y.crossings[k].behind_m);
      EXPECT_EQ(x.crossings[k].foe_at_m, y.crossings[k].foe_at_m);
      EXPECT_EQ(x.crossings[k].foe_from_m, y.crossings[k].foe_from_m);
      EXPECT_EQ(x.crossings[k].foe_to_m, y.crossings[k].foe_to_m);
    }
  }
  ASSERT_EQ(a.signals.size(), b.signals.size());
  for (std::size_t i = 0; i < a.signals.size(); ++i) {
    const SignalSpec &x = a.signals[i], &y = b.signals[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.cycle_s, y.cycle_s);
    EXPECT_EQ(x.offset_s, y.offset_s);
    EXPECT_EQ(x.min_gap_s, y.min_gap_s);
    EXPECT_EQ(x.green_end_rule, y.green_end_rule);
    EXPECT_EQ(x.sumo.max_gap_s, y.sumo.max_gap_s);
    EXPECT_EQ(x.sumo.detector_gap_s, y.sumo.detector_gap_s);
    EXPECT_EQ(x.sumo.passing_time_s, y.sumo.passing_time_s);
    EXPECT_EQ(x.sumo.coordinated, y.sumo.coordinated);
    ASSERT_EQ(x.phases.size(), y.phases.size());
    for (std::size_t p = 0; p < x.phases.size(); ++p) {
      const PhaseSpec &u = x.phases[p], &v = y.phases[p];
      EXPECT_EQ(u.state, v.state);
      EXPECT_EQ(u.duration_s, v.duration_s);
      EXPECT_EQ(u.min_dur_s, v.min_dur_s);
      EXPECT_EQ(u.max_dur_s, v.max_dur_s);
      EXPECT_EQ(u.role, v.role);
      EXPECT_EQ(u.actuators, v.actuators);
      EXPECT_EQ(u.earliest_end_s, v.earliest_end_s);
      EXPECT_EQ(u.latest_end_s, v.latest_end_s);
    }
  }
  ASSERT_EQ(a.detectors.size(), b.detectors.size());
  for (std::size_t i = 0; i < a.detectors.size(); ++i) {
    const DetectorSpec &x = a.detectors[i], &y = b.detectors[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.link, y.link);
    EXPECT_EQ(x.lane, y.lane);
    EXPECT_EQ(x.pos_m, y.pos_m) << x.id;
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.signal, y.signal);
    EXPECT_EQ(x.note, y.note);
  }
  ASSERT_EQ(a.vehicle_types.size(), b.vehicle_types.size());
  for (std::size_t i = 0; i < a.vehicle_types.size(); ++i) {
    const VehicleTypeSpec &x = a.vehicle_types[i], &y = b.vehicle_types[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.accel.min_mps2, y.accel.min_mps2);
    EXPECT_EQ(x.accel.max_mps2, y.accel.max_mps2);
    EXPECT_EQ(x.krauss.max_accel_mps2, y.krauss.max_accel_mps2);
    EXPECT_EQ(x.krauss.decel_mps2, y.krauss.decel_mps2);
    EXPECT_EQ(x.krauss.emergency_decel_mps2, y.krauss.emergency_decel_mps2);
    EXPECT_EQ(x.krauss.apparent_decel_mps2, y.krauss.apparent_decel_mps2);
    EXPECT_EQ(x.krauss.sigma, y.krauss.sigma);
    EXPECT_EQ(x.krauss.tau_s, y.krauss.tau_s);
    EXPECT_EQ(x.krauss.max_speed_mps, y.krauss.max_speed_mps);
    EXPECT_EQ(x.length_m, y.length_m);
    EXPECT_EQ(x.min_gap_m, y.min_gap_m);
    EXPECT_EQ(x.speed_factor_mean, y.speed_factor_mean);
    EXPECT_EQ(x.speed_factor_dev, y.speed_factor_dev);
    EXPECT_EQ(x.speed_factor_min, y.speed_factor_min);
    EXPECT_EQ(x.speed_factor_max, y.speed_factor_max);
    EXPECT_EQ(x.body.mass_kg, y.body.mass_kg);
    EXPECT_EQ(x.body.width_m, y.body.width_m);
    EXPECT_EQ(x.body.height_m, y.body.height_m);
  }
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (std::size_t i = 0; i < a.routes.size(); ++i) {
    EXPECT_EQ(a.routes[i].id, b.routes[i].id);
    EXPECT_EQ(a.routes[i].links, b.routes[i].links);
  }
  ASSERT_EQ(a.turns.size(), b.turns.size());
  for (std::size_t i = 0; i < a.turns.size(); ++i) {
    EXPECT_EQ(a.turns[i].at_link, b.turns[i].at_link);
    EXPECT_EQ(a.turns[i].to, b.turns[i].to);
  }
  ASSERT_EQ(a.flows.size(), b.flows.size());
  for (std::size_t i = 0; i < a.flows.size(); ++i) {
    const FlowSpec &x = a.flows[i], &y = b.flows[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.from_link, y.from_link);
    EXPECT_EQ(x.mode, y.mode);
    EXPECT_EQ(x.period_s, y.period_s);
    EXPECT_EQ(x.probability_per_s, y.probability_per_s);
    EXPECT_EQ(x.begin_s, y.begin_s);
    EXPECT_EQ(x.end_s, y.end_s);
    EXPECT_EQ(x.number, y.number);
    EXPECT_EQ(x.routes, y.routes);
  }
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleSpec &x = a.vehicles[i], &y = b.vehicles[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.route, y.route);
    EXPECT_EQ(x.depart_s, y.depart_s);
    EXPECT_EQ(x.depart_pos_m, y.depart_pos_m);
    EXPECT_EQ(x.depart_speed_mps, y.depart_speed_mps);
    EXPECT_EQ(x.depart_speed_max, y.depart_speed_max);
  }
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A scenario using every kind of table and the awkward values: ids with '#', '.', '_',
/// quotes and backslashes, numbers without a short decimal form, all three controllers,
/// probability and period flows, listed vehicles and yields_to.
Scenario awkward() {
  Scenario s;
  s.name = "awkward \"quoted\" \\ name";
  s.run.duration_s = 1234.5;
  s.run.seed = 987654321;
  s.nodes = {
      {"A", -0.1, 1e-7, {}}, {"B#1.5", 0.1 + 0.2, 123456789.123, {}}, {"C_2", 1.0 / 3.0, -2.5e10, {}}, {"D", 0, 0, {}}};
  s.links = {{"in#0.376", "A", "B#1.5", 34.8, 27.78, 2, {}},
             {"out_1", "B#1.5", "C_2", 1.0 / 7.0 * 700.0, 13.89, 1, {}},
             {"side", "D", "B#1.5", 100.0, 5.56, 1, {}}};
  ConnectionSpec c0{"in#0.376", 0, "out_1", 0, "X", 0, 's', {}, {}};
  ConnectionSpec c1{"in#0.376", 1, "out_1", 0, "X", 1, 'l', {}, {}};
  ConnectionSpec c2{"side", 0, "out_1", 0, "", -1, 'r', {0, 1}, {}};
  c2.via_length_m = 1.0 / 3.0 * 40.0;
  c2.via_speed_mps = 6.25;
  c2.keep_clear = true;
  // c0 crosses c2's via twice over: once whole, once on a stretch of it (as a movement that
  // waits inside its junction has), with digits that only a round-trip writer keeps.
  c0.via_length_m = 14.2;
  c0.via_speed_mps = 13.89;
  c0.via_width_m = 3.5;
  c0.crossings = {{2, 15.0 - 4.0 * 15.0 / 11.2 * 0.7, 5.357142857142858, 0.0, std::nullopt},
                  {2, 3.25, 1.0 / 3.0, 2.0, 1.0 / 3.0 * 40.0}};
  s.connections = {c0, c1, c2};
  SignalSpec tg;
  tg.id = "X";
  tg.kind = ControllerKind::time_gap;
  tg.cycle_s = 90;
  tg.offset_s = 98.5;
  tg.min_gap_s = 2.5;
  tg.green_end_rule = GreenEndRule::gap_timer;
  PhaseSpec p0;
  p0.state = "Gg";
  p0.duration_s = 40;
  p0.min_dur_s = 35;
  p0.max_dur_s = 50;
  p0.role = PhaseRole::actuated;
  p0.actuators = {"act \"0\""};
  PhaseSpec p1;
  p1.state = "yy";
  p1.duration_s = p1.min_dur_s = p1.max_dur_s = 5;
  PhaseSpec p2;
  p2.state = "rG";
  p2.duration_s = 30;
  p2.min_dur_s = 10;
  p2.max_dur_s = 45;
  p2.role = PhaseRole::coordinated;
  PhaseSpec p3;
  p3.state = "rr";
  p3.duration_s = p3.min_dur_s = p3.max_dur_s = 0.1 * 3;
  tg.phases = {p0, p1, p2, p3};
  s.signals.push_back(tg);
  SignalSpec sa;
  sa.id = "Y";
  sa.kind = ControllerKind::sumo_actuated;
  sa.sumo = {2.5, 1.5, 2.1, true};
  PhaseSpec q0;
  q0.state = "G";
  q0.duration_s = 31;
  q0.min_dur_s = 5;
  q0.max_dur_s = 60;
  q0.role = PhaseRole::actuated;
  q0.earliest_end_s = 10;
  q0.latest_end_s = 70;
  PhaseSpec q1;
  q1.state = "r";
  q1.duration_s = q1.min_dur_s = q1.max_dur_s = 20;
  sa.phases = {q0, q1};
  s.signals.push_back(sa);
  SignalSpec ft;
  ft.id = "Z";
  ft.offset_s = -3;
  ft.min_gap_s = 4;  // not used by fixed_time, kept anyway
  PhaseSpec f0;
  f0.state = "G";
  f0.duration_s = f0.min_dur_s = f0.max_dur_s = 25;
  ft.phases = {f0};
  s.signals.push_back(ft);
  DetectorSpec d0;
  d0.id = "act \"0\"";
  d0.link = "in#0.376";
  d0.lane = 1;
  d0.pos_m = 34.8 - 26.0;
  d0.role = DetectorRole::actuator;
  d0.signal = "X";
  d0.note = "line one\nline two\twith a tab and a \\ backslash";
  DetectorSpec d1;
  d1.id = "cnt";
  d1.link = "in#0.376";
  d1.role = DetectorRole::counter;
  d1.pos_m = 0;
  d1.signal = "X";
  DetectorSpec d2;
  d2.id = "bar";
  d2.link = "out_1";
  d2.pos_m = 98;
  d2.role = DetectorRole::stop_bar;
  s.detectors = {d0, d1, d2};
  VehicleTypeSpec t0;
  t0.id = "car";
  t0.accel = {2.0, 3.5};
  t0.krauss.max_accel_mps2 = 2.0;
  t0.krauss.sigma = 0.33;
  t0.speed_factor_dev = 0;
  VehicleTypeSpec t1;
  t1.id = "van";
  t1.accel = {2.6, 2.6};
  t1.length_m = 6.25;
  t1.body.mass_kg = 2100.5;
  s.vehicle_types = {t0, t1};
  s.routes = {{"r1", {"in#0.376", "out_1"}, {}}, {"r2", {"side", "out_1"}, {}}};
  s.turns = {{"in#0.376", {{"out_1", 1.0}}, {}}};
  FlowSpec fp;
  fp.id = "p";
  fp.type = "car";
  fp.from_link = "in#0.376";
  fp.mode = FlowMode::probability;
  fp.probability_per_s = 0.1 + 0.2;
  fp.begin_s = 10;
  fp.end_s = 3599.5;
  FlowSpec fq;
  fq.id = "q";
  fq.type = "van";
  fq.from_link = "side";
  fq.mode = FlowMode::period;
  fq.period_s = 78.26;
  fq.number = 46;
  fq.routes = {{"r2", 1.0}};
  FlowSpec fw;
  fw.id = "w";
  fw.type = "car";
  fw.from_link = "in#0.376";
  fw.mode = FlowMode::period;
  fw.period_s = 3600.0 / 7.0;
  fw.routes = {{"r1", 2.5}};
  s.flows = {fp, fq, fw};
  VehicleSpec v0{"v.0", "car", "r1", 1.5, -1.0, 0.0, false, {}};
  VehicleSpec v1{"v.1", "van", "r2", 2.0, 12.25, 0.0, true, {}};
  VehicleSpec v2{"v.2", "car", "r1", 2.0, -1.0, 13.89, false, {}};
  s.vehicles = {v0, v1, v2};
  return s;
}

TEST(ScenarioWriter, AwkwardScenarioLoadsBackFieldForField) {
  const Scenario s = awkward();
  ASSERT_TRUE(validate(s).empty()) << to_string(validate(s).front());
  const std::string text = write_scenario_text(s);
  const Scenario back = load_scenario_text(text, "awkward.toml");
  expect_same(s, back);
  EXPECT_EQ(write_scenario_text(back), text);
}

TEST(ScenarioWriter, ExampleNetworkRoundTrips) {
  const fs::path file = fs::path(SASIM_SOURCE_DIR) / "networks" / "simple-intersection.toml";
  const Scenario s = load_scenario_file(file);
  const std::string text = write_scenario_text(s);
  const Scenario back = load_scenario_text(text, "simple.toml");
  expect_same(s, back);
  EXPECT_EQ(write_scenario_text(back), text);
}

TEST(ScenarioWriter, LaneChangeSettingsRoundTripAndOnlyNonDefaultsAreWritten) {
  const fs::path file = fs::path(SASIM_SOURCE_DIR) / "networks" / "simple-intersection.toml";
  Scenario s = load_scenario_file(file);
  const std::string plain = write_scenario_text(s);
  EXPECT_EQ(plain.find("lane_changing"), std::string::npos);  // defaults stay unwritten
  EXPECT_EQ(plain.find("lc_"), std::string::npos);
  s.run.lane_changing = false;
  s.vehicle_types.front().changes_lanes = false;
  s.vehicle_types.front().lane_change.strategic = -1;
  s.vehicle_types.front().lane_change.keep_right_acceptance_time_s = 2.5;
  const std::string text = write_scenario_text(s);
  const Scenario back = load_scenario_text(text, "lc.toml");
  EXPECT_FALSE(back.run.lane_changing);
  EXPECT_FALSE(back.vehicle_types.front().changes_lanes);
  EXPECT_EQ(back.vehicle_types.front().lane_change.strategic, -1.0);
  EXPECT_EQ(back.vehicle_types.front().lane_change.keep_right_acceptance_time_s, 2.5);
  EXPECT_EQ(back.vehicle_types.front().lane_change.cooperative, LaneChangeParams{}.cooperative);
  EXPECT_EQ(write_scenario_text(back), text);
}

TEST(ScenarioWriter, InvalidLaneChangeParameterNamesTheField) {
  const fs::path file = fs::path(SASIM_SOURCE_DIR) / "networks" / "simple-intersection.toml";
  Scenario s = load_scenario_file(file);
  s.vehicle_types.front().lane_change.assertive = 0;
  std::string text = write_scenario_text(s);
  try {
    (void)load_scenario_text(text, "bad.toml");
    FAIL() << "lc_assertive = 0 was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("lane_change: lcAssertive: must be > 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml:"), std::string::npos) << e.what();
  }
}

TEST(ScenarioWriter, TurnFractionsAreWrittenInLinkOrder) {
  // The loader reads a TOML table back in key order, so that is the order written.
  Scenario s = awkward();
  s.links.push_back({"a_out", "B#1.5", "C_2", 50, 13.89, 1, {}});
  s.connections.push_back({"in#0.376", 0, "a_out", 0, "X", 0, 's', {}, {}});
  s.turns = {{"in#0.376", {{"out_1", 0.75}, {"a_out", 0.25}}, {}}};
  const std::string text = write_scenario_text(s);
  EXPECT_NE(text.find("to = { a_out = 0.25, out_1 = 0.75 }"), std::string::npos) << text;
  const Scenario back = load_scenario_text(text, "t.toml");
  ASSERT_EQ(back.turns.size(), 1u);
  EXPECT_EQ(back.turns[0].to, (std::vector<std::pair<std::string, double>>{{"a_out", 0.25}, {"out_1", 0.75}}));
}

TEST(ScenarioWriter, CommentsStayComments) {
  ScenarioWriteOptions o;
  o.header = "Origin: somewhere\n\n| a | b |\n" + std::string(300, 'x') + " tail words here";
  o.description = "desc";
  o.origin = "orig";
  o.licence = "BSD-3-Clause";
  o.signal_comments["X"] = "phase 0 is the predicted axis\nsecond line";
  const Scenario s = awkward();
  const std::string text = write_scenario_text(s, o);
  std::istringstream in(text);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# Origin: somewhere");
  EXPECT_NE(text.find("# | a | b |\n"), std::string::npos);
  EXPECT_NE(text.find("# phase 0 is the predicted axis\n# second line\n[[signals]]\nid = \"X\""), std::string::npos);
  EXPECT_NE(text.find("licence = \"BSD-3-Clause\""), std::string::npos);
  // Nothing in the comments changes what loads.
  expect_same(s, load_scenario_text(text, "c.toml"));
}

TEST(ScenarioWriter, FileIsTheTextAndNoTemporaryRemains) {
  const fs::path dir =
      fs::temp_directory_path() / ("sasim_writer_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  const fs::path file = dir / "s.toml";
  const Scenario s = awkward();
  write_scenario_file(s, file);
  EXPECT_EQ(read(file), write_scenario_text(s));
  EXPECT_FALSE(fs::exists(dir / "s.toml.tmp"));
  fs::remove_all(dir);
}

TEST(ScenarioWriter, YieldsToNamesMovementsTheLoaderResolves) {
  const std::string text = write_scenario_text(awkward());
  EXPECT_NE(text.find("yields_to = [\"in#0.376_0>out_1_0\", \"in#0.376_1>out_1_0\"]"), std::string::npos) << text;
  Scenario s = awkward();
  s.connections[2].yields_to = {7};
  EXPECT_THROW(write_scenario_text(s), std::invalid_argument);
}

}  // namespace
}  // namespace sasim::sim::io
