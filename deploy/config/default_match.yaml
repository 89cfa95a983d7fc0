# The default match: the thesis's team (blue) against the baseline (red), 4 v 4,
# two halves of 10 minutes of simulated time, lock-step clock.
match:
  clock: lockstep
  seed: 1
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game:
  half_duration_s: 600
  halves: 2
