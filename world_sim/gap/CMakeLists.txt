# The reality gap (docs/simulator.md, "The reality gap"): the parameters of the simulator's
# models of what a real ERS-7 does that an ideal simulator would not, with their sources. Pure
# standard library, so the match config (runtime) reads them without the simulator's libraries.
fourlegs_add_module(fourlegs_reality_gap
  SOURCES src/reality_gap.cpp)
