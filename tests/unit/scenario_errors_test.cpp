#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/scenario_file.h"
#include "sim/scenario.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

// A small valid scenario: a W->E/N approach and an S->N approach at one time-gap signal.
// Each test breaks one thing in it by replacing a unique snippet.
const char* const kBase = R"([scenario]
name = "errors-base"

[run]
duration_s = 600
seed = 7

[[nodes]]
id = "W"
x_m = -300
[[nodes]]
id = "C"
[[nodes]]
id = "E"
x_m = 300
[[nodes]]
id = "N"
y_m = 300
[[nodes]]
id = "S"
y_m = -300

[[links]]
id = "WC"
from = "W"
to = "C"
length_m = 300
speed_mps = 13.89
[[links]]
id = "CE"
from = "C"
to = "E"
length_m = 300
speed_mps = 13.89
[[links]]
id = "CN"
from = "C"
to = "N"
length_m = 300
speed_mps = 13.89
[[links]]
id = "SC"
from = "S"
to = "C"
length_m = 300
speed_mps = 13.89

[[connections]]
from = "WC"
to = "CE"
signal = "J"
link_index = 0
[[connections]]
from = "WC"
to = "CN"
signal = "J"
link_index = 1
dir = "l"
[[connections]]
from = "SC"
to = "CN"
signal = "J"
link_index = 2

[[signals]]
id = "J"
controller = "time_gap"
cycle_s = 90
min_gap_s = 3.0
phases = [
  { state = "GGr", min_s = 39, max_s = 48, role = "actuated", actuators = ["act_W"] },
  { state = "yyr", duration_s = 6 },
  { state = "rrG", min_s = 30, max_s = 39, role = "coordinated" },
  { state = "rry", duration_s = 6 },
]

[[detectors]]
id = "act_W"
link = "WC"
distance_to_stopline_m = 80
role = "actuator"
signal = "J"

[[vehicle_types]]
id = "car"
accel_mps2 = 2.5

[[turns]]
at = "WC"
to = { CE = 0.9, CN = 0.1 }
[[turns]]
at = "SC"
to = { CN = 1.0 }

[[flows]]
id = "W"
type = "car"
from = "WC"
probability_per_s = 0.1
[[flows]]
id = "S"
type = "car"
from = "SC"
probability_per_s = 0.1
)";

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("snippet not in the base scenario: " + from);
  text.replace(at, from.size(), to);
  return text;
}

/// 1-based line of the `nth` (0-based) line that contains `needle`.
int line_of(const std::string& text, const std::string& needle, int nth = 0) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos && nth-- == 0) return n;
  throw std::logic_error("no line contains: " + needle);
}

/// The line of the table header that precedes `line`: validation knows where an entry
/// starts, so pointing at its header is as acceptable as pointing at the offending key.
int header_before(const std::string& text, int line) {
  std::istringstream in(text);
  std::string l;
  int header = 0;
  for (int n = 1; std::getline(in, l) && n <= line; ++n)
    if (l.rfind("[", 0) == 0) header = n;
  return header;
}

/// What a test expects of one issue.
struct Expected {
  std::string field;
  std::vector<int> lines;  ///< any of these is right
  std::string says;        ///< part of the explanation
};

std::string list(const std::vector<ScenarioIssue>& issues) {
  std::string out;
  for (const ScenarioIssue& i : issues) out += "  " + to_string(i) + "\n";
  return out;
}

/// Loads `text` as `name`, expects a ScenarioError listing the expected issue, returns it.
ScenarioIssue expect_issue(const std::string& text, const std::string& name, const Expected& e) {
  try {
    load_scenario_text(text, name);
  } catch (const ScenarioError& err) {
    for (const ScenarioIssue& i : err.issues()) {
      if (i.field != e.field) continue;
      EXPECT_EQ(i.where.file, name);
      EXPECT_TRUE(std::find(e.lines.begin(), e.lines.end(), i.where.line) != e.lines.end())
          << "issue " << to_string(i) << " names line " << i.where.line << ", expected one of "
          << ::testing::PrintToString(e.lines);
      EXPECT_NE(i.message.find(e.says), std::string::npos) << to_string(i) << " does not say '" << e.says << "'";
      // what() carries every issue in the file:line: field: message form.
      EXPECT_NE(std::string(err.what()).find(to_string(i)), std::string::npos);
      return i;
    }
    ADD_FAILURE() << "no issue for field " << e.field << "; got:\n" << list(err.issues());
    return {};
  }
  ADD_FAILURE() << "the scenario loaded without error";
  return {};
}

