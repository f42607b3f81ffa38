#include "study/shard.h"

#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <toml++/toml.h>

#include "sim/io/results.h"
#include "sim/io/scenario_file.h"

namespace sasim::study {
namespace {

namespace fs = std::filesystem;

// The shard file carries every measure write_study reads. A member added to these structs must
// be added to the field lists below as well, or a merged study would silently lose it.
static_assert(sizeof(SignalMeasures) == 776,
              "SignalMeasures changed: add the new member to fields(SignalMeasures) in shard.cpp");
static_assert(sizeof(TwinMeasures) == 368,
              "TwinMeasures changed: add the new member to fields(TwinMeasures) in shard.cpp");
static_assert(sizeof(SpatRow) == 72, "SpatRow changed: check that it is still written whole in shard.cpp");
static_assert(sizeof(VehicleCrossing) == 72, "VehicleCrossing changed: check that it is still written whole");
static_assert(std::is_trivially_copyable_v<SpatRow> && std::is_trivially_copyable_v<FuelBySegment> &&
                  std::is_trivially_copyable_v<VehicleCrossing>,
              "written as raw bytes in shard.cpp");

template <class Io, class S>
void fields(Io& io, S& s) {  // S: SignalMeasures or const SignalMeasures
  io(s.signal);
  io(s.equipped_crossing), io(s.mismatches), io(s.earlier), io(s.labelled), io(s.correct), io(s.false_pass),
      io(s.false_wait);
  io(s.accuracy), io(s.mismatch_accuracy);
  io(s.advised_crossing), io(s.advised_mismatches), io(s.advised_accuracy);
  io(s.err_a_s), io(s.err_b08_s), io(s.err_b01_s), io(s.err_oracle_s);
  io(s.omit), io(s.gap_out), io(s.max_out), io(s.greens);
  io(s.omit_off), io(s.gap_out_off), io(s.max_out_off), io(s.greens_off);
  io(s.pog), io(s.pog_off);
  io(s.pog_projected), io(s.pog_projected_off);
  for (std::size_t t = 0; t < 2; ++t) io.vec(s.pcd_arrivals[t]), io.vec(s.pcd_cycles[t]);
  io.vec(s.crossings);
  io.pod(s.spat_abs_err_s), io.pod(s.spat_n);
  io(s.mean_green_s), io(s.mean_green_off_s);
}

template <class Io, class M>
void twin_fields(Io& io, M& m) {  // M: TwinMeasures or const TwinMeasures
  io.count(m.signals);
  for (auto& s : m.signals) fields(io, s);
  io.pod(m.fuel_advised), io.pod(m.fuel_ordinary);
  io(m.equipped), io(m.ordinary);
  io(m.fuel_equipped_sas_g), io(m.fuel_equipped_off_g), io(m.fuel_ordinary_sas_g), io(m.fuel_ordinary_off_g);
  io(m.advised), io(m.fuel_advised_sas_g), io(m.fuel_advised_off_g);
  io(m.tt_equipped_sas_s), io(m.tt_equipped_off_s), io(m.tt_ordinary_sas_s), io(m.tt_ordinary_off_s);
  io(m.replans), io(m.vehicle_steps);
}

/// Raw bytes of the host's representation: the merge runs where the shards were made (the
/// manifest records the byte order), and doubles must come back bit for bit.
struct Writer {
  std::ostream& os;
  template <class T>
  void raw(const T& x) {
    os.write(reinterpret_cast<const char*>(&x), sizeof x);
  }
  void operator()(std::int64_t x) { raw(x); }
  void operator()(double x) { raw(x); }
  void operator()(const std::string& s) {
    raw(static_cast<std::uint64_t>(s.size()));
    os.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void operator()(const std::vector<double>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
    os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  }
  template <class T>
  void count(const std::vector<T>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
  }
  /// A value without pointers, as its bytes.
  template <class T>
  void pod(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(x);
  }
  /// A vector of such values: its length, then its elements' bytes.
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(static_cast<std::uint64_t>(v.size()));
    os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
};

struct Reader {
  const std::string& bytes;
  std::size_t at = 0;
  std::string file;
  void need(std::size_t n) {
    if (bytes.size() - at < n) throw std::runtime_error(file + ": truncated at byte " + std::to_string(at));
  }
  template <class T>
  void raw(T& x) {
    need(sizeof x);
    std::memcpy(&x, bytes.data() + at, sizeof x);
    at += sizeof x;
  }
  std::size_t size() {
    std::uint64_t n = 0;
    raw(n);
    // A length can never exceed what is left of the file: guards against reading garbage.
    if (n > bytes.size() - at) throw std::runtime_error(file + ": corrupt length at byte " + std::to_string(at));
    return static_cast<std::size_t>(n);
  }
  void operator()(std::int64_t& x) { raw(x); }
  void operator()(double& x) { raw(x); }
  void operator()(std::string& s) {
    const std::size_t n = size();
    s.assign(bytes.data() + at, n);
    at += n;
  }
  void operator()(std::vector<double>& v) {
    const std::size_t n = size();
    need(n * sizeof(double));
    v.resize(n);
    if (n) std::memcpy(v.data(), bytes.data() + at, n * sizeof(double));  // data() may be null when empty
    at += n * sizeof(double);
  }
  template <class T>
  void count(std::vector<T>& v) {
    v.resize(size());
  }
  template <class T>
  void pod(T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(x);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t n = size();
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
};

/// The detail replication's SPaT broadcasts and ATSPM logs of one cell.
template <class Io, class Spat, class Events>
void detail_fields(Io& io, Spat& spat, Events& events) {
  io.vec(spat);
  for (auto& log : events) {
    io.count(log);
    for (auto& e : log) io(e.signal), io.pod(e.time_ds), io.pod(e.code), io.pod(e.param);
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// FNV-1a: a fingerprint of the study and network files, so shards of different inputs are
/// told apart (not a security measure).
std::string fingerprint(const fs::path& p) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : slurp(p)) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

constexpr std::int64_t kFormat = 2;  // 2: advised_crossing, advised_mismatches

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

std::string toml_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}

/// A double as TOML text that reads back to the same value.
std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

[[noreturn]] void fail(const fs::path& file, const toml::node* n, const std::string& field, const std::string& msg) {
  sim::ScenarioIssue i;
  i.where.file = file.string();
  i.where.line = n ? static_cast<int>(n->source().begin.line) : 0;
  i.field = field;
  i.message = msg;
  throw sim::io::ScenarioError({i});
}

/// What a manifest says, with the nodes for error messages.
struct Manifest {
  fs::path file;
  toml::table root;
  std::string study, study_file, study_hash, network_hash, byte_order;
  std::int64_t replications = 0, seed = 0, detail_replication = 0, index = 0, count = 0, vehicle_steps = 0;
  double duration_s = 0.0, wall_s = 0.0;
  std::vector<std::size_t> items;
  const toml::node* node(const char* key) const { return root["shard"][key].node(); }
};

Manifest read_manifest(const fs::path& dir) {
  Manifest m;
  m.file = dir / kShardManifest;
  if (!fs::exists(m.file))
    fail(m.file, nullptr, "shard", "not a shard folder (no " + std::string(kShardManifest) + ")");
  try {
    m.root = toml::parse_file(m.file.string());
  } catch (const toml::parse_error& e) {
    sim::ScenarioIssue i;
    i.where = {m.file.string(), static_cast<int>(e.source().begin.line)};
    i.field = "syntax";
    i.message = std::string(e.description());
    throw sim::io::ScenarioError({i});
  }
  const toml::table* t = m.root["shard"].as_table();
  if (!t) fail(m.file, nullptr, "shard", "a [shard] table is required");
  auto str = [&](const char* key) {
    const toml::node* n = t->get(key);
    if (!n || !n->is_string()) fail(m.file, n ? n : t, std::string("shard.") + key, "expected a string");
    return *n->value<std::string>();
  };
  auto integer = [&](const char* key) {
    const toml::node* n = t->get(key);
    if (!n || !n->is_integer()) fail(m.file, n ? n : t, std::string("shard.") + key, "expected an integer");
    return *n->value<std::int64_t>();
  };
  if (integer("format") != kFormat)
    fail(m.file, t->get("format"), "shard.format", "written by another version of sasim");
  m.study = str("study");
  m.study_file = str("study_file");
  m.study_hash = str("study_fnv1a");
  m.network_hash = str("network_fnv1a");
  m.byte_order = str("byte_order");
  m.replications = integer("replications");
  m.seed = integer("seed");
  m.detail_replication = integer("detail_replication");
  m.index = integer("index");
  m.count = integer("count");
  m.vehicle_steps = integer("vehicle_steps");
  const toml::node* duration = t->get("duration_s");
  if (!duration || !duration->is_floating_point())
    fail(m.file, duration ? duration : t, "shard.duration_s", "expected a number");
  m.duration_s = *duration->value<double>();
  if (const toml::node* n = t->get("wall_s")) m.wall_s = n->value_or(0.0);
  if (m.count < 1 || m.index < 0 || m.index >= m.count)
    fail(m.file, t->get("index"), "shard.index", "must lie in [0, count)");
  const toml::array* items = t->get("items") ? t->get("items")->as_array() : nullptr;
  if (!items) fail(m.file, t, "shard.items", "expected an array of item indices");
  for (const toml::node& e : *items) {
    auto v = e.value<std::int64_t>();
    if (!v || *v < 0) fail(m.file, &e, "shard.items", "expected a non-negative integer");
    m.items.push_back(static_cast<std::size_t>(*v));
  }
  return m;
}

}  // namespace

ShardSlice parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& s, const char* what) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("--shard " + text + ": " + what + " must be a non-negative integer (expected K/N)");
    return static_cast<std::size_t>(std::stoull(s));
  };
  if (slash == std::string::npos) throw std::invalid_argument("--shard " + text + ": expected K/N, e.g. 0/4");
  ShardSlice s;
  s.index = number(text.substr(0, slash), "K");
  s.count = number(text.substr(slash + 1), "N");
  if (s.count < 1) throw std::invalid_argument("--shard " + text + ": N must be at least 1");
  if (s.index >= s.count)
    throw std::invalid_argument("--shard " + text + ": K must be below N (slices are numbered 0 to N-1)");
  return s;
}

