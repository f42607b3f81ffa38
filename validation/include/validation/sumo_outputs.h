#pragma once
// Readers for the SUMO 1.15 output files the cross-checks compare: fcd-output, tripinfo-output
// (with emissions), the SaveTLSSwitchStates / SaveTLSSwitchTimes files and instantInductionLoop
// output. Each throws std::runtime_error naming the file when it cannot be parsed.
#include <filesystem>
#include <string>
#include <vector>

namespace sasim::validation {

/// One vehicle at one step, as fcd-output prints it (state after the movement of `step`).
struct FcdRow {
  long step = 0;
  std::string vehicle;
  std::string lane;
  double pos_m = 0.0;
  double speed_mps = 0.0;
};

/// One tripinfo element; arrival_s < 0 for a vehicle still driving at the end.
struct SumoTrip {
  std::string id;
  double depart_s = 0.0;
  double depart_delay_s = 0.0;
  double arrival_s = -1.0;
  double duration_s = 0.0;
  double waiting_time_s = 0.0;
  int waiting_count = 0;
  double time_loss_s = 0.0;
  double fuel_mg = 0.0;
  double speed_factor = 1.0;
};

/// A signal showing a new state from `time_s` on.
struct TlsStateChange {
  double time_s = 0.0;
  std::string signal;
  int phase = 0;
  std::string state;
};

/// A green interval of one movement (SaveTLSSwitchTimes).
struct TlsGreen {
  std::string signal;
  std::string from_lane;
  std::string to_lane;
  double begin_s = 0.0;
  double end_s = 0.0;
};

/// A vehicle's front reaching (entered) or its back leaving a loop.
struct LoopCrossing {
  std::string detector;
  std::string vehicle;
  double time_s = 0.0;
  bool entered = true;
};

std::vector<FcdRow> read_fcd(const std::filesystem::path& p);
std::vector<SumoTrip> read_tripinfo(const std::filesystem::path& p);
/// Only the changes: a line repeating the signal's previous state is dropped.
std::vector<TlsStateChange> read_tls_states(const std::filesystem::path& p);
std::vector<TlsGreen> read_tls_switches(const std::filesystem::path& p);
/// Enter and leave lines (not "stay"), with the times as SUMO prints them.
std::vector<LoopCrossing> read_instant_loops(const std::filesystem::path& p);

}  // namespace sasim::validation
