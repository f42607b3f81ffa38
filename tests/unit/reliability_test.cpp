// Inputs that once crashed, hung or were accepted although wrong (SUMO import, studies, signal
// controllers, file names), each kept as a regression test built from the input that found it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"
#include "sim/io/sumo_import.h"
#include "sim/world.h"
#include "study/study.h"

namespace sasim {
namespace {

namespace fs = std::filesystem;

const fs::path kChain = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "two_signals_chain" / "net.net.xml";
const fs::path kTwoPhase = fs::path(SASIM_TEST_DATA_DIR) / "import" / "two-phase.net.xml";
const fs::path kTwoPhaseRoutes = fs::path(SASIM_TEST_DATA_DIR) / "import" / "two-phase.rou.xml";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `text` with the first `from` replaced by `to` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("not in the input: " + from);
  return text.replace(at, from.size(), to);
}

/// A fresh folder per test, removed afterwards.
class Scratch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sasim-reliability-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path put(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  /// Runs the sasim CLI with `args` in the scratch folder (bounded by `timeout`, so a hang
  /// fails instead of stalling the suite); exit status, stdout and stderr.
  struct Result {
    int status = -1;
    std::string out, err;
  };
  Result sasim(const std::string& args) const {
    std::error_code ec;
    const fs::path cli = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "tools" / "sasim";
    if (ec || !fs::exists(cli)) return {};
    const std::string cmd =
        "cd '" + dir_.string() + "' && timeout 60 '" + cli.string() + "' " + args + " >stdout.txt 2>stderr.txt";
    const int st = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = read(dir_ / "stdout.txt");
    r.err = read(dir_ / "stderr.txt");
    return r;
  }
  bool have_cli() const {
    std::error_code ec;
    return fs::exists(fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "tools" / "sasim");
  }
  fs::path dir_;
};

using SumoImportErrors = Scratch;

/// The error message of importing `net` (empty when it imports).
std::string import_error(const fs::path& net, const sim::io::SumoImportOptions& o = {}) {
  sim::io::SumoFiles f;
  f.net = net;
  try {
    sim::io::import_sumo(f, o);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

// C1: a negative junction request index once wrote out of bounds (SIGSEGV).
TEST_F(SumoImportErrors, NegativeRequestIndexIsRefusedAtItsElement) {
  const fs::path net = put("neg.net.xml", replaced(read(kChain), "<request index=\"0\"", "<request index=\"-1\""));
  EXPECT_EQ(import_error(net), net.string() + ":31: <request index=\"-1\">: index must lie in [0, 256); got '-1'");
}

// C1: a huge one once asked for a vector of 2e9 strings.
TEST_F(SumoImportErrors, HugeRequestIndexIsRefusedAtItsElement) {
  const fs::path net =
      put("huge.net.xml", replaced(read(kChain), "<request index=\"0\"", "<request index=\"2000000000\""));
  EXPECT_NE(import_error(net).find(net.string() + ":31: <request index=\"2000000000\">: index must lie in [0, 256)"),
            std::string::npos)
      << import_error(net);
}

// C3 at the importer: an actuated tlLogic with an absurd maxDur once became a scenario; now
// import-sumo writes nothing and names the SUMO file and element.
TEST_F(SumoImportErrors, AbsurdPhaseDurationIsToldAtTheSumoElement) {
  if (!have_cli()) GTEST_SKIP() << "sasim CLI not built";
  std::string text = replaced(read(kChain), "<tlLogic id=\"B\" type=\"static\"", "<tlLogic id=\"B\" type=\"actuated\"");
  text = replaced(text, "<phase duration=\"82\" state=\"G\"/>",
                  "<phase duration=\"82\" minDur=\"5\" maxDur=\"1e20\" state=\"G\"/>");
  put("act.net.xml", text);
  const Result r = sasim("import-sumo act.net.xml -o out.toml");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(
      r.err.find(
          "act.net.xml:19: <phase>: signals[0].phases[0].max_s: must be a number of seconds in [0, 1e+07]; got 1e+20"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("out.toml:"), std::string::npos) << "names the scenario that was never written:\n" << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.toml"));
}

// A vType whose numbers no run can use is told at the vType, not at the unwritten scenario.
TEST_F(SumoImportErrors, InfiniteMinGapIsToldAtTheVType) {
  if (!have_cli()) GTEST_SKIP() << "sasim CLI not built";
  put("r.rou.xml", replaced(read(kTwoPhaseRoutes), "minGap=\"2.5\"", "minGap=\"inf\""));
  const Result r = sasim("import-sumo '" + kTwoPhase.string() + "' --routes r.rou.xml -o out.toml");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("r.rou.xml:2: <vType id=\"car\">: vehicle_types[0].min_gap_m: must lie in [0, 1000] m; got inf"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.toml"));
}

TEST_F(SumoImportErrors, MalformedSpeedFactorIsToldAtTheVType) {
  const fs::path routes = put("r.rou.xml", replaced(read(kTwoPhaseRoutes), "normc(1,0.1,0.2,2)", "normc(1,x)"));
  sim::io::SumoFiles f;
  f.net = kTwoPhase;
  f.routes = {routes};
  try {
    sim::io::import_sumo(f);
    ADD_FAILURE() << "imported";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              routes.string() +
                  ":2: <vType id=\"car\">: speedFactor 'normc(1,x)' is neither a number nor normc(mean,dev[,min,max])");
  }
}

TEST_F(SumoImportErrors, XmlSyntaxErrorNamesItsLine) {
  const fs::path net = put("broken.net.xml", "<net>\n  <edge id=\"a\">\n</net>\n");
  EXPECT_EQ(import_error(net).rfind(net.string() + ":3: XML: ", 0), 0u) << import_error(net);
}

// H3: a bare relative file name once made the header's path-to-name replacement loop forever,
// because the name is its own replacement.
TEST(SumoImportHeader, BareFileNameInAWarningIsKept) {
  sim::io::SumoFiles files;
  files.net = "corridor.net.xml";
  sim::io::SumoImport imp;
  imp.warnings = {"corridor.net.xml: not represented: <location> x1, corridor.net.xml again"};
  const sim::io::ScenarioWriteOptions o = sim::io::import_write_options(files, imp, "");
  EXPECT_NE(o.header.find("- corridor.net.xml: not represented: <location> x1, corridor.net.xml again\n"),
            std::string::npos)
      << o.header;
}

TEST_F(SumoImportErrors, ImportOfABareRelativeNameEnds) {
  if (!have_cli()) GTEST_SKIP() << "sasim CLI not built";
  fs::copy_file(kChain, dir_ / "corridor.net.xml");
  const Result r = sasim("import-sumo corridor.net.xml -o x.toml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "x.toml"));
  EXPECT_NE(read(dir_ / "x.toml").find("corridor.net.xml"), std::string::npos);
}

// H2: a fixed-time signal with one phase (an ordinary one-phase tlLogic) never advanced its
// cycle: `run` looped, allocating without end. Now every cycle is one green.
TEST(OnePhaseSignal, RunsOneGreenPerCycle) {
  const fs::path dir = fs::temp_directory_path() / ("sasim-one-phase-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = replaced(read(kChain),
                              "<phase duration=\"82\" state=\"G\"/>\n        <phase duration=\"3\"  state=\"y\"/>\n    "
                              "    <phase duration=\"5\"  state=\"r\"/>",
                              "<phase duration=\"30\" state=\"G\"/>");
  std::ofstream(dir / "one.net.xml", std::ios::binary) << text;
  sim::io::SumoFiles f;
  f.net = dir / "one.net.xml";
  const sim::io::SumoImport imp = sim::io::import_sumo(f);
  fs::remove_all(dir);
  ASSERT_TRUE(sim::validate(imp.scenario).empty());
  sim::RunOptions ro;
  ro.duration_s = 300;
  sim::Simulation s(imp.scenario, ro);
  s.run();
  const sim::SignalController& b = s.signal(s.signal_index("B"));
  // Steps 0..299: the tenth cycle starts at 270 s, and its green is still running at the end.
  EXPECT_EQ(b.cycle_index(), 9);
  EXPECT_EQ(b.greens().size(), 9u);
  for (std::size_t k = 0; k < b.greens().size(); ++k) {
    EXPECT_EQ(b.greens()[k].cycle, static_cast<std::int64_t>(k));
    EXPECT_DOUBLE_EQ(b.greens()[k].end_s - b.greens()[k].start_s, 30.0);
  }
}

// The importer makes a chosen signal time-gap with the paper's detectors, so a study can serve it.
TEST(SumoImportTimeGap, ChosenSignalIsServedWithThePapersDetectors) {
  sim::io::SumoFiles f;
  f.net = kTwoPhase;
  f.routes = {kTwoPhaseRoutes};
  sim::io::SumoImportOptions o;
  o.time_gap_signals = {"C"};
  const sim::io::SumoImport imp = sim::io::import_sumo(f, o);
  ASSERT_TRUE(sim::validate(imp.scenario).empty());
  ASSERT_EQ(imp.scenario.signals.size(), 1u);
  const sim::SignalSpec& c = imp.scenario.signals[0];
  EXPECT_EQ(c.kind, sim::ControllerKind::time_gap);
  EXPECT_EQ(c.phases[0].role, sim::PhaseRole::actuated);
  EXPECT_EQ(c.phases[0].max_dur_s, 42.0);  // the programmed green
  EXPECT_EQ(c.phases[0].min_dur_s, 29.0);  // 0.7 of it, rounded
  EXPECT_EQ(c.phases[2].role, sim::PhaseRole::coordinated);
  // Phase 0 serves N-S: an actuator 80 m before the line and a counter at least 50 m upstream
  // of it on each approach, and a stop bar.
  for (const char* approach : {"NC", "SC"}) {
    int act = 0, cnt = 0, bar = 0;
    for (const sim::DetectorSpec& d : imp.scenario.detectors) {
      if (d.link != approach || d.signal != "C") continue;
      const double from_line = 300.0 - 7.2 - d.pos_m;  // the lane ends 7.2 m short of the node
      act += d.role == sim::DetectorRole::actuator && std::abs(from_line - 80.0) < 5.0;
      cnt += d.role == sim::DetectorRole::counter && from_line >= 130.0 - 5.0;
      bar += d.role == sim::DetectorRole::stop_bar;
    }
    EXPECT_EQ(act, 1) << approach;
    EXPECT_EQ(cnt, 1) << approach;
    EXPECT_EQ(bar, 1) << approach;
  }
  EXPECT_EQ(study::served_signals(imp.scenario), std::vector<std::string>{"C"});
  // Without the option nothing is served.
  EXPECT_TRUE(study::served_signals(sim::io::import_sumo(f).scenario).empty());
}

TEST(SumoImportTimeGap, UnknownSignalIsRefused) {
  sim::io::SumoImportOptions o;
  o.time_gap_signals = {"Z"};
  EXPECT_EQ(import_error(kTwoPhase, o),
            kTwoPhase.string() + ":0: --time-gap: 'Z' is not a signal (tlLogic id) of the network");
}

TEST(SumoImportTimeGap, SignalWithOneGreenIsRefusedAtItsTlLogic) {
  sim::io::SumoImportOptions o;
  o.time_gap_signals = {"B"};
  EXPECT_EQ(import_error(kChain, o),
            kChain.string() + ":18: <tlLogic id=\"B\">: no green phase after phase 0 can absorb the cycle's remainder");
}

// C2: a study on a network that serves no signal once crashed in write_report (or left five
// tables behind); now it is refused before anything is simulated, saying what is missing.
using StudyWithoutServedSignal = Scratch;

TEST_F(StudyWithoutServedSignal, IsRefusedBeforeSimulating) {
  if (!have_cli()) GTEST_SKIP() << "sasim CLI not built";
  ASSERT_EQ(sasim("import-sumo '" + kTwoPhase.string() + "' --routes '" + kTwoPhaseRoutes.string() + "' -o fixed.toml")
                .status,
            0);
  put("study.toml", "[study]\nname = \"unserved\"\nnetwork = \"fixed.toml\"\nreplications = 1\nduration_s = 300\n");
  try {
    study::load_study(dir_ / "study.toml");
    ADD_FAILURE() << "loaded";
  } catch (const sim::io::ScenarioError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind((dir_ / "study.toml").string() + ":3: study.network: ", 0), 0u) << w;
    EXPECT_NE(w.find("serves no signal"), std::string::npos) << w;
    EXPECT_NE(w.find("time_gap signal"), std::string::npos) << w;
    EXPECT_NE(w.find("counter"), std::string::npos) << w;
  }
  const Result r = sasim("study study.toml --out res -q");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("serves no signal"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "res"));
  // The same network imported with --time-gap is served, and the study runs.
  ASSERT_EQ(sasim("import-sumo '" + kTwoPhase.string() + "' --routes '" + kTwoPhaseRoutes.string() +
                  "' --time-gap C -o fixed.toml")
                .status,
            0);
  const Result ok = sasim("study study.toml --out res -q -j 1");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir_ / "res" / "report.md"));
}

// Found by the mutation campaign: 2^63 was written as the digits 9223372036854775808, which
// TOML reads as an integer too large for 64 bits, so the written scenario did not read back.
TEST(ScenarioText, HugeWholeNumberReadsBackAsAFloat) {
  sim::io::SumoFiles f;
  f.net = kTwoPhase;
  sim::io::SumoImport imp = sim::io::import_sumo(f);
  imp.scenario.nodes[0].x_m = 9223372036854775808.0;
  const std::string text = sim::io::write_scenario_text(imp.scenario);
  EXPECT_NE(text.find("9223372036854775808.0"), std::string::npos);
  const sim::Scenario back = sim::io::load_scenario_text(text, "huge.toml");
  EXPECT_EQ(back.nodes[0].x_m, 9223372036854775808.0);
}

// Found by the campaign under UBSan: toml++ converts a float to an integer with undefined
// behaviour when asked for one; a float where an integer belongs is refused instead.
using StudyNumbers = Scratch;

TEST_F(StudyNumbers, FloatReplicationsAreRefused) {
  fs::copy_file(fs::path(SASIM_SOURCE_DIR) / "networks" / "simple-intersection.toml", dir_ / "net.toml");
  put("study.toml", "[study]\nnetwork = \"net.toml\"\nreplications = 1e20\n");
  try {
    study::load_study(dir_ / "study.toml");
    ADD_FAILURE() << "loaded";
  } catch (const sim::io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "study.toml").string() + ":3: study.replications: expected a positive integer (at most 1000000)");
  }
}

// Found by fuzz_sumo_inputs under UBSan: an actuated tlLogic whose one phase lacks a duration
// passed validation (its minimum counted) but gave the controller a 0 s cycle: division by zero.
TEST(SumoImportErrors2, PhaseWithoutDurationIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("sasim-noduration-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "a.add.xml")
      << "<additional>\n    <tlLogic id=\"C\" type=\"actuated\" programID=\"a\" offset=\"10\">\n"
         "        <phase minDur=\"10\" maxDur=\"42\" state=\"rrryyyrrryyy\"/>\n    </tlLogic>\n</additional>\n";
  sim::io::SumoFiles f;
  f.net = kTwoPhase;
  f.additional = {dir / "a.add.xml"};
  const sim::io::SumoImport imp = sim::io::import_sumo(f);
  fs::remove_all(dir);
  const std::vector<sim::ScenarioIssue> issues = sim::validate(imp.scenario);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(sim::to_string(issues[0]),
            (dir / "a.add.xml").string() +
                ":2: <tlLogic id=\"C\">: signals[0].cycle_s: the cycle is 0 s: give cycle_s or phase durations");
}

}  // namespace
}  // namespace sasim
