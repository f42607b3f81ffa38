// libFuzzer harness: the SUMO readers of what goes with a network: route files, additional
// files and actuation settings, each read against a fixed two-phase network. The first byte
// of the input chooses the reader.
#include "fuzz_common.h"
#include "sim/io/sumo_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sasim;
  if (size < 1) return 0;
  const int which = data[0] % 3;
  const std::filesystem::path file = fuzz::put_file(which == 0   ? "fuzz.rou.xml"
                                                    : which == 1 ? "fuzz.add.xml"
                                                                 : "fuzz.cfg.xml",
                                                    data + 1, size - 1);
  sim::io::SumoFiles files;
  files.net = SASIM_FUZZ_SUMO_NET;
  if (which == 0)
    files.routes.push_back(file);
  else if (which == 1)
    files.additional.push_back(file);
  else
    files.signals = file;
  sim::io::SumoImport imp;
  if (fuzz::refused_properly([&] { imp = sim::io::import_sumo(files); })) return 0;
  if (!sim::validate(imp.scenario).empty()) return 0;
  fuzz::simulate_briefly(imp.scenario);
  return 0;
}
