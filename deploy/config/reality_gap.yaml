# The default match with the simulator's reality gap on at its calibrated values (motion blur,
# head servo latency, acceleration and overshoot; docs/simulator.md, "The reality gap").
reality_gap:
  calibrated: true
