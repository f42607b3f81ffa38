#pragma once
// What every fuzz harness shares: the input as a file (the readers under test take paths), and
// the rule that an input may be refused only by an error that names it. Anything else that
// escapes (std::logic_error, say from std::stoi or vector::at) is a finding: abort, so libFuzzer
// keeps the input.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include "sim/io/scenario_file.h"
#include "sim/world.h"

namespace sasim::fuzz {

/// A private folder for this process's input files.
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("sasim-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `size` bytes to `name` in the work folder and returns its path.
inline std::filesystem::path put_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = work_dir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

[[noreturn]] inline void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

/// A refusal must say where: `file:line: ` at its start.
inline void check_located(const std::string& message) {
  static const std::regex located(R"(^[^\n:]+:[0-9]+: )");
  if (!std::regex_search(message, located)) finding("refusal without location", message);
}

/// Runs `f`; a ScenarioError or std::runtime_error is a proper refusal, anything else a finding.
template <class F>
bool refused_properly(F&& f) {
  try {
    f();
    return false;
  } catch (const sim::io::ScenarioError& e) {
    for (const sim::ScenarioIssue& i : e.issues())
      if (i.where.file.empty()) finding("issue without file", sim::to_string(i));
    return true;
  } catch (const std::logic_error& e) {
    finding("logic_error escaped", e.what());
  } catch (const std::bad_alloc&) {
    finding("bad_alloc", "an input made the reader allocate without bound");
  } catch (const std::runtime_error& e) {
    check_located(e.what());
    return true;
  }
}

/// A short simulation of a valid scenario: it must end (libFuzzer's -timeout catches a hang).
inline void simulate_briefly(const sim::Scenario& s) {
  sim::RunOptions ro;
  ro.duration_s = 120;
  sim::Simulation simulation(s, ro);
  simulation.run();
  simulation.finish();
}

}  // namespace sasim::fuzz
