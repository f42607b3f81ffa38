// libFuzzer harness: the TOML scenario reader and validation. A valid scenario must also be
// written back to text that reads back, and must simulate (briefly) without crash or hang.
#include "fuzz_common.h"
#include "sim/io/scenario_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sasim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::Scenario s;
  const bool refused = fuzz::refused_properly([&] { s = sim::io::load_scenario_text(text, "fuzz.toml"); });
  if (refused) return 0;
  const std::string again = sim::io::write_scenario_text(s);
  try {
    sim::io::load_scenario_text(again, "written.toml");
  } catch (const sim::io::ScenarioError& e) {
    fuzz::finding("a valid scenario does not read back once written", e.what());
  }
  fuzz::simulate_briefly(s);
  return 0;
}
