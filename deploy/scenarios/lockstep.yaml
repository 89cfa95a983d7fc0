# Scenario (docs/scenarios.md): the lock-step clock (DESIGN.md, "Clock modes") under two whole
# teams, checked by lockstep.gcs and by the simulator's status: every frame waited for every
# robot's answer. The processes are those of the optimised build: the barrier's timeout is
# generous, so a frozen slot means a robot that stopped answering, not a loaded machine.
match: {clock: lockstep, seed: 3}
teams:
  blue: {robots: 4, behaviour: thesis}
  red: {robots: 4, behaviour: baseline}
game: {half_duration_s: 4, halves: 2, initial_s: 1, ready_s: 1, set_s: 1}
sim: {frame_timeout_ms: 2000}
