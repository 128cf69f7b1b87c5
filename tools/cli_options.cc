#include "tools/cli_options.h"

#include <sched.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/input_error.h"

namespace romie::tools {

namespace {

std::atomic<bool> stop_requested{false};  // lock-free: a signal handler sets it
extern "C" void on_stop_signal(int) { stop_requested.store(true); }

}  // namespace

const std::atomic<bool>& catch_stop_signals() {
  struct sigaction sa = {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  return stop_requested;
}

const CLI::Validator kFinite(
    [](std::string& v) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      return end != v.c_str() && !std::isfinite(x) ? std::string("must be a finite number, got ") + v : std::string();
    },
    "FINITE");

const CLI::Validator kSeed(
    [](std::string& v) {
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
        return "must be a whole number, 0 or more, got " + v;
      errno = 0;
      std::strtoull(v.c_str(), nullptr, 10);
      return errno == ERANGE ? "must be at most 18446744073709551615, got " + v : std::string();
    },
    "SEED");

void check_budget(double time_limit, long effort) {
  if (!(time_limit > 0)) throw InputError("--time-limit", 0, "must be a positive number of seconds");
  if (effort < 0) throw InputError("--effort", 0, "must be 0 (the default) or more");
}

int threads_to_use(int threads) {
  if (threads < 0) throw InputError("--threads", 0, "must be 0 (every core this process may use) or more");
  if (threads > 0) return threads;
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (sched_getaffinity(0, sizeof cpus, &cpus) != 0) return 1;
  return std::max(1, CPU_COUNT(&cpus));
}

std::string LearningArgs::option() const {
  if (setting != "study-text") return "--rl-params";
  if (alpha) return "--alpha";
  if (gamma) return "--gamma";
  if (epsilon) return "--epsilon";
  if (epsilon_decay) return "--epsilon-decay";
  if (epsilon_min) return "--epsilon-min";
  return "";
}

planner::QLearningParams LearningArgs::params() const {
  planner::QLearningParams p = planner::learning_setting(setting);
  if (alpha) p.alpha = *alpha;
  if (gamma) p.gamma = *gamma;
  if (epsilon) p.epsilon = *epsilon;
  if (epsilon_decay) p.epsilon_decay = *epsilon_decay;
  if (epsilon_min) p.epsilon_min = *epsilon_min;
  planner::check_learning_params(p);
  return p;
}

void add_learning_options(CLI::App* app, LearningArgs& l) {
  app->add_option("--rl-params", l.setting,
                  "Q-learners' setting: study-text (alpha 0.01, gamma 0.95, epsilon 0.99, decay 0.995, the study's text) or "
                  "study-code (alpha 0.9, gamma 0.95, epsilon 0.7, decay 0.999, 2000 episodes, its published code)")
      ->capture_default_str();
  app->add_option("--alpha", l.alpha, "Q-learners' learning rate, in (0, 1] (overrides --rl-params)")->check(kFinite);
  app->add_option("--gamma", l.gamma, "Q-learners' discount, in [0, 1]")->check(kFinite);
  app->add_option("--epsilon", l.epsilon, "Q-learners' first exploration rate, in [0, 1]")->check(kFinite);
  app->add_option("--epsilon-decay", l.epsilon_decay, "factor on epsilon after every step, in (0, 1]")->check(kFinite);
  app->add_option("--epsilon-min", l.epsilon_min, "epsilon's floor, in [0, 1]")->check(kFinite);
}

}  // namespace romie::tools
