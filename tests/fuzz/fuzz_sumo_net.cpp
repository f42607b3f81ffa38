// libFuzzer harness: the SUMO network reader (import-sumo NET.net.xml), with and without making
// every signal time-gap actuated. An imported scenario that validates must simulate.
#include "fuzz_common.h"
#include "sim/io/sumo_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sasim;
  const std::filesystem::path net = fuzz::put_file("fuzz.net.xml", data, size);
  for (const bool time_gap : {false, true}) {
    sim::io::SumoFiles files;
    files.net = net;
    sim::io::SumoImportOptions o;
    if (time_gap) o.time_gap_signals = {"all"};
    sim::io::SumoImport imp;
    if (fuzz::refused_properly([&] { imp = sim::io::import_sumo(files, o); })) continue;
    if (!sim::validate(imp.scenario).empty()) continue;
    fuzz::simulate_briefly(imp.scenario);
  }
  return 0;
}