/// The sasim CLI next to this test binary: <build>/tests/sasim_unit_tests -> <build>/tools/sasim.
fs::path cli_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return self.parent_path().parent_path() / "tools" / "sasim";
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        fs::temp_directory_path() / ("sasim-errors-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string quoted(const fs::path& p) {
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

CliResult run_cli(const fs::path& scenario, const fs::path& out_dir, const std::string& extra = "") {
  const fs::path dir = scenario.parent_path();
  const std::string cmd = quoted(cli_path()) + " run " + quoted(scenario) + " --out " + quoted(out_dir) + " " + extra +
                          " >" + quoted(dir / "stdout.txt") + " 2>" + quoted(dir / "stderr.txt");
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout.txt");
  r.err = slurp(dir / "stderr.txt");
  return r;
}

bool empty_or_missing(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

/// Checks one broken scenario in-process and through the CLI: the issue names file, line,
/// field and what is wrong, the run fails and writes nothing.
ScenarioIssue check_error(const std::string& text, const Expected& e) {
  const ScenarioIssue issue = expect_issue(text, "bad.toml", e);
  if (issue.field.empty()) return issue;  // not reported at all: nothing to look for on stderr
  const fs::path cli = cli_path();
  if (cli.empty() || !fs::exists(cli)) {
    // GTEST_SKIP returns from the enclosing function, which must be void.
    [&cli]() { GTEST_SKIP() << "sasim CLI not found at " << cli << "; the in-process checks passed"; }();
    return issue;
  }
  TempDir tmp;
  const fs::path file = tmp.path() / "bad.toml";
  { std::ofstream(file, std::ios::binary) << text; }
  const fs::path out = tmp.path() / "out";
  const CliResult r = run_cli(file, out, "--duration 60");
  EXPECT_NE(r.exit_code, 0) << r.err;
  const std::string prefix = file.string() + ":" + std::to_string(issue.where.line) + ": " + e.field + ":";
  EXPECT_NE(r.err.find(prefix), std::string::npos) << "stderr lacks '" << prefix << "':\n" << r.err;
  EXPECT_NE(r.err.find(e.says), std::string::npos) << r.err;
  EXPECT_TRUE(empty_or_missing(out)) << "output written for a broken scenario";
  EXPECT_EQ(r.out.find("results in"), std::string::npos) << r.out;
  return issue;
}

// --------------------------------------------------------------------------- the base is valid

TEST(ScenarioErrors, BaseScenarioLoadsAndTheCliWritesResults) {
  const Scenario s = load_scenario_text(kBase, "base.toml");
  EXPECT_EQ(s.links.size(), 4u);
  EXPECT_EQ(s.detectors.size(), 1u);
  EXPECT_DOUBLE_EQ(s.detectors[0].pos_m, 220.0);
  const fs::path cli = cli_path();
  if (cli.empty() || !fs::exists(cli)) GTEST_SKIP() << "sasim CLI not found at " << cli;
  // The negative checks below (no output) only mean something if a good file does write.
  TempDir tmp;
  const fs::path file = tmp.path() / "base.toml";
  std::ofstream(file, std::ios::binary) << kBase;
  const CliResult r = run_cli(file, tmp.path() / "out", "--duration 60");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "trips.csv"));
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "summary.json"));
}

// --------------------------------------------------------------------------- one test per class

TEST(ScenarioErrors, TomlSyntaxError) {
  const std::string text = with(kBase, "x_m = 300", "x_m = = 300");
  const ScenarioIssue issue = check_error(text, {"syntax", {line_of(text, "x_m = = 300")}, ""});
  EXPECT_FALSE(issue.message.empty()) << "the parser's explanation is missing";
}

TEST(ScenarioErrors, UnknownLinkInAConnection) {
  const std::string text = with(kBase, "from = \"WC\"\nto = \"CE\"\nsignal", "from = \"WC\"\nto = \"CX\"\nsignal");
  const int line = line_of(text, "to = \"CX\"");
  check_error(text, {"connections[0].to", {line, header_before(text, line)}, "unknown link 'CX'"});
}