void write_shard(const StudyResult& r, const fs::path& dir) {
  const std::vector<WorkItem> items = work_items(r.spec);
  sim::io::AtomicFileSet files(dir);
  std::ostream& os = files.open(kShardData);
  Writer w{os};
  for (std::size_t i : r.items) {
    w(static_cast<std::int64_t>(i));
    for (std::size_t c = 0; c < r.cells.size(); ++c) {
      if (r.cells[c].demand != items[i].demand || r.cells[c].accel != items[i].accel) continue;
      w(static_cast<std::int64_t>(c));
      twin_fields(w, r.measures[c][items[i].rep]);
      const auto& fuel = r.crossing_fuel_g[c][items[i].rep];
      w.count(fuel);
      for (const auto& f : fuel) w(f[0]), w(f[1]);
      if (items[i].rep == r.spec.detail_replication) detail_fields(w, r.detail_spat[c], r.detail_events[c]);
    }
  }
  std::ostream& m = files.open(kShardManifest);
  m << "# A slice of a study, written by `sasim study --shard`; `sasim study merge` combines the slices.\n[shard]\n"
    << "format = " << kFormat << "\n"
    << "study = " << toml_string(r.spec.name) << "\n"
    << "study_file = " << toml_string(fs::absolute(r.spec.file).lexically_normal().string()) << "\n"
    << "study_fnv1a = \"" << fingerprint(r.spec.file) << "\"\n"
    << "network_fnv1a = \"" << fingerprint(r.spec.network) << "\"\n"
    << "byte_order = \"" << (little_endian() ? "little" : "big") << "\"\n"
    << "replications = " << r.spec.replications << "\n"
    << "seed = " << r.spec.seed << "\n"
    << "detail_replication = " << r.spec.detail_replication << "\n"
    << "duration_s = " << exact(r.spec.duration_s) << "\n"
    << "index = " << r.shard.index << "\n"
    << "count = " << r.shard.count << "\n"
    << "vehicle_steps = " << r.vehicle_steps << "\n"
    << "wall_s = " << sim::io::fixed(r.wall_s, 3) << "\n"
    << "items = [";
  for (std::size_t k = 0; k < r.items.size(); ++k) m << (k ? ", " : "") << r.items[k];
  m << "]\n";
  files.commit();
}

