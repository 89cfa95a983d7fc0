fourlegs_add_test(player_test PREFIX player LABEL unit SOURCES locomotion_test.cpp player_test.cpp
  LINK fourlegs_player)
