// A planning request the planner cannot take, naming the request's field (solver, objective,
// metric, start, end, rl_params, alpha, gamma, epsilon, epsilon_decay, epsilon_min) rather than
// how a caller spells it: the CLI names its option (to_option), a scenario its key.
#pragma once

#include <string>

#include "common/input_error.h"

namespace romie::planner {

class RequestError : public InputError {
 public:
  RequestError(const std::string& field, const std::string& message) : InputError(field, 0, message), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// the command-line option of a field: rl_params -> --rl-params
inline std::string to_option(const std::string& field) {
  std::string o = "--" + field;
  for (char& c : o)
    if (c == '_') c = '-';
  return o;
}

}  // namespace romie::planner
