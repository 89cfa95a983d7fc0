# The run-folder analysis scripts of deploy/tools, on small logs written by their test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tools.penalty_beliefs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/penalty_beliefs_test.sh ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/deploy/tools/penalty_beliefs.py)
set_tests_properties(tools.penalty_beliefs PROPERTIES LABELS unit)
