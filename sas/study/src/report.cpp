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
#include "sim/vehicle.h"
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
  MeanCi equipped, mismatches, false_pass, accuracy, mm_accuracy, advised, adv_accuracy, fuel_adv, fuel_e, fuel_o, mae_a, mae_b08, mae_b01,
      mae_oracle, pog, pog_off, tt_e, tt_o;
  MeanCi pog_proj, pog_proj_off;
  MeanCi full_cycles, full_cycles_off;  ///< cycles per replication with every arrival on green
  /// Fuel savings [group: 0 advised, 1 ordinary][segment][rule] (signal-independent).
  std::array<std::array<std::array<MeanCi, sim::kFuelCutoffs>, 3>, 2> fuel_seg;
  /// likelyTime MAE [predictor A, B][time-to-end bin], pooled over replications; counts.
  std::array<std::array<double, 8>, 2> spat_mae{};
  std::array<std::array<std::int64_t, 8>, 2> spat_n{};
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

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

const char* const kGroupName[2] = {"advised", "ordinary"};
const char* const kSegmentName[3] = {"trip", "approach", "through_exit"};

Agg aggregate(const std::vector<TwinMeasures>& reps, std::size_t signal) {
  Agg a;
  std::vector<double> eq, mm, fp, acc, mmacc, adv, advacc, fadv, fe, fo, ma, mb8, mb1, mo, pg, pgo, te, to, pp, ppo, fc, fco;
  std::array<std::array<std::array<std::vector<double>, sim::kFuelCutoffs>, 3>, 2> seg;
  std::array<std::array<double, 8>, 2> spat_sum{};
  std::int64_t n = 0, omit = 0, gap = 0, mx = 0, n_off = 0, omit_off = 0, gap_off = 0, mx_off = 0;
  double green = 0, green_off = 0;
  for (const TwinMeasures& m : reps) {
    const SignalMeasures& s = m.signals.at(signal);
    eq.push_back(static_cast<double>(s.equipped_crossing));
    mm.push_back(static_cast<double>(s.mismatches));
    fp.push_back(static_cast<double>(s.false_pass));
    acc.push_back(100.0 * s.accuracy);
    mmacc.push_back(100.0 * s.mismatch_accuracy);
    adv.push_back(static_cast<double>(s.advised_crossing));
    advacc.push_back(100.0 * s.advised_accuracy);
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
    pgo.push_back(s.pog_off.empty() ? std::numeric_limits<double>::quiet_NaN()
                                    : po / static_cast<double>(s.pog_off.size()));
    auto full = [](const std::vector<double>& v) {
      return static_cast<double>(std::count_if(v.begin(), v.end(), [](double x) { return x >= 100.0 - 1e-9; }));
    };
    fc.push_back(full(s.pog));
    fco.push_back(full(s.pog_off));
    pp.push_back(mean_of(s.pog_projected));
    ppo.push_back(mean_of(s.pog_projected_off));
    for (std::size_t grp = 0; grp < 2; ++grp) {
      const FuelBySegment& f = grp == 0 ? m.fuel_advised : m.fuel_ordinary;
      for (std::size_t sg = 0; sg < 3; ++sg)
        for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule)
          seg[grp][sg][rule].push_back(TwinMeasures::saving_pct(f.g[sg][rule][0], f.g[sg][rule][1]));
    }
    for (std::size_t p = 0; p < 2; ++p)
      for (std::size_t b = 0; b < 8; ++b) {
        spat_sum[p][b] += s.spat_abs_err_s[p][b];
        a.spat_n[p][b] += s.spat_n[p][b];
      }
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
  a.advised = mean_ci(adv);
  a.adv_accuracy = mean_ci(advacc);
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
  a.pog_proj = mean_ci(pp);
  a.full_cycles = mean_ci(fc);
  a.full_cycles_off = mean_ci(fco);
  a.pog_proj_off = mean_ci(ppo);
  for (std::size_t grp = 0; grp < 2; ++grp)
    for (std::size_t sg = 0; sg < 3; ++sg)
      for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule)
        a.fuel_seg[grp][sg][rule] = mean_ci(seg[grp][sg][rule]);
  for (std::size_t p = 0; p < 2; ++p)
    for (std::size_t b = 0; b < 8; ++b)
      a.spat_mae[p][b] = a.spat_n[p][b] ? spat_sum[p][b] / static_cast<double>(a.spat_n[p][b])
                                        : std::numeric_limits<double>::quiet_NaN();
  auto share = [](std::int64_t k, std::int64_t total) {
    return total ? static_cast<double>(k) / static_cast<double>(total) : 0.0;
  };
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

