// Study outputs: CSV tables, summary.json and report.md (the paper's tables beside ours), then
// the figures drawn by tools/plot/plot_study.py.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "sim/io/results.h"
#include "study/study.h"

namespace sasim::study {
namespace {

using sim::io::fixed;

std::string num(double x, int digits) { return std::isfinite(x) ? fixed(x, digits) : std::string("nan"); }

std::string demand_name(double d) {
  if (d < 0) return "as in the network";
  if (std::abs(d - 1.0 / 40) < 1e-6) return "low (1/40)";
  if (std::abs(d - 0.1) < 1e-6) return "medium (1/10)";
  if (std::abs(d - 1.0 / 3) < 1e-4) return "high (1/3)";
  return fixed(d, 4) + " veh/s";
}

std::string pct(double share) { return fixed(100.0 * share, 0) + " %"; }

/// Aggregates of one (cell, signal) over replications.
struct Agg {
  MeanCi equipped, mismatches, false_pass, accuracy, mm_accuracy, fuel_adv, fuel_e, fuel_o, mae_a, mae_b08, mae_b01, mae_oracle, pog, pog_off, tt_e, tt_o;
  double omit = 0, gap = 0, max = 0, omit_off = 0, gap_off = 0, max_off = 0;
  double green = 0, green_off = 0;
  std::int64_t labelled = 0;
};

double mae(const std::vector<double>& e) {
  if (e.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : e) s += std::abs(x);
  return s / static_cast<double>(e.size());
}

Agg aggregate(const std::vector<TwinMeasures>& reps, std::size_t signal) {
  Agg a;
  std::vector<double> eq, mm, fp, acc, mmacc, fadv, fe, fo, ma, mb8, mb1, mo, pg, pgo, te, to;
  std::int64_t n = 0, omit = 0, gap = 0, mx = 0, n_off = 0, omit_off = 0, gap_off = 0, mx_off = 0;
  double green = 0, green_off = 0;
  for (const TwinMeasures& m : reps) {
    const SignalMeasures& s = m.signals.at(signal);
    eq.push_back(static_cast<double>(s.equipped_crossing));
    mm.push_back(static_cast<double>(s.mismatches));
    fp.push_back(static_cast<double>(s.false_pass));
    acc.push_back(100.0 * s.accuracy);
    mmacc.push_back(100.0 * s.mismatch_accuracy);
    fadv.push_back(TwinMeasures::saving_pct(m.fuel_advised_sas_g, m.fuel_advised_off_g));
    fe.push_back(TwinMeasures::saving_pct(m.fuel_equipped_sas_g, m.fuel_equipped_off_g));
    fo.push_back(TwinMeasures::saving_pct(m.fuel_ordinary_sas_g, m.fuel_ordinary_off_g));
    te.push_back(m.equipped ? m.tt_equipped_sas_s - m.tt_equipped_off_s : std::numeric_limits<double>::quiet_NaN());
    to.push_back(m.ordinary ? m.tt_ordinary_sas_s - m.tt_ordinary_off_s : std::numeric_limits<double>::quiet_NaN());
    ma.push_back(mae(s.err_a_s));
    mb8.push_back(mae(s.err_b08_s));
    mb1.push_back(mae(s.err_b01_s));
    mo.push_back(mae(s.err_oracle_s));
    double p = 0, po = 0;
    for (double x : s.pog) p += x;
    for (double x : s.pog_off) po += x;
    pg.push_back(s.pog.empty() ? std::numeric_limits<double>::quiet_NaN() : p / static_cast<double>(s.pog.size()));
    pgo.push_back(s.pog_off.empty() ? std::numeric_limits<double>::quiet_NaN() : po / static_cast<double>(s.pog_off.size()));
    n += s.greens;
    omit += s.omit;
    gap += s.gap_out;
    mx += s.max_out;
    n_off += s.greens_off;
    omit_off += s.omit_off;
    gap_off += s.gap_out_off;
    mx_off += s.max_out_off;
    green += s.mean_green_s;
    green_off += s.mean_green_off_s;
    a.labelled += s.labelled;
  }
  a.equipped = mean_ci(eq);
  a.mismatches = mean_ci(mm);
  a.false_pass = mean_ci(fp);
  a.accuracy = mean_ci(acc);
  a.mm_accuracy = mean_ci(mmacc);
  a.fuel_adv = mean_ci(fadv);
  a.fuel_e = mean_ci(fe);
  a.fuel_o = mean_ci(fo);
  a.tt_e = mean_ci(te);
  a.tt_o = mean_ci(to);
  a.mae_a = mean_ci(ma);
  a.mae_b08 = mean_ci(mb8);
  a.mae_b01 = mean_ci(mb1);
  a.mae_oracle = mean_ci(mo);
  a.pog = mean_ci(pg);
  a.pog_off = mean_ci(pgo);
  auto share = [](std::int64_t k, std::int64_t total) { return total ? static_cast<double>(k) / static_cast<double>(total) : 0.0; };
  a.omit = share(omit, n);
  a.gap = share(gap, n);
  a.max = share(mx, n);
  a.omit_off = share(omit_off, n_off);
  a.gap_off = share(gap_off, n_off);
  a.max_off = share(mx_off, n_off);
  a.green = reps.empty() ? 0 : green / static_cast<double>(reps.size());
  a.green_off = reps.empty() ? 0 : green_off / static_cast<double>(reps.size());
  return a;
}

std::string ci(const MeanCi& m, int digits) {
  if (!std::isfinite(m.mean)) return "–";
  return fixed(m.mean, digits) + " ± " + fixed(m.half_width, digits);
}

double demand_of(const StudyResult& r, const Cell& c) { return r.spec.demand_per_s.empty() ? -1.0 : r.spec.demand_per_s[c.demand]; }

/// The first columns of a table row about a cell: demand, SAS share, acceleration, predictor.
std::string cell_row_start(const StudyResult& r, const Cell& cell) {
  return "| " + demand_name(demand_of(r, cell)) + " | " + pct(r.spec.penetration[cell.penetration]) + " | " +
         to_string(r.spec.acceleration[cell.accel]) + " | " + r.spec.predictor_names[cell.predictor] + " |";
}

/// Index of a paper row/column matching a value, or -1.
int match(const std::vector<double>& v, double x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i] - x) < 1e-4) return static_cast<int>(i);
  return -1;
}

