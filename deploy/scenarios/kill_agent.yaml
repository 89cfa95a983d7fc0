# Scenario (docs/scenarios.md): kill -9 of a robot, then its restart (kill_agent.gcs).
match: {clock: realtime, seed: 13, fault_injection: true}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game: {half_duration_s: 75, halves: 1, initial_s: 0, ready_s: 2, set_s: 1}