double demand_of(const StudyResult& r, const Cell& c) {
  return r.spec.demand_per_s.empty() ? -1.0 : r.spec.demand_per_s[c.demand];
}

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
  os << "cell,demand_per_s,penetration,acceleration,predictor,signal,replications,equipped_crossing_mean,equipped_"
        "crossing_ci,"
        "mismatches_mean,mismatches_ci,false_pass_mean,false_pass_ci,accuracy_pct_mean,accuracy_pct_ci,"
        "fuel_saving_equipped_pct_mean,fuel_saving_equipped_pct_ci,fuel_saving_ordinary_pct_mean,fuel_saving_ordinary_"
        "pct_ci,"
        "mae_a_s_mean,mae_a_s_ci,mae_b08_s_mean,mae_b08_s_ci,mae_b01_s_mean,mae_b01_s_ci,mae_oracle_s_mean,mae_oracle_"
        "s_ci,"
        "omit_share_pct,gap_out_share_pct,max_out_share_pct,omit_share_off_pct,gap_out_share_off_pct,max_out_share_off_"
        "pct,"
        "pog_pct_mean,pog_pct_ci,pog_off_pct_mean,pog_off_pct_ci,mean_green_s,mean_green_off_s,"
        "travel_time_change_equipped_s_mean,travel_time_change_ordinary_s_mean,mismatch_accuracy_pct_mean,"
        "mismatch_accuracy_pct_ci,fuel_saving_advised_pct_mean,fuel_saving_advised_pct_ci,"
        "pog_projected_pct_mean,pog_projected_pct_ci,pog_projected_off_pct_mean,pog_projected_off_pct_ci";
  for (std::size_t grp = 0; grp < 2; ++grp)
    for (std::size_t sg = 0; sg < 3; ++sg)
      for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
        const std::string n = std::string("fuel_saving_") + kGroupName[grp] + "_" + kSegmentName[sg] + "_" +
                              sim::to_string(static_cast<sim::FuelCutoff>(rule)) + "_pct";
        os << ',' << n << "_mean," << n << "_ci";
      }
  for (const char* p : {"a", "b"})
    for (std::size_t b = 0; b < 8; ++b) {
      os << ",likely_mae_" << p << "_s_to_end_" << fixed(kSpatBin_s * static_cast<double>(b), 0) << '_';
      if (b < 7)
        os << fixed(kSpatBin_s * static_cast<double>(b + 1), 0);
      else
        os << "up";
    }
  os << ",advised_crossing_mean,advised_crossing_ci,advised_accuracy_pct_mean,advised_accuracy_pct_ci\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      auto mc = [&](const MeanCi& m, int d) { return num(m.mean, d) + "," + num(m.half_width, d); };
      os << c << ',' << num(demand_of(r, cell), 6) << ',' << num(r.spec.penetration[cell.penetration], 2) << ','
         << to_string(r.spec.acceleration[cell.accel]) << ',' << r.spec.predictor_names[cell.predictor] << ','
         << r.signals[s] << ',' << r.spec.replications << ',' << mc(a.equipped, 2) << ',' << mc(a.mismatches, 2) << ','
         << mc(a.false_pass, 2) << ',' << mc(a.accuracy, 2) << ',' << mc(a.fuel_e, 2) << ',' << mc(a.fuel_o, 2) << ','
         << mc(a.mae_a, 3) << ',' << mc(a.mae_b08, 3) << ',' << mc(a.mae_b01, 3) << ',' << mc(a.mae_oracle, 3) << ','
         << num(100 * a.omit, 2) << ',' << num(100 * a.gap, 2) << ',' << num(100 * a.max, 2) << ','
         << num(100 * a.omit_off, 2) << ',' << num(100 * a.gap_off, 2) << ',' << num(100 * a.max_off, 2) << ','
         << mc(a.pog, 2) << ',' << mc(a.pog_off, 2) << ',' << num(a.green, 3) << ',' << num(a.green_off, 3) << ','
         << num(a.tt_e.mean, 2) << ',' << num(a.tt_o.mean, 2) << ',' << mc(a.mm_accuracy, 3) << ',' << mc(a.fuel_adv, 2)
         << ',' << mc(a.pog_proj, 2) << ',' << mc(a.pog_proj_off, 2);
      for (std::size_t grp = 0; grp < 2; ++grp)
        for (std::size_t sg = 0; sg < 3; ++sg)
          for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) os << ',' << mc(a.fuel_seg[grp][sg][rule], 2);
      for (std::size_t p = 0; p < 2; ++p)
        for (std::size_t b = 0; b < 8; ++b) os << ',' << num(a.spat_mae[p][b], 3);
      os << ',' << mc(a.advised, 2) << ',' << mc(a.adv_accuracy, 3) << '\n';
    }
  }
}

void write_replications(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,equipped_crossing,mismatches,earlier,labelled,correct,false_pass,false_wait,accuracy_"
        "pct,"
        "equipped_trips,ordinary_trips,fuel_equipped_sas_g,fuel_equipped_off_g,fuel_ordinary_sas_g,fuel_ordinary_off_g,"
        "greens,omit,gap_out,max_out,greens_off,omit_off,gap_out_off,max_out_off,replans,advised_crossing,"
        "advised_mismatches\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k) {
      const TwinMeasures& m = r.measures[c][k];
      for (const SignalMeasures& s : m.signals)
        os << c << ',' << k << ',' << s.signal << ',' << s.equipped_crossing << ',' << s.mismatches << ',' << s.earlier
           << ',' << s.labelled << ',' << s.correct << ',' << s.false_pass << ',' << s.false_wait << ','
           << num(100 * s.accuracy, 3) << ',' << m.equipped << ',' << m.ordinary << ',' << num(m.fuel_equipped_sas_g, 3)
           << ',' << num(m.fuel_equipped_off_g, 3) << ',' << num(m.fuel_ordinary_sas_g, 3) << ','
           << num(m.fuel_ordinary_off_g, 3) << ',' << s.greens << ',' << s.omit << ',' << s.gap_out << ',' << s.max_out
           << ',' << s.greens_off << ',' << s.omit_off << ',' << s.gap_out_off << ',' << s.max_out_off << ','
           << m.replans << ',' << s.advised_crossing << ',' << s.advised_mismatches << '\n';
    }
}