void write_cells(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  os << "cell,demand_per_s,penetration,acceleration,predictor,signal,replications,equipped_crossing_mean,equipped_crossing_ci,"
        "mismatches_mean,mismatches_ci,false_pass_mean,false_pass_ci,accuracy_pct_mean,accuracy_pct_ci,"
        "fuel_saving_equipped_pct_mean,fuel_saving_equipped_pct_ci,fuel_saving_ordinary_pct_mean,fuel_saving_ordinary_pct_ci,"
        "mae_a_s_mean,mae_a_s_ci,mae_b08_s_mean,mae_b08_s_ci,mae_b01_s_mean,mae_b01_s_ci,mae_oracle_s_mean,mae_oracle_s_ci,"
        "omit_share_pct,gap_out_share_pct,max_out_share_pct,omit_share_off_pct,gap_out_share_off_pct,max_out_share_off_pct,"
        "pog_pct_mean,pog_pct_ci,pog_off_pct_mean,pog_off_pct_ci,mean_green_s,mean_green_off_s,"
        "travel_time_change_equipped_s_mean,travel_time_change_ordinary_s_mean,mismatch_accuracy_pct_mean,"
        "mismatch_accuracy_pct_ci,fuel_saving_advised_pct_mean,fuel_saving_advised_pct_ci\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      auto mc = [&](const MeanCi& m, int d) { return num(m.mean, d) + "," + num(m.half_width, d); };
      os << c << ',' << num(demand_of(r, cell), 6) << ',' << num(r.spec.penetration[cell.penetration], 2) << ','
         << to_string(r.spec.acceleration[cell.accel]) << ',' << r.spec.predictor_names[cell.predictor] << ',' << r.signals[s]
         << ',' << r.spec.replications << ',' << mc(a.equipped, 2) << ',' << mc(a.mismatches, 2) << ',' << mc(a.false_pass, 2)
         << ',' << mc(a.accuracy, 2) << ',' << mc(a.fuel_e, 2) << ',' << mc(a.fuel_o, 2) << ',' << mc(a.mae_a, 3) << ','
         << mc(a.mae_b08, 3) << ',' << mc(a.mae_b01, 3) << ',' << mc(a.mae_oracle, 3) << ',' << num(100 * a.omit, 2) << ','
         << num(100 * a.gap, 2) << ',' << num(100 * a.max, 2) << ',' << num(100 * a.omit_off, 2) << ',' << num(100 * a.gap_off, 2)
         << ',' << num(100 * a.max_off, 2) << ',' << mc(a.pog, 2) << ',' << mc(a.pog_off, 2) << ',' << num(a.green, 3) << ','
         << num(a.green_off, 3) << ',' << num(a.tt_e.mean, 2) << ',' << num(a.tt_o.mean, 2) << ',' << mc(a.mm_accuracy, 3) << ','
         << mc(a.fuel_adv, 2) << '\n';
    }
  }
}

