# Scenario (docs/scenarios.md): team play and a robot cut off from its team, checked by the controller's expects (team_play.gcs).
# The thesis's team (blue) against the baseline (red), 4 v 4, on the real-time clock: the
# network's clocks (leases, discovery) are wall time, so the script's deadlines are too.
match: {clock: realtime, seed: 7, fault_injection: true}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
# The half is long enough for the script's longest waits; its `finish` ends the game.
game: {half_duration_s: 240, halves: 1, initial_s: 0, ready_s: 2, set_s: 1}
