#include "predictor/label.h"

namespace sasim::predictor {

const char* to_string(Label label) {
  switch (label) {
    case Label::pass:
      return "PASS";
    case Label::wait:
      return "WAIT";
  }
  return "?";
}

}  // namespace sasim::predictor
