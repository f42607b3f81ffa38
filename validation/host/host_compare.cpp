#include "host_compare.h"

#include <cmath>
#include <limits>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/io/results.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;
using sim::io::fixed;

/// cells.csv as rows of named fields (the writer quotes nothing, so a split on commas is exact).
std::vector<std::map<std::string, std::string>> read_cells(const fs::path& dir) {
  std::ifstream in(dir / "cells.csv");
  if (!in) throw std::runtime_error("no cells.csv in " + dir.string());
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double field(const std::map<std::string, std::string>& row, const std::string& key) {
  auto it = row.find(key);
  if (it == row.end()) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(it->second.c_str(), nullptr);
}

/// A figure's mean and 95 % half-width: `<col>_mean` / `<col>_ci`, or `<col>` without an interval.
std::pair<double, double> figure(const std::map<std::string, std::string>& row, const std::string& col) {
  if (row.count(col + "_mean")) return {field(row, col + "_mean"), field(row, col + "_ci")};
  return {field(row, col), std::numeric_limits<double>::quiet_NaN()};
}

std::string cell_key(const std::map<std::string, std::string>& r) {
  return r.at("demand_per_s") + "|" + r.at("penetration") + "|" + r.at("acceleration") + "|" + r.at("predictor") + "|" +
         r.at("signal");
}

/// A number from host.json by key (the file is flat enough for a textual lookup).
std::string json_value(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string pat = "\"" + key + "\": ";
  const std::size_t at = text.find(pat);
  if (at == std::string::npos) return {};
  std::size_t end = at + pat.size();
  while (end < text.size() && text[end] != ',' && text[end] != '}' && text[end] != '\n') ++end;
  std::string v = text.substr(at + pat.size(), end - at - pat.size());
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

std::string num(double x, int digits) { return std::isfinite(x) ? fixed(x, digits) : std::string("–"); }

std::string demand_name(double d) {
  if (d < 0) return "network's";
  if (std::abs(d - 1.0 / 40) < 1e-6) return "low (1/40)";
  if (std::abs(d - 0.1) < 1e-6) return "medium (1/10)";
  if (std::abs(d - 1.0 / 3) < 1e-4) return "high (1/3)";
  return fixed(d, 4) + " veh/s";
}

}  // namespace

std::vector<Tolerance> default_tolerances() {
  return {
      {"accuracy_pct", "PASS/WAIT accuracy", 3.0, "%", true, false},
      {"mismatch_accuracy_pct", "paper-style accuracy (1 - mismatches / equipped crossings)", 3.0, "%", true, false},
      {"mismatches", "mismatches per replication", -1.0, "", true, false},
      {"equipped_crossing", "equipped vehicles crossing in both twins", -1.0, "", true, false},
      {"fuel_saving_equipped_pct", "fuel saving of equipped vehicles", 5.0, "%", true, false},
      {"fuel_saving_ordinary_pct", "fuel saving of ordinary vehicles", 5.0, "%", true, false},
      {"pog_pct", "percent on green, SAS twin", 5.0, "%", true, false},
      {"pog_off_pct", "percent on green, no-SAS twin", 5.0, "%", false, true},
      {"mean_green_s", "mean actuated green, SAS twin", 1.0, "s", true, false},
      {"mean_green_off_s", "mean actuated green, no-SAS twin", 1.0, "s", false, true},
  };
}

std::vector<Comparison> compare_hosts(const fs::path& native_dir, const fs::path& sumo_dir,
                                      const std::vector<Tolerance>& tolerances) {
  const auto native = read_cells(native_dir);
  const auto sumo = read_cells(sumo_dir);
  std::map<std::string, const std::map<std::string, std::string>*> sumo_by_key;
  for (const auto& r : sumo) sumo_by_key[cell_key(r)] = &r;
  std::vector<Comparison> out;
  for (const Tolerance& t : tolerances) {
    std::set<std::string> seen_no_sas;
    for (const auto& n : native) {
      auto s = sumo_by_key.find(cell_key(n));
      if (s == sumo_by_key.end()) continue;
      const double pen = field(n, "penetration");
      if (t.sas_only && !(pen > 0)) continue;
      if (t.column == "fuel_saving_ordinary_pct" && pen >= 1) continue;
      // The no-SAS twin does not depend on penetration or predictor.
      if (t.no_sas_twin &&
          !seen_no_sas.insert(n.at("demand_per_s") + "|" + n.at("acceleration") + "|" + n.at("signal")).second)
        continue;
      if (!n.count(t.column + "_mean") && !n.count(t.column)) continue;
      Comparison c;
      c.demand_per_s = field(n, "demand_per_s");
      c.penetration = pen;
      c.acceleration = n.at("acceleration");
      c.predictor = n.at("predictor");
      c.signal = n.at("signal");
      c.tolerance = t;
      std::tie(c.native, c.native_ci) = figure(n, t.column);
      std::tie(c.sumo, c.sumo_ci) = figure(*s->second, t.column);
      const double d = std::abs(c.sumo - c.native);
      const bool both_missing = !std::isfinite(c.native) && !std::isfinite(c.sumo);
      c.within = both_missing || (std::isfinite(d) && d <= t.max_abs_diff + 1e-9);
      const double ci_n = std::isfinite(c.native_ci) ? c.native_ci : 0.0,
                   ci_s = std::isfinite(c.sumo_ci) ? c.sumo_ci : 0.0;
      const bool have_ci = std::isfinite(c.native_ci) || std::isfinite(c.sumo_ci);
      c.resolved = have_ci && std::isfinite(d) && d > std::sqrt(ci_n * ci_n + ci_s * ci_s);
      out.push_back(c);
    }
  }
  return out;
}

void write_host_report(const std::vector<Comparison>& rows, const fs::path& native_dir, const fs::path& sumo_dir,
                       const std::string& notes_md, const fs::path& out) {
  std::ostringstream os;
  const std::string study = json_value(sumo_dir / "host.json", "study");
  const std::string reps_n = json_value(native_dir / "host.json", "replications");
  const std::string reps_s = json_value(sumo_dir / "host.json", "replications");
  os << "# The same algorithms on two hosts: sasim and SUMO 1.15\n\n"
     << "Study " << (study.empty() ? std::string("(unnamed)") : study) << ", run once on sasim's own simulator (`"
     << native_dir.filename().string() << "`) and once in SUMO through libsumo (`" << sumo_dir.filename().string()
     << "`, `validation/host`). Both hosts run the same controller (`sim::make_controller`, the paper's time-gap "
        "rule), "
        "Algorithm A and the speed advisory (`sas::CorridorAdvisory`), and the measures come from the same "
        "`study::compare`; only the traffic differs: SUMO's Krauss model with SUMO's random numbers against sasim's "
        "re-implementation with keyed ones. The hosts therefore agree in distribution, not run by run, and each figure "
        "is a mean over replications with its 95 % half-width.\n\n";
  os << "| | sasim | SUMO |\n|---|---|---|\n"
     << "| replications per cell | " << (reps_n.empty() ? "–" : reps_n) << " | " << (reps_s.empty() ? "–" : reps_s)
     << " |\n"
     << "| wall time of the study | "
     << (json_value(native_dir / "host.json", "wall_s").empty() ? "–"
                                                                : json_value(native_dir / "host.json", "wall_s") + " s")
     << " on "
     << (json_value(native_dir / "host.json", "workers").empty() ? "?"
                                                                 : json_value(native_dir / "host.json", "workers"))
     << " thread(s) | "
     << (json_value(sumo_dir / "host.json", "wall_s").empty() ? "–"
                                                              : json_value(sumo_dir / "host.json", "wall_s") + " s")
     << " in 1 process (" << json_value(sumo_dir / "host.json", "runs") << " SUMO runs) |\n\n";
  {
    const fs::path hj = sumo_dir / "host.json";
    auto v = [&](const char* k) {
      const std::string x = json_value(hj, k);
      return x.empty() ? std::string("–") : x;
    };
    os << "SUMO diagnostics, summed over all runs: " << v("steps") << " steps, " << v("inserted")
       << " vehicles inserted, " << v("crossings") << " signalised stop-line crossings of which " << v("red_crossings")
       << " on red, " << v("state_mismatches") << " steps where SUMO showed another state than the controller set, "
       << v("commands") << " speed commands to " << v("commanded_vehicles") << " vehicles (" << v("releases")
       << " releases), " << v("collisions") << " collision reports, " << v("teleports") << " teleports, "
       << v("emergency_stops") << " emergency stops.\n\n";
  }
  // Tolerances, then one table per figure.
  os << "## Tolerances\n\nA figure agrees when the two hosts' means differ by at most:\n\n";
  std::vector<Tolerance> order;
  for (const Comparison& c : rows) {
    bool have = false;
    for (const Tolerance& t : order) have = have || t.column == c.tolerance.column;
    if (!have) order.push_back(c.tolerance);
  }
  for (const Tolerance& t : order)
    if (t.max_abs_diff >= 0)
      os << "- " << t.label << ": " << num(t.max_abs_diff, 1) << (t.unit == "%" ? " percentage points" : " " + t.unit)
         << "\n";
  os << "\n*Resolved* marks a difference larger than the two 95 % half-widths combined (root of the sum of squares), "
        "i.e. one the replications do not explain as noise.\n\n";
  std::int64_t judged = 0, agree = 0;
  std::ostringstream tables;
  for (const Tolerance& t : order) {
    tables << "### " << t.label
           << (t.max_abs_diff >= 0
                   ? " (tolerance " + num(t.max_abs_diff, 1) + " " + (t.unit == "%" ? "points" : t.unit) + ")"
                   : "")
           << "\n\n| demand | SAS % | acceleration | predictor | signal | sasim | SUMO | SUMO - sasim | verdict |\n"
              "|---|---|---|---|---|---|---|---|---|\n";
    for (const Comparison& c : rows) {
      if (c.tolerance.column != t.column) continue;
      const int digits = 1;
      std::string verdict = "–";
      if (t.max_abs_diff >= 0) {
        ++judged;
        agree += c.within;
        const bool have_ci = std::isfinite(c.native_ci) || std::isfinite(c.sumo_ci);
        verdict = c.within     ? "agrees"
                  : !have_ci   ? "**differs**"
                  : c.resolved ? "**differs** (resolved)"
                               : "**differs** (within noise)";
      }
      // Figures kept as one mean per replication set (mean greens) have no interval to show.
      auto with_ci = [&](double mean, double ci) {
        return num(mean, digits) + (std::isfinite(ci) ? " ± " + num(ci, digits) : "");
      };
      tables << "| " << demand_name(c.demand_per_s) << " | "
             << (t.no_sas_twin ? std::string("–") : fixed(100 * c.penetration, 0)) << " | " << c.acceleration << " | "
             << c.predictor << " | " << c.signal << " | " << with_ci(c.native, c.native_ci) << " | "
             << with_ci(c.sumo, c.sumo_ci) << " | " << num(c.sumo - c.native, digits) << " | " << verdict << " |\n";
    }
    tables << "\n";
  }
  os << "## Verdict\n\n"
     << agree << " of " << judged << " judged figures agree within tolerance.\n\n## Side by side\n\n"
     << tables.str();
  if (!notes_md.empty()) os << notes_md << (notes_md.back() == '\n' ? "" : "\n");
  std::ofstream f(out);
  if (!f) throw std::runtime_error("cannot write " + out.string());
  f << os.str();
  if (!f) throw std::runtime_error("writing " + out.string() + " failed");
}

}  // namespace sasim::validation
