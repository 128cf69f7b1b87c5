// The Q-learners' hyper-parameters, and the two settings of the study they can be given by name.
// The study's text (Section "Q-Learning", its Algorithm 1) gives alpha 0.01, gamma 0.95, epsilon
// 0.99 and decay 0.995: the default here, as issue 2 asks. Its published code
// (github.com/amgb20/Q-Learning-for-TSP) builds the agent with its class defaults instead: alpha
// 0.9, gamma 0.95, epsilon 0.7, decay 0.999, floor 0.01, trained 2000 episodes (the notebook's run
// on ity_20 shows 0/2000 episodes, and Q(0, 1) = -0.9 d(0, 1) after the first). That setting
// drives the study's reported lengths to the decimetre on ity_20, ity_50 and ity_200
// (docs/planner/BENCHMARK.md, "Beside the study").
#pragma once

#include <optional>
#include <string>

namespace romie::planner {

struct QLearningParams {
  double alpha = 0.01;
  double gamma = 0.95;
  double epsilon = 0.99;
  double epsilon_decay = 0.995;
  double epsilon_min = 0.01;
  long episodes = 0;  // <= 0: default_episodes(n, tables)
  // the episode from which the greedy choice is looked up among the rows' leaders instead of
  // scanning the row (the same choices either way); < 0: default_lists_from(n, tables)
  long lists_from = -1;
  // up to 128 sites the greedy choice is read from every row's whole order (whole_row_order.h),
  // not from leader lists; false: leader lists at every size (the same choices either way)
  bool whole_orders = true;
};

// the setting of the study's text (the default) and of its published code
QLearningParams study_text_params();
QLearningParams study_code_params();
// "study-text" or "study-code"; nothing for any other name
std::optional<QLearningParams> find_learning_setting(const std::string& name);
// the same, throwing InputError naming --rl-params for any other name
QLearningParams learning_setting(const std::string& name);
// the setting's name when its hyper-parameters are one of the two (episodes aside), else its
// values ("alpha 0.5, gamma 0.95, ...")
std::string describe(const QLearningParams& params);
// throws InputError naming the option of the first value out of range: alpha in (0, 1], gamma,
// epsilon and its floor in [0, 1], decay in (0, 1] (NaN is out of every range)
void check_learning_params(const QLearningParams& params);

}  // namespace romie::planner
