# Scenario (docs/scenarios.md): the simulator stalls for 1 s of wall time (sim_stall.gcs).
match: {clock: realtime, seed: 19, fault_injection: true}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game: {half_duration_s: 60, halves: 1, initial_s: 0, ready_s: 2, set_s: 1}