TEST(ScenarioErrors, NegativeViaLength) {
  const std::string text = with(kBase, "link_index = 0\n", "link_index = 0\nvia_length_m = -4\nvia_speed_mps = 8\n");
  const int line = line_of(text, "via_length_m = -4");
  check_error(text, {"connections[0].via_length_m", {line, header_before(text, line)},
                     "must be positive and finite; got -4"});
}

TEST(ScenarioErrors, InfiniteViaSpeed) {
  const std::string text = with(kBase, "link_index = 0\n", "link_index = 0\nvia_length_m = 12\nvia_speed_mps = inf\n");
  const int line = line_of(text, "via_speed_mps = inf");
  check_error(text, {"connections[0].via_speed_mps", {line, header_before(text, line)},
                     "must be positive and finite; got inf"});
}

TEST(ScenarioErrors, ViaLengthWithoutSpeed) {
  const std::string text = with(kBase, "link_index = 0\n", "link_index = 0\nvia_length_m = 12\n");
  const int line = line_of(text, "via_length_m = 12");
  check_error(text, {"connections[0].via_speed_mps", {line, header_before(text, line)},
                     "give both via_length_m and via_speed_mps, or neither"});
}

TEST(ScenarioErrors, KeepClearWithoutVia) {
  const std::string text = with(kBase, "link_index = 0\n", "link_index = 0\nkeep_clear = true\n");
  const int line = line_of(text, "keep_clear = true");
  check_error(text, {"connections[0].keep_clear",
                     {line, header_before(text, line)},
                     "a junction is kept clear on its vias: give via_length_m and via_speed_mps"});
}

TEST(ScenarioErrors, WaitsInsideWithoutVia) {
  const std::string text = with(kBase, "link_index = 0\n", "link_index = 0\nwaits_inside = true\n");
  const int line = line_of(text, "waits_inside = true");
  check_error(text, {"connections[0].waits_inside",
                     {line, header_before(text, line)},
                     "a movement waits inside its junction on its via: give via_length_m and via_speed_mps"});
}

TEST(ScenarioErrors, CrossingWithAFoeThatHasNoVia) {
  // Connection 0 (WC > CE) gets a via crossing connection 2 (SC > CN), which has none.
  const std::string text = with(kBase, "link_index = 0\n",
                                "link_index = 0\nvia_length_m = 12\nvia_speed_mps = 8\n"
                                "crossings = [{ foe = \"SC_0>CN_0\", behind_m = 6, foe_at_m = 5 }]\n");
  const int line = line_of(text, "crossings = [");
  check_error(text,
              {"connections[0].crossings[0].foe", {line, header_before(text, line)}, "the foe has no via to cross"});
}

TEST(ScenarioErrors, CrossingPointOffTheVia) {
  const std::string text = with(with(kBase, "link_index = 0\n",
                                     "link_index = 0\nvia_length_m = 12\nvia_speed_mps = 8\n"
                                     "crossings = [{ foe = \"SC_0>CN_0\", behind_m = 14, foe_at_m = 5 }]\n"),
                                "link_index = 2\n", "link_index = 2\nvia_length_m = 10\nvia_speed_mps = 8\n");
  const int line = line_of(text, "crossings = [");
  check_error(text, {"connections[0].crossings[0].behind_m",
                     {line, header_before(text, line)},
                     "must lie on the via, between 0 and 12 m; got 14"});
}

TEST(ScenarioErrors, CrossingWithAnUnknownMovement) {
  const std::string text = with(kBase, "link_index = 0\n",
                                "link_index = 0\nvia_length_m = 12\nvia_speed_mps = 8\n"
                                "crossings = [{ foe = \"SC_0>CE_0\", behind_m = 6, foe_at_m = 5 }]\n");
  check_error(text, {"connections[0].crossings[0].foe", {line_of(text, "crossings = [")}, "no connection 'SC_0>CE_0'"});
}

