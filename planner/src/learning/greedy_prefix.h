// The start of the greedy walk that training has settled: a route s_0 = start, s_1, ..., s_L
// such that at every step i < L the greedy choice from s_i (with s_0..s_i visited) is s_{i+1},
// and the update of entry (s_i, s_{i+1}) maps it to itself in every table. An episode whose first
// k <= L steps are greedy drives exactly these k steps and leaves every table as it was, so they
// need not be computed. Late in training most updates change nothing (an often-taken entry has
// settled on the float its update rounds back to), and an episode's greedy steps before its
// first exploration are 79 % of all steps on 20 sites and 16 % on 500 (the study's settings).
//
// The learner extends the prefix by one step when an episode reaches its end greedily and that
// step's updates change nothing, and cuts it where a changed entry might alter a step: the step's
// own entry, an entry that may now be chosen instead, or the row its bootstrap reads.
#pragma once

#include <vector>

namespace romie::planner {

class GreedyPrefix {
 public:
  GreedyPrefix(int n, int start) : site_(n), cost_(n), key_(n), position_(n, -1) {
    site_[0] = start, cost_[0] = 0, position_[start] = 0;
  }

  int steps() const { return steps_; }
  // s_i, for i <= steps()
  int site(int i) const { return site_[i]; }
  // s_0 .. s_steps(), then stale entries: a whole route once steps() is n - 1
  const std::vector<int>& route() const { return site_; }
  // the summed rewards of the first i steps, added up in their order (as an episode adds them)
  double reward(int i) const { return cost_[i]; }
  // i where site s is s_i; -1 when s is not on the prefix
  int position(int s) const { return position_[s]; }
  // the greedy key of step i's entry (s_i, s_{i+1}), i < steps(): kept here, as it cannot change
  // without cutting the step, so that a check need not read the table
  float key(int i) const { return key_[i]; }

  // step steps() -> s is settled, its entry's key `key`; `reward` is the summed rewards up to and
  // including it
  void extend(int s, float key, double reward) {
    key_[steps_] = key;
    ++steps_;
    site_[steps_] = s, cost_[steps_] = reward, position_[s] = steps_;
  }
  // keeps only the first `steps` steps
  void truncate(int steps) {
    for (; steps_ > steps; --steps_) position_[site_[steps_]] = -1;
  }

 private:
  std::vector<int> site_;
  std::vector<double> cost_;
  std::vector<float> key_;
  std::vector<int> position_;
  int steps_ = 0;
};

}  // namespace romie::planner
