# Field geometry, landmarks, frames, the throw-in rule and penalties of the 2005 league
# (spec/reference-facts.md). Pure rules and geometry: standard library only.
add_library(fourlegs_league STATIC
  src/angles.cpp
  src/field.cpp
  src/frames.cpp
  src/game_phase.cpp
  src/penalties.cpp
  src/kickoff.cpp
  src/throw_in.cpp
)
target_include_directories(fourlegs_league PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(fourlegs_league PUBLIC cxx_std_20)
target_compile_options(fourlegs_league PRIVATE ${FOURLEGS_WARNINGS})
