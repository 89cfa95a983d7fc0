# Scenario (docs/scenarios.md): kill -9 of the game controller, then its restart from the journal
# (kill_controller.gcs).
match: {clock: realtime, seed: 17, fault_injection: true}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game: {half_duration_s: 40, halves: 1, initial_s: 0, ready_s: 2, set_s: 1}
