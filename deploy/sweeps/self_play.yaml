# The thesis's team against itself (docs/evaluation.md, "Who beats whom"): the default match of
# two 10-minute halves, lock-step, over 20 seeds. Blue and red play the same code, so neither
# colour should win significantly more; a difference would be a bias of colour, side or kick-off
# in the simulator, the controller or the code. `fourlegs sweep deploy/sweeps/self_play.yaml
# --out runs/self_play`, then `fourlegs sweep summary runs/self_play` (about 55 minutes of the two
# cores of the reference machine).
name: self_play
base: ../config/default_match.yaml
seeds: 1-20
jobs: 1
slurm:
  cpus_per_task: 2
  time_limit: "00:30:00"
variants:
  - name: thesis-vs-thesis
    blue: thesis
    red: thesis
