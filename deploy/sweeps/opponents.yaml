# Who beats whom (docs/evaluation.md): the thesis's team against the strong opponent (a team that
# plays back, league/behaviour.hpp) and against the baseline, and the strong opponent against the
# baseline, lock-step, over 10 seeds, in matches of two 5-minute halves. `fourlegs sweep
# deploy/sweeps/opponents.yaml --out runs/opponents`, then `fourlegs sweep summary runs/opponents`
# (about 45 minutes of the two cores of the reference machine). The thesis against the baseline
# in full matches is deploy/sweeps/evaluation.yaml, against itself deploy/sweeps/self_play.yaml.
name: opponents
base: ../config/default_match.yaml
seeds: 1-10
jobs: 1
config:
  game: {half_duration_s: 300}
slurm:
  cpus_per_task: 2
  time_limit: "00:30:00"
variants:
  - name: thesis-vs-strong
    blue: thesis
    red: strong
  - name: strong-vs-baseline
    blue: strong
    red: baseline
  - name: thesis-vs-baseline
    blue: thesis
    red: baseline