void write_green_errors(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,green,err_a_s,err_b08_s,err_b01_s,err_oracle_s\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k)
      for (const SignalMeasures& s : r.measures[c][k].signals)
        for (std::size_t g = 0; g < s.err_a_s.size(); ++g)
          os << c << ',' << k << ',' << s.signal << ',' << g << ',' << num(s.err_a_s[g], 3) << ','
             << num(s.err_b08_s[g], 3) << ',' << num(s.err_b01_s[g], 3) << ','
             << (g < s.err_oracle_s.size() ? num(s.err_oracle_s[g], 3) : "nan") << '\n';
}

void write_pog(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,twin,green,pog_pct\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t k = 0; k < r.measures[c].size(); ++k)
      for (const SignalMeasures& s : r.measures[c][k].signals) {
        for (std::size_t g = 0; g < s.pog.size(); ++g)
          os << c << ',' << k << ',' << s.signal << ",sas," << g << ',' << num(s.pog[g], 2) << '\n';
        for (std::size_t g = 0; g < s.pog_off.size(); ++g)
          os << c << ',' << k << ',' << s.signal << ",off," << g << ',' << num(s.pog_off[g], 2) << '\n';
      }
}

/// Calls f(cell, replication, measures) for every served signal of every cell's detail replication.
template <class F>
void for_detail_signals(const StudyResult& r, F f) {
  const std::size_t k = r.spec.detail_replication;
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    if (k >= r.measures[c].size()) continue;
    for (const SignalMeasures& s : r.measures[c][k].signals) f(c, k, s);
  }
}

/// Purdue Coordination Diagram of the detail replication: arrivals, and per cycle the bands.
void write_pcd(std::ostream& arrivals, std::ostream& cycles, const StudyResult& r) {
  arrivals << "cell,replication,signal,twin,cycle_start_s,arrival_in_cycle_s,on_green\n";
  cycles << "cell,replication,signal,twin,cycle_start_s,green_start_in_cycle_s,green_end_in_cycle_s,yellow_end_in_"
            "cycle_s\n";
  for_detail_signals(r, [&](std::size_t c, std::size_t k, const SignalMeasures& s) {
    for (std::size_t twin = 0; twin < 2; ++twin) {
      const char* name = twin == 0 ? "sas" : "off";
      for (const auto& a : s.pcd_arrivals[twin])
        arrivals << c << ',' << k << ',' << s.signal << ',' << name << ',' << num(a[0], 1) << ',' << num(a[1], 2) << ','
                 << (a[2] > 0 ? 1 : 0) << '\n';
      for (const auto& y : s.pcd_cycles[twin])
        cycles << c << ',' << k << ',' << s.signal << ',' << name << ',' << num(y[0], 1) << ',' << num(y[1], 1) << ','
               << num(y[2], 1) << ',' << num(y[3], 1) << '\n';
    }
  });
}

/// Every equipped crossing behind the mismatch count of the detail replication, vehicle by vehicle.
void write_twin_crossings(std::ostream& os, const StudyResult& r) {
  os << "cell,replication,signal,vehicle,counted,label,label_cycle,label_issued_s,sas_cycle,sas_time_s,sas_phase,"
        "sas_state,off_cycle,off_time_s,off_phase,off_state,outcome\n";
  for_detail_signals(r, [&](std::size_t c, std::size_t k, const SignalMeasures& s) {
    for (const VehicleCrossing& v : s.crossings) {
      os << c << ',' << k << ',' << s.signal << ',' << sim::vehicle_id(r.network, v.key) << ','
         << static_cast<int>(v.counted) << ','
         << (v.label < 0 ? ""
             : v.label   ? "PASS"
                         : "WAIT")
         << ',';
      if (v.label >= 0)
        os << v.label_cycle << ',' << num(v.label_issued_s, 2);
      else
        os << ',';
      for (int w = 0; w < 2; ++w)
        os << ',' << v.cycle[w] << ',' << num(v.time_s[w], 2) << ',' << v.phase[w] << ',' << v.state[w];
      os << ',' << (v.cycle[0] > v.cycle[1] ? "later" : v.cycle[0] < v.cycle[1] ? "earlier" : "same") << '\n';
    }
  });
}

