#pragma once
// Random numbers. Two disciplines behind one interface:
//  - keyed: every draw is a pure function of (seed, replication, vehicle or flow, purpose, counter),
//    so a change in one vehicle's behaviour never shifts another vehicle's draws (common random
//    numbers for twin runs), and the result does not depend on evaluation order or thread count;
//  - sumo: the std::mt19937 generators exactly as SUMO 1.15 seeds and consumes them.
#include <cstdint>
#include <algorithm>
#include <cmath>
#include <random>

namespace sasim::sim {

/// What a draw is for; part of the key so streams of different purposes never overlap.
enum class Purpose : std::uint64_t {
  arrival = 1,       ///< flow: does a vehicle depart this step
  speed_factor = 2,  ///< vehicle: its speed factor
  dawdle = 3,        ///< vehicle: driver imperfection each step
  route = 4,         ///< vehicle: turning choices
  equipped = 5,      ///< vehicle: does it carry the SAS
  accel = 6,         ///< vehicle: its maximum acceleration when drawn from a range
  depart_lane = 7,   ///< vehicle: departLane="random", one draw per insertion attempt
};

/// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Key of one random stream.
struct StreamKey {
  std::uint64_t seed = 0;
  std::uint64_t replication = 0;
  std::uint64_t entity = 0;  ///< vehicle key or flow index
  Purpose purpose = Purpose::dawdle;
};

/// Hash of a stream's key; a stream's words are mix64(prefix ^ counter).
constexpr std::uint64_t keyed_prefix(const StreamKey& k) {
  std::uint64_t h = mix64(k.seed ^ 0x5a5153494d000000ULL);
  h = mix64(h ^ k.replication);
  h = mix64(h ^ k.entity);
  return mix64(h ^ static_cast<std::uint64_t>(k.purpose));
}

/// The `counter`-th 64-bit word of a keyed stream.
constexpr std::uint64_t keyed_bits(const StreamKey& k, std::uint64_t counter) {
  return mix64(keyed_prefix(k) ^ counter);
}

/// Uniform in [0, 1) from a precomputed stream prefix (same value as keyed_uniform).
constexpr double keyed_uniform_from_prefix(std::uint64_t prefix, std::uint64_t counter) {
  return static_cast<double>(mix64(prefix ^ counter) >> 11) * 0x1.0p-53;
}

/// Uniform in [0, 1) with 53 random bits.
constexpr double keyed_uniform(const StreamKey& k, std::uint64_t counter) {
  return static_cast<double>(keyed_bits(k, counter) >> 11) * 0x1.0p-53;
}

/// A sequential view of a keyed stream, for draws that need a variable number of words.
class KeyedStream {
 public:
  explicit KeyedStream(StreamKey key, std::uint64_t first_counter = 0) : key_(key), next_(first_counter) {}
  /// Next uniform in [0, 1).
  double uniform() { return keyed_uniform(key_, next_++); }
  /// Next 64-bit word.
  std::uint64_t bits() { return keyed_bits(key_, next_++); }

 private:
  StreamKey key_;
  std::uint64_t next_;
};

/// SUMO's RandHelper::rand: one 32-bit word of mt19937 scaled to [0, 1).
inline double sumo_uniform(std::mt19937& rng) { return static_cast<double>(rng()) / 4294967296.0; }

/// SUMO's RandHelper::randNorm (polar method with the log rounded to 1e-14), drawing uniforms from `next`.
template <class UniformSource>
double polar_normal(double mean, double dev, UniformSource&& next) {
  double u = 0.0, q = 0.0;
  do {
    u = next() * 2.0 - 1;
    const double v = next() * 2.0 - 1;
    q = u * u + v * v;
  } while (q == 0.0 || q >= 1.0);
  const double log_rounded = std::ceil(std::log(q) * 1e14) / 1e14;
  return mean + dev * u * std::sqrt(-2 * log_rounded / q);
}

/// SUMO's roundDecimal: half away from zero to `digits` decimals.
double round_decimal(double x, int digits);

/// A speed factor from normc(mean, dev, min, max): re-drawn until inside [min, max], then
/// rounded to 4 decimals as SUMO does (gPrecisionRandom).
template <class UniformSource>
double draw_speed_factor(double mean, double dev, double min, double max, UniformSource&& next) {
  if (dev <= 0.0) return round_decimal(std::max(0.0, mean), 4);
  double v = polar_normal(mean, dev, next);
  while (v < min || v > max) v = polar_normal(mean, dev, next);
  return round_decimal(std::max(0.0, v), 4);
}

}  // namespace sasim::sim
