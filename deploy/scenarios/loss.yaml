# Scenario (docs/scenarios.md): team-message loss of 0, 10, 30 and 50 % (loss.gcs), beneath DDS.
match: {clock: realtime, seed: 11, fault_injection: true}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game: {half_duration_s: 135, halves: 1, initial_s: 0, ready_s: 2, set_s: 1}
