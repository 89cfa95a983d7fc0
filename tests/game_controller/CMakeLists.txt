# The controller's rules, script language and runner, journal and broadcast, network plan,
# statistics, stall watch, its orchestration without DDS and its IDL conversions.
fourlegs_add_test(game_controller_test PREFIX game_controller LABEL unit
  SOURCES rules_test.cpp script_test.cpp journal_test.cpp gc_packet_test.cpp bridge_test.cpp
          script_runner_test.cpp net_plan_test.cpp team_statistics_test.cpp stall_watch_test.cpp controller_test.cpp
          journal_resume_test.cpp
          controller_idl_test.cpp
  LINK fourlegs_game_controller fourlegs_controller_idl)