void write_replications(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,equipped_crossing,mismatches,earlier,labelled,correct,false_pass,false_wait,accuracy_pct,"
        "equipped_trips,ordinary_trips,fuel_equipped_sas_g,fuel_equipped_off_g,fuel_ordinary_sas_g,fuel_ordinary_off_g,"
        "greens,omit,gap_out,max_out,greens_off,omit_off,gap_out_off,max_out_off,replans\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k) {
      const TwinMeasures& m = r.measures[c][k];
      for (const SignalMeasures& s : m.signals)
        os << c << ',' << k << ',' << s.signal << ',' << s.equipped_crossing << ',' << s.mismatches << ',' << s.earlier << ','
           << s.labelled << ',' << s.correct << ',' << s.false_pass << ',' << s.false_wait << ',' << num(100 * s.accuracy, 3)
           << ',' << m.equipped << ',' << m.ordinary << ',' << num(m.fuel_equipped_sas_g, 3) << ','
           << num(m.fuel_equipped_off_g, 3) << ',' << num(m.fuel_ordinary_sas_g, 3) << ',' << num(m.fuel_ordinary_off_g, 3) << ','
           << s.greens << ',' << s.omit << ',' << s.gap_out << ',' << s.max_out << ',' << s.greens_off << ',' << s.omit_off << ','
           << s.gap_out_off << ',' << s.max_out_off << ',' << m.replans << '\n';
    }
}

void write_green_errors(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,green,err_a_s,err_b08_s,err_b01_s,err_oracle_s\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k)
      for (const SignalMeasures& s : r.measures[c][k].signals)
        for (std::size_t g = 0; g < s.err_a_s.size(); ++g)
          os << c << ',' << k << ',' << s.signal << ',' << g << ',' << num(s.err_a_s[g], 3) << ',' << num(s.err_b08_s[g], 3)
             << ',' << num(s.err_b01_s[g], 3) << ',' << (g < s.err_oracle_s.size() ? num(s.err_oracle_s[g], 3) : "nan") << '\n';
}

void write_pog(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,twin,green,pog_pct\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k)
      for (const SignalMeasures& s : r.measures[c][k].signals) {
        for (std::size_t g = 0; g < s.pog.size(); ++g) os << c << ',' << k << ',' << s.signal << ",sas," << g << ',' << num(s.pog[g], 2) << '\n';
        for (std::size_t g = 0; g < s.pog_off.size(); ++g)
          os << c << ',' << k << ',' << s.signal << ",off," << g << ',' << num(s.pog_off[g], 2) << '\n';
      }
}

void write_summary(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  os << "{\n  \"study\": \"" << r.spec.name << "\",\n  \"network\": \"" << r.network.name << "\",\n  \"replications\": "
     << r.spec.replications << ",\n  \"seed\": " << r.spec.seed << ",\n  \"signals\": [";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << (s ? ", " : "") << '"' << r.signals[s] << '"';
  os << "],\n  \"cells\": [";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    os << (c ? "," : "") << "\n    {\"cell\": " << c << ", \"demand_per_s\": " << num(demand_of(r, cell), 6)
       << ", \"penetration\": " << num(r.spec.penetration[cell.penetration], 2) << ", \"acceleration\": \""
       << to_string(r.spec.acceleration[cell.accel]) << "\", \"predictor\": \"" << r.spec.predictor_names[cell.predictor]
       << "\", \"signals\": [";
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      auto j = [](const MeanCi& m, int d) {
        return std::isfinite(m.mean) ? "{\"mean\": " + fixed(m.mean, d) + ", \"ci95\": " + fixed(m.half_width, d) + "}"
                                     : std::string("null");
      };
      os << (s ? ", " : "") << "{\"signal\": \"" << r.signals[s] << "\", \"equipped_crossing\": " << j(a.equipped, 2)
         << ", \"mismatches\": " << j(a.mismatches, 2) << ", \"false_pass\": " << j(a.false_pass, 2)
         << ", \"accuracy_pct\": " << j(a.accuracy, 2) << ", \"mismatch_accuracy_pct\": " << j(a.mm_accuracy, 3)
         << ", \"fuel_saving_advised_pct\": " << j(a.fuel_adv, 2) << ", \"fuel_saving_equipped_pct\": " << j(a.fuel_e, 2)
         << ", \"fuel_saving_ordinary_pct\": " << j(a.fuel_o, 2) << ", \"green_mae_s\": {\"A\": " << j(a.mae_a, 3)
         << ", \"B0.8\": " << j(a.mae_b08, 3) << ", \"B0.1\": " << j(a.mae_b01, 3) << ", \"oracle\": " << j(a.mae_oracle, 3)
         << "}, \"termination_pct\": {\"omit\": " << fixed(100 * a.omit, 2) << ", \"gap_out\": " << fixed(100 * a.gap, 2)
         << ", \"max_out\": " << fixed(100 * a.max, 2) << "}, \"pog_pct\": " << j(a.pog, 2) << ", \"pog_off_pct\": " << j(a.pog_off, 2)
         << "}";
    }
    os << "]}";
  }
  os << "\n  ]\n}\n";
}

