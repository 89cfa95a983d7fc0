#include <fourlegs/experiments/dodge.hpp>
#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/experiments/spin_tracking.hpp>

namespace fourlegs::experiments {

const std::vector<Experiment>& all_experiments() {
  static const std::vector<Experiment> experiments{
      {"spin-tracking",
       "2.4.1, Tables 2.2/2.3: spin to find the ball and track it, with and without the heading clip, 50 to 250 cm", 50,
       run_spin_tracking},
      {"dodge", "4.4.2, Table 4.3: grab dribble straight at a stationary robot 40 or 50 cm beyond the ball, and dodge",
       50, run_dodge},
  };
  return experiments;
}

}  // namespace fourlegs::experiments