TEST(ScenarioErrors, CrossingsOfAMovementThatWaitsInside) {
  const std::string text = with(with(kBase, "link_index = 0\n",
                                     "link_index = 0\nvia_length_m = 12\nvia_speed_mps = 8\nwaits_inside = true\n"
                                     "crossings = [{ foe = \"SC_0>CN_0\", behind_m = 6, foe_at_m = 5 }]\n"),
                                "link_index = 2\n", "link_index = 2\nvia_length_m = 10\nvia_speed_mps = 8\n");
  const int line = line_of(text, "crossings = [");
  check_error(text, {"connections[0].crossings", {line, header_before(text, line)}, "waits inside its junction"});
}

TEST(ScenarioErrors, KeepClearNotABoolean) {
  const std::string text =
      with(kBase, "link_index = 0\n", "link_index = 0\nvia_length_m = 12\nvia_speed_mps = 8\nkeep_clear = \"yes\"\n");
  check_error(text, {"connections[0].keep_clear", {line_of(text, "keep_clear = \"yes\"")}, "expected true or false"});
}

TEST(ScenarioErrors, MinAboveMaxInAPhase) {
  const std::string text = with(kBase, "min_s = 39, max_s = 48", "min_s = 50, max_s = 40");
  check_error(text, {"signals[0].phases[0].min_s", {line_of(text, "min_s = 50")}, "min 50 s exceeds max 40 s"});
}

TEST(ScenarioErrors, PhasesDoNotFillTheCycle) {
  // Durations span [81, 99] s; a 120 s cycle cannot be filled.
  const std::string text = with(kBase, "cycle_s = 90", "cycle_s = 120");
  const int line = line_of(text, "cycle_s = 120");
  check_error(text, {"signals[0].phases", {line, header_before(text, line)}, "do not fill the cycle"});
}

TEST(ScenarioErrors, FixedTimePhasesDoNotMatchTheCycle) {
  std::string text = with(kBase, "controller = \"time_gap\"", "controller = \"fixed_time\"");
  text = with(text, "{ state = \"GGr\", min_s = 39, max_s = 48, role = \"actuated\", actuators = [\"act_W\"] }",
              "{ state = \"GGr\", duration_s = 40 }");
  text = with(text, "{ state = \"rrG\", min_s = 30, max_s = 39, role = \"coordinated\" }",
              "{ state = \"rrG\", duration_s = 30 }");
  const int line = line_of(text, "cycle_s = 90");
  check_error(text,
              {"signals[0].cycle_s", {line, header_before(text, line)}, "phases last 82 s but the cycle is 90 s"});
}

TEST(ScenarioErrors, DetectorBeyondTheLinkEnd) {
  const std::string text = with(kBase, "distance_to_stopline_m = 80", "pos_m = 350");
  const int line = line_of(text, "pos_m = 350");
  check_error(
      text,
      {"detectors[0].pos_m", {line, header_before(text, line)}, "position 350 m is outside link 'WC' (length 300 m)"});
}

TEST(ScenarioErrors, DetectorBeforeTheLinkStart) {
  // 400 m before the stop line of a 300 m link.
  const std::string text = with(kBase, "distance_to_stopline_m = 80", "distance_to_stopline_m = 400");
  const int line = line_of(text, "distance_to_stopline_m = 400");
  check_error(text, {"detectors[0].pos_m", {line, header_before(text, line)}, "is outside link 'WC'"});
}

TEST(ScenarioErrors, NegativeLength) {
  const std::string text = with(kBase, "length_m = 300", "length_m = -300");
  const int line = line_of(text, "length_m = -300");
  check_error(text, {"links[0].length_m", {line, header_before(text, line)}, "must be positive; got -300"});
}

TEST(ScenarioErrors, NegativeRate) {
  const std::string text = with(kBase, "probability_per_s = 0.1", "probability_per_s = -0.1");
  const int line = line_of(text, "probability_per_s = -0.1");
  check_error(text, {"flows[0].probability_per_s", {line, header_before(text, line)}, "must lie in [0, 1]; got -0.1"});
}

TEST(ScenarioErrors, NegativeRunDuration) {
  const std::string text = with(kBase, "duration_s = 600", "duration_s = -600");
  const int line = line_of(text, "duration_s = -600");
  check_error(text, {"run.duration_s", {line, header_before(text, line)}, "must be a positive number of seconds"});
}