/// The complex-network layout: per intersection in the paper's numbering, the Table III
/// accuracies beside ours, green-length errors of A and B, fuel savings by demand level, phase
/// termination and POG.
void write_intersections(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  const StudySpec& sp = r.spec;
  const PaperReference& pr = sp.paper;
  auto predictor = [&](const std::string& name) -> int {
    for (std::size_t k = 0; k < sp.predictor_names.size(); ++k)
      if (sp.predictor_names[k] == name) return static_cast<int>(k);
    return -1;
  };
  auto accel_index = [&](AccelScenario a) -> int {
    for (std::size_t k = 0; k < sp.acceleration.size(); ++k)
      if (sp.acceleration[k] == a) return static_cast<int>(k);
    return -1;
  };
  auto pen_index = [&](double p) -> int { return match(sp.penetration, p); };
  auto cell_of = [&](int pen, int acc, int pred) -> int {
    for (std::size_t c = 0; c < r.cells.size(); ++c)
      if (r.cells[c].demand == 0 && static_cast<int>(r.cells[c].penetration) == pen && static_cast<int>(r.cells[c].accel) == acc &&
          static_cast<int>(r.cells[c].predictor) == pred)
        return static_cast<int>(c);
    return -1;
  };
  auto served_index = [&](const std::string& id) -> int {
    for (std::size_t s = 0; s < r.signals.size(); ++s)
      if (r.signals[s] == id) return static_cast<int>(s);
    return -1;
  };
  // Rows: the paper's intersections in order, then served signals the paper does not number.
  struct Row {
    std::string label, level;
    int paper = -1, signal = -1;
  };
  std::vector<Row> rows;
  for (std::size_t k = 0; k < pr.intersections.size(); ++k)
    rows.push_back({std::to_string(k + 1), k < pr.demand_level.size() ? pr.demand_level[k] : "", static_cast<int>(k), served_index(pr.intersections[k])});
  for (std::size_t s = 0; s < r.signals.size(); ++s)
    if (std::find(pr.intersections.begin(), pr.intersections.end(), r.signals[s]) == pr.intersections.end())
      rows.push_back({"–", "", -1, static_cast<int>(s)});
  auto name = [&](const Row& row) { return row.signal >= 0 ? "`" + r.signals[static_cast<std::size_t>(row.signal)] + "`" : std::string("(not served)"); };
  const int a_pred = predictor("A");

  os << "## Per intersection (paper Table III layout)\n\nIntersections in the paper's numbering; *level* is the paper's row "
        "colour (free, moderate, congested traffic). PASS accuracy with Algorithm A advising: *ours* is the paper's measure, "
        "1 − mismatches / equipped crossings, mean ± 95 % CI over replications; *labels* the strict per-label accuracy.\n\n"
        "| # | signal | level | acceleration |";
  for (double p : pr.table3_penetration) os << " paper " << pct(p) << " | ours " << pct(p) << " | labels " << pct(p) << " |";
  os << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < pr.table3_penetration.size(); ++i) os << "---|---|---|";
  os << "\n";
  std::vector<double> ours_all, paper_all;
  std::map<std::string, std::vector<double>> ours_level, paper_level;
  for (const Row& row : rows) {
    for (std::size_t ai = 0; ai < pr.table3_acceleration.size(); ++ai) {
      const int acc = accel_index(pr.table3_acceleration[ai]);
      if (acc < 0) continue;
      os << "| " << row.label << " | " << name(row) << " | " << (row.level.empty() ? "–" : row.level) << " | " << to_string(pr.table3_acceleration[ai]) << " |";
      for (std::size_t pi = 0; pi < pr.table3_penetration.size(); ++pi) {
        const int c = cell_of(pen_index(pr.table3_penetration[pi]), acc, a_pred);
        const bool have_paper = row.paper >= 0 && static_cast<std::size_t>(row.paper) < pr.table3_pct.size();
        const double paper = have_paper ? pr.table3_pct[static_cast<std::size_t>(row.paper)][ai][pi] : std::numeric_limits<double>::quiet_NaN();
        os << ' ' << (have_paper ? fixed(paper, 1) : std::string("–")) << " |";
        if (c < 0 || row.signal < 0) {
          os << " – | – |";
          continue;
        }
        const Agg& a = aggs[static_cast<std::size_t>(c)][static_cast<std::size_t>(row.signal)];
        os << ' ' << ci(a.mm_accuracy, 1) << " | " << ci(a.accuracy, 1) << " |";
        if (have_paper && std::isfinite(a.mm_accuracy.mean)) {
          ours_all.push_back(a.mm_accuracy.mean);
          paper_all.push_back(paper);
          ours_level[row.level].push_back(a.mm_accuracy.mean);
          paper_level[row.level].push_back(paper);
        }
      }
      os << "\n";
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double t = 0;
    for (double x : v) t += x;
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : t / static_cast<double>(v.size());
  };
  auto worst = [](const std::vector<double>& v) { return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::min_element(v.begin(), v.end()); };
  os << "\nOver the paper's nine intersections and the cells above: ours worst " << num(worst(ours_all), 1) << " %, mean "
     << num(mean(ours_all), 1) << " %; the paper worst " << num(worst(paper_all), 1) << " %, mean " << num(mean(paper_all), 1) << " %.";
  for (const char* level : {"low", "medium", "high"})
    if (ours_level.count(level))
      os << " " << level << " demand: ours " << num(mean(ours_level[level]), 1) << " %, paper " << num(mean(paper_level[level]), 1) << " %.";
  os << "\n\n";

  // Green-length errors: MAE per acceleration scenario at the highest penetration, and histograms.
  const int top = static_cast<int>(sp.penetration.size()) - 1;
  os << "### Green-length error, Algorithm A against Algorithm B\n\nMean absolute error (s) of the predicted phase-0 green, "
        "predicted minus actual, SAS " << pct(sp.penetration[static_cast<std::size_t>(top)]) << " with Algorithm A advising (B's "
        "predictions are made alongside in the same runs).\n\n| # | signal |";
  for (const AccelScenario a : sp.acceleration) os << " A " << to_string(a) << " | B η=0.8 | B η=0.1 |";
  os << "\n|---|---|";
  for (std::size_t i = 0; i < sp.acceleration.size(); ++i) os << "---|---|---|";
  os << "\n";
  for (const Row& row : rows) {
    if (row.signal < 0) continue;
    os << "| " << row.label << " | " << name(row) << " |";
    for (std::size_t acc = 0; acc < sp.acceleration.size(); ++acc) {
      const int c = cell_of(top, static_cast<int>(acc), a_pred);
      if (c < 0) {
        os << " – | – | – |";
        continue;
      }
      const Agg& a = aggs[static_cast<std::size_t>(c)][static_cast<std::size_t>(row.signal)];
      os << ' ' << ci(a.mae_a, 2) << " | " << ci(a.mae_b08, 2) << " | " << ci(a.mae_b01, 2) << " |";
    }
    os << "\n";
  }
  const std::vector<double> edges{-10, -6, -3, 3, 6, 10};
  os << "\nError histograms (share of greens, %, all acceleration scenarios pooled, same cells): bins of predicted minus "
        "actual in s.\n\n| # | method | ≤ −10 | (−10, −6] | (−6, −3] | (−3, 3) | [3, 6) | [6, 10) | ≥ 10 | greens |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    if (row.signal < 0) continue;
    for (int method = 0; method < 3; ++method) {
      std::vector<double> bins(edges.size() + 1, 0.0);
      double n = 0;
      for (std::size_t acc = 0; acc < sp.acceleration.size(); ++acc) {
        const int c = cell_of(top, static_cast<int>(acc), a_pred);
        if (c < 0) continue;
        for (const TwinMeasures& m : r.measures[static_cast<std::size_t>(c)]) {
          const SignalMeasures& sm = m.signals.at(static_cast<std::size_t>(row.signal));
          const std::vector<double>& e = method == 0 ? sm.err_a_s : method == 1 ? sm.err_b08_s : sm.err_b01_s;
          for (double x : e) {
            if (!std::isfinite(x)) continue;
            std::size_t b = 0;
            while (b < edges.size() && (b < 3 ? x > edges[b] : x >= edges[b])) ++b;
            bins[b] += 1;
            n += 1;
          }
        }
      }
      os << "| " << row.label << " | " << (method == 0 ? "A" : method == 1 ? "B η=0.8" : "B η=0.1") << " |";
      for (double b : bins) os << ' ' << (n > 0 ? fixed(100.0 * b / n, 1) : std::string("–")) << " |";
      os << ' ' << fixed(n, 0) << " |\n";
    }
  }

  // Fuel by demand level.
  os << "\n### Fuel savings by demand level, Algorithm A against Algorithm B\n\nEquipped vehicles that crossed the "
        "intersection and finished in both twins, whole-trip HBEFA3 fuel, saving 100 (1 − SAS twin / no-SAS twin) %, mean ± "
        "95 % CI over replications and acceleration scenarios. Trips cross several intersections, so the columns of one "
        "row share vehicles.\n\n| level | # | signal |";
  std::vector<int> preds;
  for (const char* n : {"A", "B0.8", "B0.1", "oracle"})
    if (predictor(n) >= 0) preds.push_back(predictor(n));
  std::vector<int> pens;
  for (std::size_t p = 0; p < sp.penetration.size(); ++p)
    if (sp.penetration[p] > 0) pens.push_back(static_cast<int>(p));
  for (int p : pens)
    for (int k : preds) os << ' ' << sp.predictor_names[static_cast<std::size_t>(k)] << ' ' << pct(sp.penetration[static_cast<std::size_t>(p)]) << " |";
  os << "\n|---|---|---|";
  for (std::size_t i = 0; i < pens.size() * preds.size(); ++i) os << "---|";
  os << "\n";
  auto saving = [&](int signal, int pen, int pred) {
    std::vector<double> v;
    for (std::size_t acc = 0; acc < sp.acceleration.size(); ++acc) {
      const int c = cell_of(pen, static_cast<int>(acc), pred);
      if (c < 0) continue;
      for (const auto& rep : r.crossing_fuel_g[static_cast<std::size_t>(c)]) {
        if (rep.empty()) continue;
        const auto& f = rep[static_cast<std::size_t>(signal)];
        v.push_back(TwinMeasures::saving_pct(f[0], f[1]));
      }
    }
    return mean_ci(v);
  };
  for (const char* level : {"low", "medium", "high", ""}) {
    for (const Row& row : rows) {
      if (row.level != level || row.signal < 0) continue;
      os << "| " << (row.level.empty() ? "–" : row.level) << " | " << row.label << " | " << name(row) << " |";
      for (int p : pens)
        for (int k : preds) os << ' ' << ci(saving(row.signal, p, k), 1) << " |";
      os << "\n";
    }
  }
  os << "\nPaper (Fig. comFuel): Algorithm A saves more than B on average, B with η = 0.1 much less, B with η = 0.8 "
        "similar to A; up to 29 / 18 / 7 % at low / medium / high demand.\n";

  // Termination and POG.
  const int fixed_acc = accel_index(AccelScenario::fixed) >= 0 ? accel_index(AccelScenario::fixed) : 0;
  os << "\n### Phase termination and percent on green\n\nPhase 0 (the predicted green) of each intersection, acceleration `"
     << to_string(sp.acceleration[static_cast<std::size_t>(fixed_acc)]) << "`, Algorithm A: termination shares and mean green "
        "without SAS; POG (share of undelayed stop-line arrivals inside the green, mean over cycles) by SAS penetration.\n\n"
        "| # | signal | omit % | gap-out % | max-out % | mean green s |";
  for (double p : sp.penetration) os << " POG " << pct(p) << " |";
  os << "\n|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < sp.penetration.size(); ++i) os << "---|";
  os << "\n";
  for (const Row& row : rows) {
    if (row.signal < 0) continue;
    const int c0 = cell_of(0, fixed_acc, a_pred);
    if (c0 < 0) continue;
    const Agg& a = aggs[static_cast<std::size_t>(c0)][static_cast<std::size_t>(row.signal)];
    os << "| " << row.label << " | " << name(row) << " | " << fixed(100 * a.omit_off, 1) << " | " << fixed(100 * a.gap_off, 1) << " | "
       << fixed(100 * a.max_off, 1) << " | " << fixed(a.green_off, 1) << " |";
    for (std::size_t p = 0; p < sp.penetration.size(); ++p) {
      const int c = cell_of(static_cast<int>(p), fixed_acc, a_pred);
      os << ' ' << (c < 0 ? std::string("–") : ci(aggs[static_cast<std::size_t>(c)][static_cast<std::size_t>(row.signal)].pog, 1)) << " |";
    }
    os << "\n";
  }
  os << "\n";
  if (!pr.note.empty()) os << pr.note << "\n\n";
}