void write_summary(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  os << "{\n  \"study\": \"" << r.spec.name << "\",\n  \"network\": \"" << r.network.name
     << "\",\n  \"replications\": " << r.spec.replications << ",\n  \"seed\": " << r.spec.seed << ",\n  \"signals\": [";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << (s ? ", " : "") << '"' << r.signals[s] << '"';
  os << "],\n  \"cells\": [";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    os << (c ? "," : "") << "\n    {\"cell\": " << c << ", \"demand_per_s\": " << num(demand_of(r, cell), 6)
       << ", \"penetration\": " << num(r.spec.penetration[cell.penetration], 2) << ", \"acceleration\": \""
       << to_string(r.spec.acceleration[cell.accel]) << "\", \"predictor\": \""
       << r.spec.predictor_names[cell.predictor] << "\", \"signals\": [";
    for (std::size_t s = 0; s < r.signals.size(); ++s) {
      const Agg& a = aggs[c][s];
      auto j = [](const MeanCi& m, int d) {
        return std::isfinite(m.mean) ? "{\"mean\": " + fixed(m.mean, d) + ", \"ci95\": " + fixed(m.half_width, d) + "}"
                                     : std::string("null");
      };
      os << (s ? ", " : "") << "{\"signal\": \"" << r.signals[s] << "\", \"equipped_crossing\": " << j(a.equipped, 2)
         << ", \"mismatches\": " << j(a.mismatches, 2) << ", \"false_pass\": " << j(a.false_pass, 2)
         << ", \"accuracy_pct\": " << j(a.accuracy, 2) << ", \"mismatch_accuracy_pct\": " << j(a.mm_accuracy, 3)
         << ", \"advised_crossing\": " << j(a.advised, 2) << ", \"advised_accuracy_pct\": " << j(a.adv_accuracy, 3)
         << ", \"fuel_saving_advised_pct\": " << j(a.fuel_adv, 2)
         << ", \"fuel_saving_equipped_pct\": " << j(a.fuel_e, 2) << ", \"fuel_saving_ordinary_pct\": " << j(a.fuel_o, 2)
         << ", \"green_mae_s\": {\"A\": " << j(a.mae_a, 3) << ", \"B0.8\": " << j(a.mae_b08, 3)
         << ", \"B0.1\": " << j(a.mae_b01, 3) << ", \"oracle\": " << j(a.mae_oracle, 3)
         << "}, \"termination_pct\": {\"omit\": " << fixed(100 * a.omit, 2)
         << ", \"gap_out\": " << fixed(100 * a.gap, 2) << ", \"max_out\": " << fixed(100 * a.max, 2)
         << "}, \"pog_pct\": " << j(a.pog, 2) << ", \"pog_off_pct\": " << j(a.pog_off, 2) << "}";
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
      if (r.cells[c].demand == 0 && static_cast<int>(r.cells[c].penetration) == pen &&
          static_cast<int>(r.cells[c].accel) == acc && static_cast<int>(r.cells[c].predictor) == pred)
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
    rows.push_back({std::to_string(k + 1), k < pr.demand_level.size() ? pr.demand_level[k] : "", static_cast<int>(k),
                    served_index(pr.intersections[k])});
  for (std::size_t s = 0; s < r.signals.size(); ++s)
    if (std::find(pr.intersections.begin(), pr.intersections.end(), r.signals[s]) == pr.intersections.end())
      rows.push_back({"–", "", -1, static_cast<int>(s)});
  auto name = [&](const Row& row) {
    return row.signal >= 0 ? "`" + r.signals[static_cast<std::size_t>(row.signal)] + "`" : std::string("(not served)");
  };
  const int a_pred = predictor("A");

  os << "## Per intersection (paper Table III layout)\n\nIntersections in the paper's numbering; *level* is the "
        "paper's row "
        "colour (free, moderate, congested traffic). PASS accuracy with Algorithm A advising: *ours* is the paper's "
        "measure, "
        "1 − mismatches / equipped crossings, mean ± 95 % CI over replications; *advised* the same over the "
        "vehicles the signal advised (they crossed one of its counters); *labels* the strict per-label "
        "accuracy.\n\n"
        "| # | signal | level | acceleration |";
  for (double p : pr.table3_penetration)
    os << " paper " << pct(p) << " | ours " << pct(p) << " | advised " << pct(p) << " | labels " << pct(p) << " |";
  os << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < pr.table3_penetration.size(); ++i) os << "---|---|---|---|";
  os << "\n";
  std::vector<double> ours_all, paper_all, advised_all;
  std::map<std::string, std::vector<double>> ours_level, paper_level;
  for (const Row& row : rows) {
    for (std::size_t ai = 0; ai < pr.table3_acceleration.size(); ++ai) {
      const int acc = accel_index(pr.table3_acceleration[ai]);
      if (acc < 0) continue;
      os << "| " << row.label << " | " << name(row) << " | " << (row.level.empty() ? "–" : row.level) << " | "
         << to_string(pr.table3_acceleration[ai]) << " |";
      for (std::size_t pi = 0; pi < pr.table3_penetration.size(); ++pi) {
        const int c = cell_of(pen_index(pr.table3_penetration[pi]), acc, a_pred);
        const bool have_paper = row.paper >= 0 && static_cast<std::size_t>(row.paper) < pr.table3_pct.size();
        const double paper = have_paper ? pr.table3_pct[static_cast<std::size_t>(row.paper)][ai][pi]
                                        : std::numeric_limits<double>::quiet_NaN();
        os << ' ' << (have_paper ? fixed(paper, 1) : std::string("–")) << " |";
        if (c < 0 || row.signal < 0) {
          os << " – | – | – |";
          continue;
        }
        const Agg& a = aggs[static_cast<std::size_t>(c)][static_cast<std::size_t>(row.signal)];
        os << ' ' << ci(a.mm_accuracy, 1) << " | " << ci(a.adv_accuracy, 1) << " | " << ci(a.accuracy, 1) << " |";
        if (have_paper && std::isfinite(a.adv_accuracy.mean)) advised_all.push_back(a.adv_accuracy.mean);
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
  auto worst = [](const std::vector<double>& v) {
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::min_element(v.begin(), v.end());
  };
  os << "\nOver the paper's nine intersections and the cells above: ours worst " << num(worst(ours_all), 1)
     << " %, mean " << num(mean(ours_all), 1) << " % (advised vehicles: worst " << num(worst(advised_all), 1)
     << " %, mean " << num(mean(advised_all), 1) << " %); the paper worst " << num(worst(paper_all), 1)
     << " %, mean " << num(mean(paper_all), 1) << " %.";
  for (const char* level : {"low", "medium", "high"})
    if (ours_level.count(level))
      os << " " << level << " demand: ours " << num(mean(ours_level[level]), 1) << " %, paper "
         << num(mean(paper_level[level]), 1) << " %.";
  os << "\n\n";

  // Green-length errors: MAE per acceleration scenario at the highest penetration, and histograms.
  const int top = static_cast<int>(sp.penetration.size()) - 1;
  os << "### Green-length error, Algorithm A against Algorithm B\n\nMean absolute error (s) of the predicted phase-0 "
        "green, "
        "predicted minus actual, SAS "
     << pct(sp.penetration[static_cast<std::size_t>(top)])
     << " with Algorithm A advising (B's "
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
  os << "\nError histograms (share of greens, %, all acceleration scenarios pooled, same cells): bins of predicted "
        "minus "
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
        "intersection and finished in both twins, whole-trip HBEFA3 fuel, saving 100 (1 − SAS twin / no-SAS twin) %, "
        "mean ± "
        "95 % CI over replications and acceleration scenarios. Trips cross several intersections, so the columns of "
        "one "
        "row share vehicles.\n\n| level | # | signal |";
  std::vector<int> preds;
  for (const char* n : {"A", "B0.8", "B0.1", "oracle"})
    if (predictor(n) >= 0) preds.push_back(predictor(n));
  std::vector<int> pens;
  for (std::size_t p = 0; p < sp.penetration.size(); ++p)
    if (sp.penetration[p] > 0) pens.push_back(static_cast<int>(p));
  for (int p : pens)
    for (int k : preds)
      os << ' ' << sp.predictor_names[static_cast<std::size_t>(k)] << ' '
         << pct(sp.penetration[static_cast<std::size_t>(p)]) << " |";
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
  os << "\n### Phase termination and percent on green\n\nPhase 0 (the predicted green) of each intersection, "
        "acceleration `"
     << to_string(sp.acceleration[static_cast<std::size_t>(fixed_acc)])
     << "`, Algorithm A: termination shares and mean green "
        "without SAS; POG (ATSPM arrival on green: share of counted vehicles whose first stop on the approach, or else "
        "stop-line crossing, falls in the green; mean over cycles) by SAS penetration.\n\n"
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
    os << "| " << row.label << " | " << name(row) << " | " << fixed(100 * a.omit_off, 1) << " | "
       << fixed(100 * a.gap_off, 1) << " | " << fixed(100 * a.max_off, 1) << " | " << fixed(a.green_off, 1) << " |";
    for (std::size_t p = 0; p < sp.penetration.size(); ++p) {
      const int c = cell_of(static_cast<int>(p), fixed_acc, a_pred);
      os << ' '
         << (c < 0 ? std::string("–")
                   : ci(aggs[static_cast<std::size_t>(c)][static_cast<std::size_t>(row.signal)].pog, 1))
         << " |";
    }
    os << "\n";
  }
  os << "\n";
  if (!pr.note.empty()) os << pr.note << "\n\n";
}

/// Savings under both HBEFA3 cut-off rules and over the three stretches, beside the paper's, with
/// the accounting that comes closest to it.
void write_fuel_accountings(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  const StudySpec& sp = r.spec;
  os << "\n## Fuel by accounting\n\nThe same twins counted six ways: fuel under SUMO 1.15's rule (*coasting*: zero "
        "only when "
        "decelerating harder than a coasting car) and under the rule of SUMO 1.13 and earlier (*any decel.*: zero for "
        "any "
        "negative acceleration; changed in SUMO 1.14.0), each over the whole trip, over the approach (counter to stop "
        "line) "
        "and over the approach and the exit link (counter to the end of the link after the stop line). Advised "
        "vehicles "
        "and, in mixed traffic, ordinary ones counted on a served approach; saving 100 (1 − SAS twin / no-SAS twin) %, "
        "mean ± "
        "95 % CI over replications.\n\n| demand | SAS % | acceleration | predictor | group | trip, coasting | trip, "
        "any decel. "
        "| approach, coasting | approach, any decel. | approach + exit, coasting | approach + exit, any decel. | paper "
        "|\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto paper_for = [](int grp, double d) -> std::string {
    const bool low = std::abs(d - 0.025) < 1e-6, medium = std::abs(d - 0.1) < 1e-6, high = std::abs(d - 1.0 / 3) < 1e-4;
    if (grp == 0) return low || medium ? "35–40" : high ? "little" : "–";
    return medium ? "8.3–12.5" : high ? "8–13.2" : "–";
  };
  // Mean of each accounting over the cells the paper's ranges speak of: [group][segment][rule].
  std::array<std::array<std::array<std::vector<double>, sim::kFuelCutoffs>, 3>, 2> pooled;
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    const double p = sp.penetration[cell.penetration];
    if (p == 0) continue;
    const double d = demand_of(r, cell);
    for (int grp = 0; grp < 2; ++grp) {
      if (grp == 1 && p >= 1) continue;  // no ordinary vehicles
      const Agg& a = aggs[c][0];
      os << cell_row_start(r, cell) << ' ' << kGroupName[grp] << " |";
      for (std::size_t sg = 0; sg < 3; ++sg)
        for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
          const MeanCi& m = a.fuel_seg[static_cast<std::size_t>(grp)][sg][rule];
          os << ' ' << ci(m, 1) << " |";
          const std::string paper = paper_for(grp, d);
          if (paper != "–" && paper != "little" && std::isfinite(m.mean))
            pooled[static_cast<std::size_t>(grp)][sg][rule].push_back(m.mean);
        }
      os << ' ' << paper_for(grp, d) << " |\n";
    }
  }
  const char* rule_name[2] = {"SUMO 1.15's coasting rule", "the rule before SUMO 1.14 (any deceleration)"};
  const char* seg_name[3] = {"the whole trip", "the approach", "the approach and exit link"};
  for (int grp = 0; grp < 2; ++grp) {
    const double lo = grp == 0 ? 35.0 : 8.0, hi = grp == 0 ? 40.0 : 13.2;
    double best = std::numeric_limits<double>::infinity(), best_value = 0;
    std::size_t bs = 0, br = 0;
    for (std::size_t sg = 0; sg < 3; ++sg)
      for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
        const double m = mean_of(pooled[static_cast<std::size_t>(grp)][sg][rule]);
        if (!std::isfinite(m)) continue;
        const double dist = m < lo ? lo - m : m > hi ? m - hi : 0.0;
        if (dist < best) best = dist, best_value = m, bs = sg, br = rule;
      }
    if (!std::isfinite(best)) continue;
    os << "\n"
       << (grp == 0 ? "Advised vehicles at low and medium demand" : "Ordinary vehicles at medium and high demand")
       << " (mean over those cells): the accounting closest to the paper's " << (grp == 0 ? "35–40 %" : "8–13.2 %")
       << " is fuel over " << seg_name[bs] << " under " << rule_name[br] << ", " << fixed(best_value, 1) << " %"
       << (best == 0 ? ", inside the paper's range." : ", " + fixed(best, 1) + " points outside the paper's range.")
       << "\n";
  }
}