TEST(ScenarioErrors, NegativePhaseDuration) {
  const std::string text = with(kBase, "{ state = \"yyr\", duration_s = 6 }", "{ state = \"yyr\", duration_s = -6 }");
  check_error(text, {"signals[0].phases[1].duration_s", {line_of(text, "duration_s = -6")}, "is negative: -6"});
}

TEST(ScenarioErrors, UnknownFieldInATable) {
  const std::string text = with(kBase, "length_m = 300", "lenght_m = 300");
  check_error(text, {"links[0].lenght_m", {line_of(text, "lenght_m = 300")}, "unknown field"});
}

TEST(ScenarioErrors, UnknownFieldInAnInlinePhase) {
  const std::string text = with(kBase, "{ state = \"yyr\", duration_s = 6 }", "{ state = \"yyr\", duraton_s = 6 }");
  check_error(text, {"signals[0].phases[1].duraton_s", {line_of(text, "duraton_s = 6")}, "unknown field"});
}

TEST(ScenarioErrors, UnknownTopLevelTable) {
  // The field path of a top-level key is the key itself, like "run.duration_s" for nested ones.
  const std::string text = with(kBase, "[scenario]", "[sceanrio]");
  check_error(text, {"sceanrio", {line_of(text, "[sceanrio]"), line_of(text, "name = ")}, "unknown field"});
}

TEST(ScenarioErrors, UnreachableLane) {
  // CE gets a second lane, but the only connection into CE enters lane 0.
  const std::string text =
      with(kBase, "id = \"CE\"\nfrom = \"C\"\nto = \"E\"\n", "id = \"CE\"\nfrom = \"C\"\nto = \"E\"\nlanes = 2\n");
  const int line = line_of(text, "lanes = 2");
  check_error(text, {"links[1].lanes", {line, header_before(text, line)}, "lane 1 of 'CE' is unreachable"});
}

TEST(ScenarioErrors, FlowReachesALinkWithoutTurningFractions) {
  // Without the turns at WC, vehicles of flow W reach a link with successors and no rule.
  const std::string text = with(kBase, "[[turns]]\nat = \"WC\"\nto = { CE = 0.9, CN = 0.1 }\n", "");
  const int from_line = line_of(text, "type = \"car\"") + 1;  // flows[0]: id, type, from
  ASSERT_NE(text.find("from = \"WC\"\nprobability_per_s"), std::string::npos);
  check_error(text, {"flows[0].from",
                     {from_line, header_before(text, from_line)},
                     "vehicles reach link 'WC', which has successors but no turning fractions"});
}

TEST(ScenarioErrors, EveryIssueOfAFileIsReportedAtOnce) {
  // Two independent mistakes: both are listed, in file order.
  std::string text = with(kBase, "length_m = 300", "length_m = -300");
  text = with(text, "probability_per_s = 0.1", "probability_per_s = 2");
  try {
    load_scenario_text(text, "two.toml");
    FAIL() << "loaded";
  } catch (const ScenarioError& e) {
    std::vector<std::string> fields;
    for (const ScenarioIssue& i : e.issues()) fields.push_back(i.field);
    EXPECT_NE(std::find(fields.begin(), fields.end(), "links[0].length_m"), fields.end()) << list(e.issues());
    EXPECT_NE(std::find(fields.begin(), fields.end(), "flows[0].probability_per_s"), fields.end()) << list(e.issues());
  }
}