void write_report(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs,
                  const std::vector<std::string>& figures) {
  const StudySpec& sp = r.spec;
  os << "# Study " << sp.name << "\n\n"
     << "Network `" << r.network.name << "` (" << sp.network.filename().string() << "), " << sp.replications
     << " replications per cell (seed " << sp.seed << "), twin runs on common random numbers; served signals: ";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << (s ? ", " : "") << '`' << r.signals[s] << '`';
  os << ".\n\nEvery figure is the mean over replications with the half-width of its 95 % confidence interval (Student t). "
        "Counts are per replication (one simulated "
     << (sp.duration_s > 0 ? fixed(sp.duration_s / 3600.0, 2) : fixed(r.network.run.duration_s / 3600.0, 2)) << " h).\n\n";
  const bool per_intersection = !sp.paper.intersections.empty();
  if (per_intersection) write_intersections(os, r, aggs);
  // Table II layout: mismatches.
  if (!per_intersection) {
  os << "## Mismatches (paper Table II)\n\nA mismatch: the SAS twin crosses in a later cycle than the no-SAS twin. "
        "*cars*: equipped vehicles that crossed in both twins.\n\n";
  for (std::size_t a = 0; a < sp.acceleration.size(); ++a)
    for (std::size_t k = 0; k < sp.predictors.size(); ++k) {
      os << "Acceleration `" << to_string(sp.acceleration[a]) << "`, predictor `" << sp.predictor_names[k] << "`:\n\n| demand | SAS % |";
      for (std::size_t s = 0; s < r.signals.size(); ++s) os << " cars (" << r.signals[s] << ") | mismatches | false PASS |";
      os << " paper cars | paper mismatches |\n|---|---|";
      for (std::size_t s = 0; s < r.signals.size(); ++s) os << "---|---|---|";
      os << "---|---|\n";
      for (std::size_t c = 0; c < r.cells.size(); ++c) {
        const Cell& cell = r.cells[c];
        if (cell.accel != a || cell.predictor != k || sp.penetration[cell.penetration] == 0) continue;
        const double d = demand_of(r, cell), p = sp.penetration[cell.penetration];
        os << "| " << demand_name(d) << " | " << pct(p) << " |";
        for (std::size_t s = 0; s < r.signals.size(); ++s)
          os << ' ' << ci(aggs[c][s].equipped, 1) << " | " << ci(aggs[c][s].mismatches, 2) << " | " << ci(aggs[c][s].false_pass, 2)
             << " |";
        const int pr = match(sp.paper.demand_per_s, d), pc = match(sp.paper.penetration, p);
        auto paper = [&](const std::vector<std::vector<double>>& m) {
          return pr >= 0 && pc >= 0 && static_cast<std::size_t>(pr) < m.size() && static_cast<std::size_t>(pc) < m[pr].size()
                     ? fixed(m[pr][pc], 0)
                     : std::string("–");
        };
        os << ' ' << paper(sp.paper.cars) << " | " << paper(sp.paper.mismatches) << " |\n";
      }
      os << "\n";
    }
  if (!sp.paper.note.empty()) os << sp.paper.note << "\n\n";
  }
  // Accuracy.
  os << "## PASS/WAIT accuracy\n\nTwo figures per served signal: *paper*, the paper's measure, 1 - mismatches / cars "
        "(no advised vehicle was held to a later cycle than without advice); *labels*, the strict one: PASS is correct when the "
        "vehicle crossed in the labelled green, WAIT when its no-SAS twin could not cross in it either (% of labelled "
        "vehicles).\n\n| demand | SAS % | acceleration | predictor |";
  for (const std::string& s : r.signals) os << ' ' << s << " paper | " << s << " labels |";
  os << "\n|---|---|---|---|";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << "---|---|";
  os << "\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    if (sp.penetration[cell.penetration] == 0) continue;
    os << cell_row_start(r, cell) << "";
    for (std::size_t s = 0; s < r.signals.size(); ++s) os << ' ' << ci(aggs[c][s].mm_accuracy, 2) << " | " << ci(aggs[c][s].accuracy, 1) << " |";
    os << "\n";
  }
  // Fuel.
  os << "\n## Fuel savings\n\nHBEFA3 PC_G_EU4 fuel, summed over trips that finished in both twins. Equipped: SAS twin vs "
        "no-SAS twin; ordinary: the same vehicles in mixed traffic vs the run without SAS. Saving = 100 (1 - with / "
        "without) %. *Advised*: the equipped vehicles that crossed a counter and so received advice; *equipped*: all of "
        "them, including those on approaches without a counter.\n\n| demand | SAS % | acceleration | predictor | advised "
        "saving % | equipped saving % | ordinary saving % | equipped travel time change s |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    if (sp.penetration[cell.penetration] == 0) continue;
    const Agg& a = aggs[c][0];
    os << cell_row_start(r, cell) << " " << ci(a.fuel_adv, 1)
       << " | " << ci(a.fuel_e, 1) << " | " << (sp.penetration[cell.penetration] < 1 ? ci(a.fuel_o, 1) : "–") << " | " << ci(a.tt_e, 1) << " |\n";
  }
  os << "\nPaper: 35–40 % for SAS cars at low and medium demand, little at high demand; ordinary cars 8.3–12.5 % (medium), "
        "8–13.2 % (high).\n";
  // The per-cell tables of every signal; with the per-intersection layout they are in cells.csv.
  if (per_intersection) {
    os << "\nPer-cell green-length errors, termination shares and POG of every signal are in `cells.csv`.\n";
  } else {
  // Green errors.
  os << "\n## Green-length prediction error\n\nMean absolute error, predicted minus actual green, over completed actuated "
        "greens of the SAS twin (errors under 3 s are what the paper calls insignificant).\n\n| demand | SAS % | acceleration | "
        "predictor | signal | A s | B η=0.8 s | B η=0.1 s | oracle s |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      os << cell_row_start(r, cell) << " " << r.signals[s] << " | "
         << ci(a.mae_a, 2) << " | " << ci(a.mae_b08, 2) << " | " << ci(a.mae_b01, 2) << " | " << ci(a.mae_oracle, 2) << " |\n";
    }
  }
  // Termination and POG.
  os << "\n## Phase termination and percent on green\n\nShares of actuated greens (SAS twin / no-SAS twin); POG: share of "
        "vehicles whose undelayed arrival at the stop line (counter time + distance / limit) falls in the green, mean over "
        "cycles.\n\n| demand | SAS % | acceleration | predictor | signal | omit % | gap-out % | max-out % | mean green s | POG % "
        "| POG without SAS % |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      os << cell_row_start(r, cell) << " " << r.signals[s] << " | "
         << fixed(100 * a.omit, 1) << " / " << fixed(100 * a.omit_off, 1) << " | " << fixed(100 * a.gap, 1) << " / "
         << fixed(100 * a.gap_off, 1) << " | " << fixed(100 * a.max, 1) << " / " << fixed(100 * a.max_off, 1) << " | "
         << fixed(a.green, 1) << " / " << fixed(a.green_off, 1) << " | " << ci(a.pog, 1) << " | " << ci(a.pog_off, 1) << " |\n";
    }
  }
  }
  if (!figures.empty()) {
    os << "\n## Figures\n\n";
    for (const std::string& f : figures) os << "![" << f << "](figures/" << f << ")\n\n";
  } else {
    os << "\n(Figures were not drawn: no Python 3 with matplotlib was found; install python3-matplotlib.)\n";
  }
  os << "\n## Files\n\n`cells.csv` (one row per cell and signal: every figure above with its interval), `replications.csv` "
        "(raw counts per replication), `green_errors.csv` (every green's prediction errors), `pog.csv` (per-cycle POG), "
        "`summary.json`.\n";
}

}  // namespace