/// Error of the broadcast likelyTime against the actual green end, by time to that end.
void write_spat_errors(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs) {
  os << "\n## SPaT predictions: likelyTime error\n\nEvery step of every actuated green of the SAS twin, the predicted "
        "end "
        "as SAE J2735 SPaT broadcasts it (`predictions.csv` lists replication "
     << r.spec.detail_replication
     << "); here the mean absolute error of likelyTime against the green's actual end, in s, "
        "pooled over replications and served signals, by the time then left to the green's end. Field studies of SPaT "
        "from actuated signals report an MAE of 1.1–1.5 s over a 20–30 s horizon.\n\n| demand | SAS % | acceleration | "
        "predictor | method |";
  for (std::size_t b = 0; b < 8; ++b)
    os << ' ' << fixed(kSpatBin_s * static_cast<double>(b), 0)
       << (b < 7 ? "–" + fixed(kSpatBin_s * static_cast<double>(b + 1), 0) : std::string("+")) << " s |";
  os << " ≤ 30 s | 20–30 s (field: 1.1–1.5) |\n|---|---|---|---|---|";
  for (std::size_t b = 0; b < 10; ++b) os << "---|";
  os << "\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    for (std::size_t p = 0; p < 2; ++p) {
      double sum = 0, within = 0, far_sum = 0, far_n = 0;
      std::array<double, 8> mae{};
      std::array<double, 8> n{};
      for (std::size_t s = 0; s < r.signals.size(); ++s)
        for (std::size_t b = 0; b < 8; ++b) {
          const double k = static_cast<double>(aggs[c][s].spat_n[p][b]);
          if (k == 0) continue;
          mae[b] += aggs[c][s].spat_mae[p][b] * k;
          n[b] += k;
          if (b < 6) sum += aggs[c][s].spat_mae[p][b] * k, within += k;
          if (b == 4 || b == 5) far_sum += aggs[c][s].spat_mae[p][b] * k, far_n += k;
        }
      os << cell_row_start(r, r.cells[c]) << (p == 0 ? " A |" : " B |");
      for (std::size_t b = 0; b < 8; ++b) os << ' ' << (n[b] > 0 ? fixed(mae[b] / n[b], 2) : std::string("–")) << " |";
      os << ' ' << (within > 0 ? fixed(sum / within, 2) : std::string("–")) << " | "
         << (far_n > 0 ? fixed(far_sum / far_n, 2) : std::string("–")) << " |\n";
    }
  }
}

