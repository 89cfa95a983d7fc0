# Field geometry, landmarks, frames, the throw-in rule and penalties of the 2005 league
# (spec/reference-facts.md), and the game's vocabulary: robot ids and slots, game phases, roles,
# team colours, the frame period. Pure rules and geometry: standard library only.
fourlegs_add_module(fourlegs_league
  SOURCES src/angles.cpp src/field.cpp src/frames.cpp src/game_phase.cpp src/penalties.cpp src/kickoff.cpp
          src/throw_in.cpp)
target_compile_features(fourlegs_league PUBLIC cxx_std_20)