/// A Python interpreter with matplotlib: $SASIM_PYTHON, Debian's /usr/bin/python3, or python3.
std::string find_python() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SASIM_PYTHON")) candidates.emplace_back(env);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const std::string& py : candidates) {
    const std::string probe = "'" + py + "' -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return py;
  }
  return {};
}

void write_study(const StudyResult& r, const std::filesystem::path& dir, const std::filesystem::path& plot_script) {
  std::vector<std::vector<Agg>> aggs(r.cells.size());
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t s = 0; s < r.signals.size(); ++s) aggs[c].push_back(aggregate(r.measures[c], s));
  {
    sim::io::AtomicFileSet files(dir);
    write_cells(files.open("cells.csv"), r, aggs);
    write_replications(files.open("replications.csv"), r);
    write_green_errors(files.open("green_errors.csv"), r);
    write_pog(files.open("pog.csv"), r);
    write_summary(files.open("summary.json"), r, aggs);
    files.commit();
  }
  // Figures are drawn from the tables just written; the report then links whatever was drawn.
  std::vector<std::string> figures;
  const std::string py = plot_script.empty() || !std::filesystem::exists(plot_script) ? std::string() : find_python();
  if (!py.empty()) {
    const std::string cmd = "'" + py + "' '" + plot_script.string() + "' '" + dir.string() + "' >/dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("drawing the figures failed: " + cmd);
    std::ifstream index(dir / "figures" / "index.txt");
    for (std::string line; std::getline(index, line);)
      if (!line.empty()) figures.push_back(line);
  }
  sim::io::AtomicFileSet files(dir);
  write_report(files.open("report.md"), r, aggs, figures);
  files.commit();
}

}  // namespace sasim::study