void write_report(std::ostream& os, const StudyResult& r, const std::vector<std::vector<Agg>>& aggs,
                  const std::vector<std::string>& figures) {
  const StudySpec& sp = r.spec;
  os << "# Study " << sp.name << "\n\n"
     << "Network `" << r.network.name << "` (" << sp.network.filename().string() << "), " << sp.replications
     << " replications per cell (seed " << sp.seed << "), twin runs on common random numbers; served signals: ";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << (s ? ", " : "") << '`' << r.signals[s] << '`';
  os << ".\n\nEvery figure is the mean over replications with the half-width of its 95 % confidence interval (Student "
        "t). "
        "Counts are per replication (one simulated "
     << (sp.duration_s > 0 ? fixed(sp.duration_s / 3600.0, 2) : fixed(r.network.run.duration_s / 3600.0, 2))
     << " h).\n\n";
  const bool per_intersection = !sp.paper.intersections.empty();
  if (per_intersection) write_intersections(os, r, aggs);
  // Table II layout: mismatches.
  if (!per_intersection) {
    os << "## Mismatches (paper Table II)\n\nA mismatch: the SAS twin crosses in a later cycle than the no-SAS twin. "
          "*cars*: equipped vehicles that crossed in both twins.\n\n";
    for (std::size_t a = 0; a < sp.acceleration.size(); ++a)
      for (std::size_t k = 0; k < sp.predictors.size(); ++k) {
        os << "Acceleration `" << to_string(sp.acceleration[a]) << "`, predictor `" << sp.predictor_names[k]
           << "`:\n\n| demand | SAS % |";
        for (std::size_t s = 0; s < r.signals.size(); ++s)
          os << " cars (" << r.signals[s] << ") | mismatches | false PASS |";
        os << " paper cars | paper mismatches |\n|---|---|";
        for (std::size_t s = 0; s < r.signals.size(); ++s) os << "---|---|---|";
        os << "---|---|\n";
        for (std::size_t c = 0; c < r.cells.size(); ++c) {
          const Cell& cell = r.cells[c];
          if (cell.accel != a || cell.predictor != k || sp.penetration[cell.penetration] == 0) continue;
          const double d = demand_of(r, cell), p = sp.penetration[cell.penetration];
          os << "| " << demand_name(d) << " | " << pct(p) << " |";
          for (std::size_t s = 0; s < r.signals.size(); ++s)
            os << ' ' << ci(aggs[c][s].equipped, 1) << " | " << ci(aggs[c][s].mismatches, 2) << " | "
               << ci(aggs[c][s].false_pass, 2) << " |";
          const int pr = match(sp.paper.demand_per_s, d), pc = match(sp.paper.penetration, p);
          auto paper = [&](const std::vector<std::vector<double>>& m) {
            return pr >= 0 && pc >= 0 && static_cast<std::size_t>(pr) < m.size() &&
                           static_cast<std::size_t>(pc) < m[pr].size()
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
  os << "## PASS/WAIT accuracy\n\nThree figures per served signal: *paper*, the paper's measure, 1 - mismatches / cars "
        "(no equipped vehicle was held to a later cycle than without advice); *advised*, the same over the vehicles "
        "the signal advised (they crossed one of its counters); *labels*, the strict one: PASS is correct "
        "when the "
        "vehicle crossed in the labelled green, WAIT when its no-SAS twin could not cross in it either (% of labelled "
        "vehicles).\n\n| demand | SAS % | acceleration | predictor |";
  for (const std::string& s : r.signals) os << ' ' << s << " paper | " << s << " advised | " << s << " labels |";
  os << "\n|---|---|---|---|";
  for (std::size_t s = 0; s < r.signals.size(); ++s) os << "---|---|---|";
  os << "\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    if (sp.penetration[cell.penetration] == 0) continue;
    os << cell_row_start(r, cell) << "";
    for (std::size_t s = 0; s < r.signals.size(); ++s)
      os << ' ' << ci(aggs[c][s].mm_accuracy, 2) << " | " << ci(aggs[c][s].adv_accuracy, 2) << " | "
         << ci(aggs[c][s].accuracy, 1) << " |";
    os << "\n";
  }
  // Fuel.
  os << "\n## Fuel savings\n\nHBEFA3 PC_G_EU4 fuel, summed over trips that finished in both twins. Equipped: SAS twin "
        "vs "
        "no-SAS twin; ordinary: the same vehicles in mixed traffic vs the run without SAS. Saving = 100 (1 - with / "
        "without) %. *Advised*: the equipped vehicles that crossed a counter and so received advice; *equipped*: all "
        "of "
        "them, including those on approaches without a counter.\n\n| demand | SAS % | acceleration | predictor | "
        "advised "
        "saving % | equipped saving % | ordinary saving % | equipped travel time change s "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const Cell& cell = r.cells[c];
    if (sp.penetration[cell.penetration] == 0) continue;
    const Agg& a = aggs[c][0];
    os << cell_row_start(r, cell) << " " << ci(a.fuel_adv, 1) << " | " << ci(a.fuel_e, 1) << " | "
       << (sp.penetration[cell.penetration] < 1 ? ci(a.fuel_o, 1) : "–") << " | " << ci(a.tt_e, 1) << " |\n";
  }
  os << "\nPaper: 35–40 % for SAS cars at low and medium demand, little at high demand; ordinary cars 8.3–12.5 % "
        "(medium), "
        "8–13.2 % (high).\n";
  write_fuel_accountings(os, r, aggs);
  write_spat_errors(os, r, aggs);
  // The per-cell tables of every signal; with the per-intersection layout they are in cells.csv.
  if (per_intersection) {
    os << "\nPer-cell green-length errors, termination shares and POG of every signal are in `cells.csv`.\n";
  } else {
    // Green errors.
    os << "\n## Green-length prediction error\n\nMean absolute error, predicted minus actual green, over completed "
          "actuated "
          "greens of the SAS twin (errors under 3 s are what the paper calls insignificant).\n\n| demand | SAS % | "
          "acceleration | "
          "predictor | signal | A s | B η=0.8 s | B η=0.1 s | oracle s |\n|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < r.cells.size(); ++c) {
      const Cell& cell = r.cells[c];
      for (std::size_t s = 0; s < r.signals.size(); ++s) {
        const Agg& a = aggs[c][s];
        os << cell_row_start(r, cell) << " " << r.signals[s] << " | " << ci(a.mae_a, 2) << " | " << ci(a.mae_b08, 2)
           << " | " << ci(a.mae_b01, 2) << " | " << ci(a.mae_oracle, 2) << " |\n";
      }
    }
    // Termination and POG.
    os << "\n## Phase termination and percent on green\n\nShares of actuated greens (SAS twin / no-SAS twin). POG is "
          "ATSPM's "
          "arrival on green: a vehicle counted on the approach arrives where it first stops (it joins the standing "
          "queue) or, "
          "if it never stops, where it reaches the stop line, and is on green if the actuated green shows then; mean "
          "over "
          "cycles. *Projected*: the earlier measure, the undelayed arrival counter time + distance / limit, which no "
          "advice "
          "can move. The Purdue Coordination Diagrams among the figures plot the arrivals of replication "
       << sp.detail_replication
       << ".\n\n| demand | SAS % | acceleration | predictor | signal | omit % | gap-out % | max-out % | mean green s | "
          "POG % "
          "| POG without SAS % | cycles at 100 % | without SAS | projected POG % | projected POG without SAS % |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < r.cells.size(); ++c) {
      const Cell& cell = r.cells[c];
      for (std::size_t s = 0; s < r.signals.size(); ++s) {
        const Agg& a = aggs[c][s];
        os << cell_row_start(r, cell) << " " << r.signals[s] << " | " << fixed(100 * a.omit, 1) << " / "
           << fixed(100 * a.omit_off, 1) << " | " << fixed(100 * a.gap, 1) << " / " << fixed(100 * a.gap_off, 1)
           << " | " << fixed(100 * a.max, 1) << " / " << fixed(100 * a.max_off, 1) << " | " << fixed(a.green, 1)
           << " / " << fixed(a.green_off, 1) << " | " << ci(a.pog, 1) << " | " << ci(a.pog_off, 1) << " | "
           << ci(a.full_cycles, 1) << " | " << ci(a.full_cycles_off, 1) << " | " << ci(a.pog_proj, 1) << " | "
           << ci(a.pog_proj_off, 1) << " |\n";
      }
    }
    std::string pcds;
    for (const std::string& f : figures)
      if (f.rfind("pcd_", 0) == 0) pcds += (pcds.empty() ? "" : ", ") + std::string("[") + f + "](figures/" + f + ")";
    os << "\n*Cycles at 100 %*: cycles per replication in which every counted arrival was on green. Paper (Fig. simPC, "
          "one run each): POG reaches 100 % in several cycles at low demand with 20 % and 100 % SAS; at medium demand "
          "only "
          "100 % SAS improves it (three cycles at 100 % against none without SAS; the abstract's \"20 % at peak\"); "
          "congested "
          "traffic can hardly be improved.\n";
    if (!pcds.empty())
      os << "\nPurdue Coordination Diagrams (replication " << sp.detail_replication << "): " << pcds << ".\n";
  }
  if (!figures.empty()) {
    os << "\n## Figures\n\n";
    for (const std::string& f : figures) os << "![" << f << "](figures/" << f << ")\n\n";
  } else {
    os << "\n(Figures were not drawn: no Python 3 with matplotlib was found; install python3-matplotlib.)\n";
  }
  os << "\n## Files\n\n`cells.csv` (one row per cell and signal: every figure above with its interval), "
        "`replications.csv` "
        "(raw counts per replication), `green_errors.csv` (every green's prediction errors), `pog.csv` (per-cycle "
        "POG), "
        "`pcd.csv` and `pcd_cycles.csv` (Purdue Coordination Diagram arrivals and green/yellow bands of replication "
     << sp.detail_replication
     << "), `predictions.csv` (that replication's SPaT broadcasts with the actual green ends), "
        "`events/` (its ATSPM controller logs, one file per cell and twin), `summary.json`.\n";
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
    write_pcd(files.open("pcd.csv"), files.open("pcd_cycles.csv"), r);
    write_twin_crossings(files.open("twin_crossings.csv"), r);
    std::ostream& pred = files.open("predictions.csv");
    for (std::size_t c = 0; c < r.cells.size(); ++c)
      write_predictions(pred, c < r.detail_spat.size() ? r.detail_spat[c] : std::vector<SpatRow>{}, r.signals, "cell,",
                        std::to_string(c) + ",", c == 0);
    write_summary(files.open("summary.json"), r, aggs);
    files.commit();
  }
  if (!r.detail_events.empty()) {
    sim::io::AtomicFileSet events(dir / "events");
    for (std::size_t c = 0; c < r.detail_events.size(); ++c)
      for (std::size_t twin = 0; twin < 2; ++twin)
        sim::io::write_atspm_csv(events.open("cell" + std::to_string(c) + (twin == 0 ? "-sas.csv" : "-off.csv")),
                                 r.detail_events[c][twin]);
    events.commit();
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
