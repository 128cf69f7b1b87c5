#include "planner/learning_params.h"

#include <sstream>

#include "common/input_error.h"
#include "planner/request_error.h"

namespace romie::planner {
namespace {

bool same_setting(const QLearningParams& a, const QLearningParams& b) {
  return a.alpha == b.alpha && a.gamma == b.gamma && a.epsilon == b.epsilon && a.epsilon_decay == b.epsilon_decay &&
         a.epsilon_min == b.epsilon_min;
}

// lo < v <= hi (open_low) or lo <= v <= hi; false for NaN
bool within(double v, double lo, double hi, bool open_low) { return (open_low ? v > lo : v >= lo) && v <= hi; }

}  // namespace

QLearningParams study_text_params() { return {}; }

QLearningParams study_code_params() {
  QLearningParams p;
  p.alpha = 0.9;
  p.gamma = 0.95;
  p.epsilon = 0.7;
  p.epsilon_decay = 0.999;
  p.epsilon_min = 0.01;
  p.episodes = 2000;
  return p;
}

std::optional<QLearningParams> find_learning_setting(const std::string& name) {
  if (name == "study-text") return study_text_params();
  if (name == "study-code") return study_code_params();
  return std::nullopt;
}

QLearningParams learning_setting(const std::string& name) {
  if (const auto p = find_learning_setting(name)) return *p;
  throw RequestError("rl_params", "must be study-text or study-code, not '" + name + "'");
}

std::string describe(const QLearningParams& p) {
  if (same_setting(p, study_text_params())) return "study-text";
  if (same_setting(p, study_code_params())) return "study-code";
  std::ostringstream o;
  o << "alpha " << p.alpha << ", gamma " << p.gamma << ", epsilon " << p.epsilon << ", decay " << p.epsilon_decay
    << ", floor " << p.epsilon_min;
  return o.str();
}

void check_learning_params(const QLearningParams& p) {
  auto out_of = [](const char* field, double v, const char* range) {
    std::ostringstream o;
    o << "must be in " << range << ", got " << v;
    throw RequestError(field, o.str());
  };
  if (!within(p.alpha, 0, 1, true)) out_of("alpha", p.alpha, "(0, 1]");
  if (!within(p.gamma, 0, 1, false)) out_of("gamma", p.gamma, "[0, 1]");
  if (!within(p.epsilon, 0, 1, false)) out_of("epsilon", p.epsilon, "[0, 1]");
  if (!within(p.epsilon_decay, 0, 1, true)) out_of("epsilon_decay", p.epsilon_decay, "(0, 1]");
  if (!within(p.epsilon_min, 0, 1, false)) out_of("epsilon_min", p.epsilon_min, "[0, 1]");
}

}  // namespace romie::planner
