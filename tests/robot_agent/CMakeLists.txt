# Tests of the onboard stack, one file of tests per module.
include(perception_tests.cmake OPTIONAL)
include(localisation_tests.cmake OPTIONAL)
include(actuation_tests.cmake OPTIONAL)
include(action_selection_tests.cmake OPTIONAL)
include(skills_tests.cmake OPTIONAL)
include(team_play_tests.cmake OPTIONAL)
include(stack_tests.cmake OPTIONAL)