TEST(ScenarioErrors, MissingFileNamesTheFile) {
  try {
    load_scenario_file("/nonexistent/dir/missing.toml");
    FAIL() << "loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/missing.toml"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------- numbers no run can use

/// The vehicle type of the base with one more field.
std::string type_with(const std::string& field) {
  return with(kBase, "accel_mps2 = 2.5", "accel_mps2 = 2.5\n" + field);
}

TEST(ScenarioErrors, NanSigmaIsRefused) {
  const std::string text = type_with("sigma = nan");
  const int line = line_of(text, "sigma = nan");
  check_error(text, {"vehicle_types[0].sigma", {line, header_before(text, line)}, "must lie in [0, 1]; got nan"});
}

TEST(ScenarioErrors, InfiniteMinGapIsRefused) {
  const std::string text = type_with("min_gap_m = inf");
  const int line = line_of(text, "min_gap_m = inf");
  check_error(text,
              {"vehicle_types[0].min_gap_m", {line, header_before(text, line)}, "must lie in [0, 1000] m; got inf"});
}

TEST(ScenarioErrors, NanTurnRatioIsRefused) {
  const std::string text = with(kBase, "to = { CE = 0.9, CN = 0.1 }", "to = { CE = nan, CN = 0.1 }");
  const int line = line_of(text, "CE = nan");
  check_error(text, {"turns[0].to.CE", {line, header_before(text, line)}, "fraction must lie in [0, 1]; got nan"});
}

TEST(ScenarioErrors, NanCoordinateIsRefused) {
  const std::string text = with(kBase, "x_m = -300", "x_m = nan");
  const int line = line_of(text, "x_m = nan");
  check_error(text, {"nodes[0].x_m", {line, header_before(text, line)}, "must be a finite coordinate"});
}

TEST(ScenarioErrors, InfiniteSpeedLimitIsRefused) {
  const std::string text = with(kBase, "speed_mps = 13.89", "speed_mps = inf");
  const int line = line_of(text, "speed_mps = inf");
  check_error(text, {"links[0].speed_mps", {line, header_before(text, line)}, "must be positive; got inf"});
}

TEST(ScenarioErrors, NanFlowBeginIsRefused) {
  const std::string text = with(kBase, "probability_per_s = 0.1", "probability_per_s = 0.1\nbegin_s = nan");
  const int line = line_of(text, "begin_s = nan");
  check_error(text, {"flows[0].begin_s", {line, header_before(text, line)}, "must be a number of seconds"});
}

TEST(ScenarioErrors, NanMinGapOfATimeGapSignalIsRefused) {
  const std::string text = with(kBase, "min_gap_s = 3.0", "min_gap_s = nan");
  const int line = line_of(text, "min_gap_s = nan");
  check_error(text,
              {"signals[0].min_gap_s", {line, header_before(text, line)}, "must be positive and finite; got nan"});
}

TEST(ScenarioErrors, HugeLaneCountIsRefused) {
  // 2^32 + 1 lanes once wrapped to 1 lane.
  const std::string text = with(kBase, "id = \"CE\"\nfrom = \"C\"\nto = \"E\"\n",
                                "id = \"CE\"\nfrom = \"C\"\nto = \"E\"\nlanes = 4294967297\n");
  const int line = line_of(text, "lanes = 4294967297");
  check_error(text, {"links[1].lanes", {line, header_before(text, line)}, "is out of range"});
}

// C3: actuated phase durations no controller can run (once: signed overflow, wrong results, exit 0).
TEST(ScenarioErrors, ActuatedPhaseWithHugeMaximumIsRefused) {
  const std::string text = with(kBase, "min_s = 39, max_s = 48", "min_s = 39, max_s = 1e20");
  check_error(text, {"signals[0].phases[0].max_s",
                     {line_of(text, "max_s = 1e20")},
                     "must be a number of seconds in [0, 1e+07]; got 1e+20"});
}

TEST(ScenarioErrors, ActuatedPhaseWithNanMaximumIsRefused) {
  const std::string text = with(kBase, "min_s = 39, max_s = 48", "min_s = 39, max_s = nan");
  check_error(text, {"signals[0].phases[0].max_s", {line_of(text, "max_s = nan")}, "got nan"});
}

TEST(ScenarioErrors, ActuatedPhaseWithInfiniteMinimumIsRefused) {
  const std::string text = with(kBase, "min_s = 30, max_s = 39", "min_s = inf, max_s = 39");
  check_error(text, {"signals[0].phases[2].min_s", {line_of(text, "min_s = inf")}, "got inf"});
}

// H1: speed-factor windows that the re-drawing cannot reach (once: an endless loop).
TEST(ScenarioErrors, SpeedFactorWindowBelowTheMeanIsRefused) {
  const std::string text = type_with("speed_factor_mean = 3\nspeed_factor_max = 2");
  const int line = line_of(text, "speed_factor_mean = 3");
  check_error(
      text,
      {"vehicle_types[0].speed_factor_min", {line, header_before(text, line)}, "drawing a speed factor would not end"});
}

TEST(ScenarioErrors, EmptySpeedFactorWindowIsRefused) {
  const std::string text = type_with("speed_factor_min = 1.0\nspeed_factor_max = 1.0");
  const int line = line_of(text, "speed_factor_min = 1.0");
  check_error(text, {"vehicle_types[0].speed_factor_min", {line, header_before(text, line)}, "holds less than 1e-4"});
}

TEST(SpeedFactorWindow, ReachableOnlyWithEnoughMass) {
  EXPECT_TRUE(speed_factor_reachable(1.0, 0.1, 0.2, 2.0));
  EXPECT_TRUE(speed_factor_reachable(1.0, 0.0, 1.0, 1.0));   // no spread: no re-drawing
  EXPECT_TRUE(speed_factor_reachable(1.0, 0.1, 1.3, 2.0));   // 3 sigma out: 1.3e-3 of the draws
  EXPECT_FALSE(speed_factor_reachable(1.0, 0.1, 1.4, 2.0));  // 4 sigma out: 3.2e-5
  EXPECT_FALSE(speed_factor_reachable(3.0, 0.1, 0.2, 2.0));
  EXPECT_FALSE(speed_factor_reachable(1.0, 0.1, 1.0, 1.0));
  EXPECT_FALSE(speed_factor_reachable(1.0, std::numeric_limits<double>::quiet_NaN(), 0.2, 2.0) &&
               speed_factor_reachable(std::numeric_limits<double>::quiet_NaN(), 0.1, 0.2, 2.0));
}

// --------------------------------------------------------------- empty scenarios, exit codes

TEST(ScenarioErrors, ScenarioWithoutLinksIsRefused) {
  const std::string text = "[scenario]\nname = \"empty\"\n\n[run]\nduration_s = 60\n";
  check_error(text, {"links", {line_of(text, "duration_s = 60"), line_of(text, "[run]")}, "has no links"});
}

TEST(ScenarioErrors, ScenarioWithoutDemandRunsWithAWarning) {
  const std::string text = std::string(kBase).substr(0, std::string(kBase).find("[[flows]]"));
  const Scenario s = load_scenario_text(text, "nodemand.toml");
  const std::vector<ScenarioIssue> w = scenario_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].field, "flows");
  EXPECT_EQ(to_string(w[0]), "nodemand.toml:" + std::to_string(line_of(text, "duration_s = 600")) +
                                 ": flows: the scenario has no demand (no flows, no vehicles): no vehicle will drive");
  const fs::path cli = cli_path();
  if (cli.empty() || !fs::exists(cli)) GTEST_SKIP() << "sasim CLI not found at " << cli;
  TempDir tmp;
  const fs::path file = tmp.path() / "nodemand.toml";
  std::ofstream(file, std::ios::binary) << text;
  const CliResult r = run_cli(file, tmp.path() / "out", "--duration 60");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + file.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no vehicle will drive"), std::string::npos) << r.err;
}

