#pragma once
// The verdict a predictor gives a vehicle approaching an actuated green.
#include <cstdint>

namespace sasim::predictor {

/// PASS: expected to clear the stop line in the current green; WAIT: advised to aim for the next.
enum class Label : std::uint8_t { pass, wait };

/// "PASS" or "WAIT".
const char* to_string(Label label);

}  // namespace sasim::predictor
