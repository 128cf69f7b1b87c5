#include "sim/mission/run_record.h"

namespace romie::sim {

const char* to_string(Phase p) {
  switch (p) {
    case Phase::Driving: return "driving";
    case Phase::Drilling: return "drilling";
    case Phase::Recovering: return "recovering";
    case Phase::Waiting: return "waiting";
  }
  return "unknown";
}

}  // namespace romie::sim
