#include "sim/io/atspm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>

#include "sim/io/scenario_file.h"
#include "sim/world.h"

namespace sasim::sim::io {
namespace {

bool has_go(const std::string& state) { return state.find_first_of("Gg") != std::string::npos; }
bool has_yellow(const std::string& state) { return state.find('y') != std::string::npos; }

/// Detector channel of each detector index within its signal (1-based), 0 without a signal.
std::vector<int> channels(const Simulation& sim) {
  std::vector<int> out(sim.detectors().size(), 0);
  std::map<int, int> next;
  for (std::size_t d = 0; d < out.size(); ++d) {
    const int s = sim.detectors()[d].signal;
    if (s >= 0) out[d] = ++next[s];
  }
  return out;
}

// Days since 1970-01-01 to a civil date (proleptic Gregorian), after H. Hinnant's algorithm.
void civil_from_days(std::int64_t z, int& y, unsigned& m, unsigned& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<int>(yoe + era * 400 + (m <= 2));
}

std::int64_t days_from_civil(int y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

const std::int64_t kEpochDays = days_from_civil(2000, 1, 1);  // the log's time 0

[[noreturn]] void bad_row(const std::string& file, int line, const std::string& field, const std::string& msg) {
  ScenarioIssue i;
  i.where = {file, line};
  i.field = field;
  i.message = msg;
  throw ScenarioError({i});
}

int integer_field(const std::string& text, const std::string& file, int line, const char* field) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {}
  bad_row(file, line, field, "expected an integer, got '" + text + "'");
}

}  // namespace

std::int64_t atspm_time_ds(double time_s) { return std::llround(time_s * 10.0); }

void PhaseLog::observe(const Simulation& sim) {
  changes_.resize(static_cast<std::size_t>(sim.signal_count()));
  for (int s = 0; s < sim.signal_count(); ++s) {
    const SignalController& c = sim.signal(s);
    auto& ch = changes_[static_cast<std::size_t>(s)];
    if (ch.empty() || ch.back().second != c.phase() || ch.back().first != c.phase_start_s())
      ch.emplace_back(c.phase_start_s(), c.phase());
  }
}

std::vector<AtspmEvent> atspm_events(const Scenario& sc, const Simulation& sim, const PhaseLog& log) {
  std::vector<AtspmEvent> out;
  for (std::size_t s = 0; s < log.changes().size(); ++s) {
    const SignalController& c = sim.signal(static_cast<int>(s));
    const SignalSpec& spec = sc.signals[s];
    const auto& ch = log.changes()[s];
    const auto& phases = c.phases();
    if (spec.kind != ControllerKind::sumo_actuated && !ch.empty()) {
      const std::int64_t t0 = atspm_time_ds(std::max(0.0, ch.front().first));
      out.push_back({c.id(), t0, kCoordPatternChange, 1});
      out.push_back({c.id(), t0, kCycleLengthChange, static_cast<int>(std::lround(c.cycle_s()))});
      out.push_back({c.id(), t0, kOffsetLengthChange, static_cast<int>(std::lround(c.offset_s()))});
    }
    std::size_t green_index = 0;  // next completed green record to match
    int last_green = -1;          // ATSPM phase of the green being cleared
    for (std::size_t k = 0; k < ch.size(); ++k) {
      const auto [start_s, p] = ch[k];
      const std::string& state = phases[static_cast<std::size_t>(p)].state;
      const bool ends = k + 1 < ch.size();
      const std::int64_t t = atspm_time_ds(start_s), t_end = ends ? atspm_time_ds(ch[k + 1].first) : 0;
      const int param = p + 1;
      if (has_go(state)) {
        out.push_back({c.id(), t, kBeginGreen, param});
        last_green = param;
        const GreenRecord* g = nullptr;
        while (green_index < c.greens().size() && c.greens()[green_index].start_s < start_s) ++green_index;
        if (green_index < c.greens().size() && c.greens()[green_index].start_s == start_s) g = &c.greens()[green_index];
        if (g)
          for (double a : g->actuations_s) out.push_back({c.id(), atspm_time_ds(start_s + a), kPhaseCall, param});
        if (!ends || !g) continue;  // still green when the run ended: no termination
        if (g->actuated)
          out.push_back({c.id(), t_end, g->termination == Termination::max_out ? kMaxOut : kGapOut, param});
        else if (spec.kind != ControllerKind::sumo_actuated)
          out.push_back({c.id(), t_end, kForceOff, param});
        out.push_back({c.id(), t_end, kGreenTermination, param});
      } else if (has_yellow(state) && last_green > 0) {
        out.push_back({c.id(), t, kBeginYellow, last_green});
        if (ends) out.push_back({c.id(), t_end, kEndYellow, last_green});
      } else if (last_green > 0 && k > 0 && has_yellow(phases[static_cast<std::size_t>(ch[k - 1].second)].state)) {
        out.push_back({c.id(), t, kBeginRedClearance, last_green});
        if (ends) out.push_back({c.id(), t_end, kEndRedClearance, last_green});
      }
    }
  }
  const std::vector<int> ch = channels(sim);
  for (const LoopEvent& e : sim.detector_log()) {
    const DetectorInfo& d = sim.detectors()[static_cast<std::size_t>(e.detector)];
    if (d.signal < 0) continue;
    out.push_back({sim.signal(d.signal).id(), atspm_time_ds(e.time_s), e.entered ? kDetectorOn : kDetectorOff,
                   ch[static_cast<std::size_t>(e.detector)]});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const AtspmEvent& a, const AtspmEvent& b) { return a.time_ds < b.time_ds; });
  return out;
}

