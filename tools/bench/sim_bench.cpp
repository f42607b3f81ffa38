// Throughput of the native simulator, one simulated hour, in vehicle-steps per second of wall
// time: the simple network at the paper's high demand (1/3 veh/s per approach) and the
// Montgomery corridor with its published demand.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/io/scenario_file.h"
#include "sim/world.h"

namespace {

sasim::sim::Scenario high_demand() {
  auto sc =
      sasim::sim::io::load_scenario_file(std::filesystem::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml");
  for (auto& f : sc.flows) f.probability_per_s = 1.0 / 3.0;
  return sc;
}

/// One simulated hour per iteration, a new seed each, counting vehicle-steps.
void run_hours(benchmark::State& state, const sasim::sim::Scenario& sc) {
  std::int64_t vehicle_steps = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    sasim::sim::RunOptions ro;
    ro.seed = seed++;
    ro.duration_s = 3600;
    sasim::sim::Simulation sim(sc, ro);
    sim.run();
    vehicle_steps += sim.counters().vehicle_steps;
    benchmark::DoNotOptimize(sim.trips().size());
  }
  state.counters["vehicle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(vehicle_steps), benchmark::Counter::kIsRate);
}

void BM_SimpleNetworkHighDemandHour(benchmark::State& state) { run_hours(state, high_demand()); }
BENCHMARK(BM_SimpleNetworkHighDemandHour)->Unit(benchmark::kMillisecond);

void BM_MontgomeryHour(benchmark::State& state) {
  run_hours(state,
            sasim::sim::io::load_scenario_file(std::filesystem::path(SASIM_SOURCE_DIR) / "networks/montgomery.toml"));
}
BENCHMARK(BM_MontgomeryHour)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