StudyResult merge_shards(const std::vector<fs::path>& dirs, const std::optional<fs::path>& study_file) {
  if (dirs.empty()) throw std::invalid_argument("merge: no shard folders given");
  std::vector<Manifest> ms;
  for (const fs::path& d : dirs) ms.push_back(read_manifest(d));
  const Manifest& first = ms.front();
  const std::string here = little_endian() ? "little" : "big";
  // Every shard must come from the same study inputs and the same slicing.
  for (const Manifest& m : ms) {
    auto same = [&](bool ok, const char* key, const std::string& what) {
      if (!ok)
        fail(m.file, m.node(key), std::string("shard.") + key,
             what + " differs from " + first.file.string() + ": the folders are shards of different studies");
    };
    same(m.study == first.study, "study", "the study name");
    same(m.study_hash == first.study_hash, "study_fnv1a", "the study file");
    same(m.network_hash == first.network_hash, "network_fnv1a", "the network file");
    same(m.replications == first.replications, "replications", "the number of replications");
    same(m.seed == first.seed, "seed", "the seed");
    same(m.detail_replication == first.detail_replication, "detail_replication", "the detail replication");
    same(m.duration_s == first.duration_s, "duration_s", "the simulated duration");
    if (m.count != first.count)
      fail(m.file, m.node("count"), "shard.count",
           "slices of " + std::to_string(m.count) + " and of " + std::to_string(first.count) + " (" +
               first.file.string() + ") cannot be merged");
    if (m.byte_order != here)
      fail(m.file, m.node("byte_order"), "shard.byte_order", "written on a " + m.byte_order + "-endian machine");
  }
  std::map<std::int64_t, const Manifest*> by_index;
  for (const Manifest& m : ms) {
    auto [it, fresh] = by_index.emplace(m.index, &m);
    if (!fresh)
      fail(m.file, m.node("index"), "shard.index",
           "slice " + std::to_string(m.index) + "/" + std::to_string(m.count) + " is also in " +
               it->second->file.string());
  }
  std::string missing;
  for (std::int64_t k = 0; k < first.count; ++k)
    if (!by_index.count(k))
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.count);
  if (!missing.empty()) fail(first.file, first.node("count"), "shard.count", "missing slice(s) " + missing);

  const fs::path file = study_file.value_or(fs::path(first.study_file));
  if (!fs::exists(file))
    fail(first.file, first.node("study_file"), "shard.study_file",
         "no such file: " + file.string() + " (give it with --study)");
  StudySpec spec = load_study(file);
  // What `sasim study` may override on its command line comes from the shards.
  spec.replications = static_cast<std::size_t>(first.replications);
  spec.duration_s = first.duration_s;
  spec.detail_replication = static_cast<std::size_t>(first.detail_replication);
  if (fingerprint(file) != first.study_hash)
    fail(first.file, first.node("study_fnv1a"), "shard.study_fnv1a",
         file.string() + " is not the study file the shards ran (it changed)");
  if (fingerprint(spec.network) != first.network_hash)
    fail(first.file, first.node("network_fnv1a"), "shard.network_fnv1a",
         spec.network.string() + " is not the network the shards ran (it changed)");
  if (static_cast<std::int64_t>(spec.seed) != first.seed)
    fail(first.file, first.node("seed"), "shard.seed", "the study file's seed differs from the shards'");

  StudyResult res;
  res.spec = spec;
  res.network = sim::io::load_scenario_file(spec.network);
  res.signals = served_signals(res.network);
  res.cells = grid_cells(spec);
  res.measures.assign(res.cells.size(), std::vector<TwinMeasures>(spec.replications));
  res.crossing_fuel_g.assign(res.cells.size(), std::vector<std::vector<std::array<double, 2>>>(spec.replications));
  res.detail_spat.assign(res.cells.size(), {});
  res.detail_events.assign(res.cells.size(), {});
  res.shard = {0, 1};
  const std::vector<WorkItem> items = work_items(spec);
  std::vector<int> seen(items.size(), 0);
  for (const Manifest& m : ms) {
    const ShardSlice slice{static_cast<std::size_t>(m.index), static_cast<std::size_t>(m.count)};
    for (std::size_t i : m.items)
      if (i >= items.size() || !slice.holds(i))
        fail(m.file, m.node("items"), "shard.items", "item " + std::to_string(i) + " does not belong to this slice");
    const fs::path data = m.file.parent_path() / kShardData;
    const std::string bytes = slurp(data);
    Reader rd{bytes, 0, data.string()};
    for (std::size_t i : m.items) {
      std::int64_t id = -1;
      rd(id);
      if (id != static_cast<std::int64_t>(i))
        throw std::runtime_error(data.string() + ": item " + std::to_string(i) + " expected, found " +
                                 std::to_string(id));
      ++seen[i];
      for (std::size_t c = 0; c < res.cells.size(); ++c) {
        if (res.cells[c].demand != items[i].demand || res.cells[c].accel != items[i].accel) continue;
        std::int64_t cell = -1;
        rd(cell);
        if (cell != static_cast<std::int64_t>(c))
          throw std::runtime_error(data.string() + ": cell " + std::to_string(c) + " expected, found " +
                                   std::to_string(cell));
        twin_fields(rd, res.measures[c][items[i].rep]);
        auto& fuel = res.crossing_fuel_g[c][items[i].rep];
        rd.count(fuel);
        for (auto& f : fuel) rd(f[0]), rd(f[1]);
        if (items[i].rep == spec.detail_replication) detail_fields(rd, res.detail_spat[c], res.detail_events[c]);
      }
    }
    if (rd.at != bytes.size())
      throw std::runtime_error(data.string() + ": " + std::to_string(bytes.size() - rd.at) +
                               " bytes after the last item");
    res.vehicle_steps += m.vehicle_steps;
    res.wall_s += m.wall_s;
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (seen[i] != 1) {
      const Manifest& m = *by_index.at(static_cast<std::int64_t>(i % static_cast<std::size_t>(first.count)));
      fail(m.file, m.node("items"), "shard.items",
           "item " + std::to_string(i) + (seen[i] ? " appears more than once" : " is missing"));
    }
    res.items.push_back(i);
  }
  return res;
}

}  // namespace sasim::study
