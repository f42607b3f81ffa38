// libFuzzer harness: the study reader. The study names its network relative to its own folder;
// the seeds name "net.toml", a copy of the simple intersection placed beside the input.
#include "fuzz_common.h"
#include "study/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sasim;
  static const bool network_ready = [] {
    std::filesystem::copy_file(SASIM_FUZZ_NETWORK, fuzz::work_dir() / "net.toml",
                               std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)network_ready;
  const std::filesystem::path file = fuzz::put_file("study.toml", data, size);
  fuzz::refused_properly([&] { study::load_study(file); });
  return 0;
}