TEST(ScenarioErrors, RunOnAMissingFileExitsWithStatusOne) {
  const fs::path cli = cli_path();
  if (cli.empty() || !fs::exists(cli)) GTEST_SKIP() << "sasim CLI not found at " << cli;
  TempDir tmp;
  const CliResult r = run_cli(tmp.path() / "missing.toml", tmp.path() / "out");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // CLI11's own code for a failed check is 105
  EXPECT_NE(r.err.find("missing.toml"), std::string::npos) << r.err;
  EXPECT_TRUE(empty_or_missing(tmp.path() / "out"));
}

// Found by the mutation campaign: a flow headway far below the step queued vehicles without end.
TEST(ScenarioErrors, SubSecondFlowPeriodIsRefused) {
  const std::string text = with(kBase, "probability_per_s = 0.1\n[[flows]]", "period_s = 1e-9\n[[flows]]");
  const int line = line_of(text, "period_s = 1e-9");
  check_error(text, {"flows[0].period_s", {line, header_before(text, line)}, "must be at least 0.1 s; got 1e-09"});
}

// Found by the campaign under UBSan: speed / decel beyond an int in SUMO's brake gap.
TEST(ScenarioErrors, TinyDecelerationIsRefused) {
  const std::string text = type_with("decel_mps2 = 1e-9");
  const int line = line_of(text, "decel_mps2 = 1e-9");
  check_error(text, {"vehicle_types[0].decel_mps2", {line, header_before(text, line)}, "must be at least 0.01"});
}

}  // namespace
}  // namespace sasim::sim::io
