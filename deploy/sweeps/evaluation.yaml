# The evaluation (docs/evaluation.md) as a sweep: the thesis's team (blue) against the baseline
# (red: fixed roles, chase and paw kick, no grabbing), the default match of two 10-minute halves,
# lock-step, over 20 seeds. `fourlegs sweep deploy/sweeps/evaluation.yaml --out runs/evaluation`,
# then `fourlegs sweep summary runs/evaluation`. A match takes about 2.5 minutes of the two cores
# of the reference machine, so jobs: 1 there; give more on a bigger machine (--jobs N).
name: evaluation
base: ../config/default_match.yaml
seeds: 1-20
jobs: 1
slurm:
  cpus_per_task: 2
  time_limit: "00:30:00"
variants:
  - name: thesis-vs-baseline
    blue: thesis
    red: baseline
