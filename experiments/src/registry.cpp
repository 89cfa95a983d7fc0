#include <fourlegs/experiments/attacker.hpp>
#include <fourlegs/experiments/dodge.hpp>
#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/experiments/line_up.hpp>
#include <fourlegs/experiments/spin_tracking.hpp>

namespace fourlegs::experiments {

const std::vector<Experiment>& all_experiments() {
  static const std::vector<Experiment> experiments{
      {"spin-tracking",
       "2.4.1, Tables 2.2/2.3: spin to find the ball and track it, with and without the heading clip, 50 to 250 cm", 50,
       run_spin_tracking},
      {"attacker-3min",
       "3.4.1 and 6.6.1, Tables 3.1/6.1/6.2: one attacker for 3 minutes on the attacking half, with and without a "
       "goalie; goals and grab success, failure and hesitation",
       10, run_attacker},
      {"line-up",
       "4.4.1, Tables 4.1/4.2: grab a ball outside the goal box and line up with the best gap beside a stationary "
       "robot, by turning only or by dribbling, within the 3 s holding rule",
       54, run_line_up},
      {"dodge", "4.4.2, Table 4.3: grab dribble straight at a stationary robot 40 or 50 cm beyond the ball, and dodge",
       50, run_dodge},
  };
  return experiments;
}

}  // namespace fourlegs::experiments