void write_atspm_csv(std::ostream& os, const std::vector<AtspmEvent>& events) {
  os << "SignalID,Timestamp,EventCode,EventParam\n";
  char buf[64];
  for (const AtspmEvent& e : events) {
    const std::int64_t day_ds = 864000;
    const std::int64_t days = (e.time_ds >= 0 ? e.time_ds : e.time_ds - day_ds + 1) / day_ds;
    const std::int64_t in_day = e.time_ds - days * day_ds;
    int y = 0;
    unsigned m = 0, d = 0;
    civil_from_days(kEpochDays + days, y, m, d);
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02u %02d:%02d:%02d.%d", y, m, d, static_cast<int>(in_day / 36000),
                  static_cast<int>(in_day / 600 % 60), static_cast<int>(in_day / 10 % 60),
                  static_cast<int>(in_day % 10));
    os << e.signal << ',' << buf << ',' << e.code << ',' << e.param << '\n';
  }
}

std::vector<AtspmEvent> read_atspm_csv(std::istream& is, const std::string& file) {
  std::vector<AtspmEvent> out;
  std::string line;
  int n = 0;
  if (!std::getline(is, line) || line != "SignalID,Timestamp,EventCode,EventParam")
    bad_row(file, 1, "header", "expected SignalID,Timestamp,EventCode,EventParam");
  n = 1;
  while (std::getline(is, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() != 4) bad_row(file, n, "row", "expected 4 fields, got " + std::to_string(f.size()));
    int y = 0, mo = 0, d = 0, hh = 0, mm = 0, sec = 0, tenth = 0;
    char tail = 0;
    if (std::sscanf(f[1].c_str(), "%4d-%2d-%2d %2d:%2d:%2d.%1d%c", &y, &mo, &d, &hh, &mm, &sec, &tenth, &tail) != 7 ||
        mo < 1 || mo > 12 || d < 1 || d > 31 || hh > 23 || mm > 59 || sec > 59)
      bad_row(file, n, "Timestamp", "expected YYYY-MM-DD hh:mm:ss.f, got '" + f[1] + "'");
    AtspmEvent e;
    e.signal = f[0];
    const std::int64_t days = days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) - kEpochDays;
    e.time_ds = days * 864000 + hh * 36000 + mm * 600 + sec * 10 + tenth;
    e.code = integer_field(f[2], file, n, "EventCode");
    e.param = integer_field(f[3], file, n, "EventParam");
    out.push_back(std::move(e));
  }
  return out;
}

AtspmRebuilt rebuild_from_atspm(const Scenario& sc, const Simulation& sim, const std::vector<AtspmEvent>& events) {
  AtspmRebuilt r;
  // Detector of each (signal, channel).
  const std::vector<int> ch = channels(sim);
  std::map<std::pair<std::string, int>, std::string> detector;
  for (std::size_t d = 0; d < ch.size(); ++d)
    if (ch[d] > 0) detector[{sim.signal(sim.detectors()[d].signal).id(), ch[d]}] = sim.detectors()[d].id;
  std::vector<std::vector<AtspmRebuilt::Green>> greens(sc.signals.size());
  struct Open {
    bool green = false;
    GreenRecord g;
    std::int64_t cycle = -1;
    int gap_code = 0;
  };
  std::map<std::string, std::size_t> index;
  for (std::size_t s = 0; s < sc.signals.size(); ++s) index[sc.signals[s].id] = s;
  std::vector<Open> open(sc.signals.size());
  for (const AtspmEvent& e : events) {
    auto it = index.find(e.signal);
    if (it == index.end()) continue;
    Open& o = open[it->second];
    const double t = static_cast<double>(e.time_ds) / 10.0;
    switch (e.code) {
      case kBeginGreen: {
        const int phase = e.param - 1;
        // Cycles count entries into the program's first phase (the cycle-locked controllers' cycle start).
        if (phase == 0) ++o.cycle;
        o.green = true;
        o.gap_code = 0;
        o.g = GreenRecord{};
        o.g.cycle = o.cycle;
        o.g.phase = phase;
        o.g.start_s = t;
        o.g.actuated = sc.signals[it->second].phases[static_cast<std::size_t>(phase)].role == PhaseRole::actuated;
        break;
      }
      case kPhaseCall:
        if (o.green) o.g.actuations_s.push_back(t - o.g.start_s);
        break;
      case kGapOut:
      case kMaxOut:
        o.gap_code = e.code;
        break;
      case kGreenTermination:
        if (!o.green) break;
        o.g.end_s = t;
        // An actuated green that ended without any counted actuation was omitted.
        o.g.termination = o.gap_code == kMaxOut      ? Termination::max_out
                          : o.g.actuations_s.empty() ? Termination::omit
                                                     : Termination::gap_out;
        if (!o.g.actuated) o.g.termination = Termination::omit;
        greens[it->second].push_back({e.signal, o.g});
        o.green = false;
        break;
      case kDetectorOn:
      case kDetectorOff: {
        auto d = detector.find({e.signal, e.param});
        if (d != detector.end()) r.detections.push_back({d->second, e.time_ds, e.code == kDetectorOn});
        break;
      }
      default:
        break;
    }
  }
  for (auto& g : greens)
    for (auto& x : g) r.greens.push_back(std::move(x));
  return r;
}

}  // namespace sasim::sim::io
