# How every fourlegs target is declared (docs/architecture.md, "Build"). A folder's
# CMakeLists.txt declares its one target through these functions, which apply the warnings,
# the test labels and the target groups in one place:
#   fourlegs_add_module(<name> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...]
#                       [DEFINITIONS <def>...])
#   fourlegs_add_executable(<name> [PROCESS] SOURCES <file>... [LINK <dep>...])
#   fourlegs_add_test(<name> PREFIX <prefix> LABEL unit|multiprocess|scenario SOURCES <file>...
#                     [LINK <dep>...] [DEFINITIONS <def>...] [TIMEOUT <s>] [PROCESSES])
#   fourlegs_add_bench(<name> SOURCES <file>... [LINK <dep>...] [PROCESSES])
# Every program also links ${FOURLEGS_SANITIZER_LINK}, which only the ThreadSanitizer build sets
# (the top-level CMakeLists.txt).
include_guard(GLOBAL)
include(GoogleTest)

# Warnings apply to our own code only; generated IDL code is compiled without them.
# Designated initialisers leave fields to their defaults on purpose, so that warning is off.
set(FOURLEGS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-missing-field-initializers)
# A warning fails the build (CI builds with the default); -DFOURLEGS_WERROR=OFF to try a newer compiler.
option(FOURLEGS_WERROR "Treat warnings in fourlegs' own code as errors" ON)
if(FOURLEGS_WERROR)
  list(APPEND FOURLEGS_WARNINGS -Werror)
endif()

# Test labels (README, "Tests"): unit runs in seconds within one process; multiprocess starts
# the real processes over real DDS; scenario plays whole matches or skill scenarios on the
# simulator, slow and timed, so it runs in the optimised build only.
set(FOURLEGS_TEST_LABELS unit multiprocess scenario)

# Groups a build can be limited to: the match's processes, the tests of each label and the
# benchmarks (deploy/test.sh builds each folder for the tests it runs there).
add_custom_target(fourlegs_processes)
foreach(label IN LISTS FOURLEGS_TEST_LABELS)
  add_custom_target(fourlegs_tests_${label})
endforeach()
add_custom_target(fourlegs_benches)

# Stops the configure step with the folder and the fix when a declaration is malformed.
function(_fourlegs_check_arguments kind name)
  if(ARGN)
    message(FATAL_ERROR "${kind}(${name}) in ${CMAKE_CURRENT_LIST_FILE}: unknown arguments '${ARGN}'; "
                        "see the usage at the top of cmake/FourlegsTargets.cmake")
  endif()
endfunction()

function(fourlegs_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE;DEFINITIONS")
  _fourlegs_check_arguments(fourlegs_add_module ${name} ${arg_UNPARSED_ARGUMENTS})
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "fourlegs_add_module(${name}) in ${CMAKE_CURRENT_LIST_FILE}: no SOURCES")
  endif()
  add_library(${name} STATIC ${arg_SOURCES})
  # A module's public headers are its include/ folder; src/ stays private.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  target_link_libraries(${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${FOURLEGS_WARNINGS})
endfunction()

function(fourlegs_add_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PROCESS" "" "SOURCES;LINK")
  _fourlegs_check_arguments(fourlegs_add_executable ${name} ${arg_UNPARSED_ARGUMENTS})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} ${FOURLEGS_SANITIZER_LINK})
  target_compile_options(${name} PRIVATE ${FOURLEGS_WARNINGS})
  # The launcher starts the match's processes from its own folder (bin/), so the multi-process
  # tests and benchmarks build them first.
  if(arg_PROCESS)
    add_dependencies(fourlegs_processes ${name})
  endif()
endfunction()

# Shared by tests and benchmarks: the test support headers (tests/support) and, for PROCESSES,
# the folder the processes are started from.
function(_fourlegs_test_program name processes)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # Tests and benchmarks are built one file per unit even in a unity build (FOURLEGS_UNITY): CI
  # compiles the unit and multi-process tests only in the sanitizer folders, so this is where a
  # test file that misses an include fails; batching them saved only 28 s of the ASan folder's
  # 359 (docs/architecture.md).
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_compile_options(${name} PRIVATE ${FOURLEGS_WARNINGS})
  if(processes)
    target_compile_definitions(${name} PRIVATE FOURLEGS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
    add_dependencies(${name} fourlegs_processes)
  endif()
endfunction()

function(fourlegs_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PROCESSES" "PREFIX;LABEL;TIMEOUT" "SOURCES;LINK;DEFINITIONS")
  _fourlegs_check_arguments(fourlegs_add_test ${name} ${arg_UNPARSED_ARGUMENTS})
  if(NOT arg_PREFIX OR NOT arg_LABEL IN_LIST FOURLEGS_TEST_LABELS)
    message(FATAL_ERROR "fourlegs_add_test(${name}) in ${CMAKE_CURRENT_LIST_FILE}: needs PREFIX and "
                        "LABEL, one of ${FOURLEGS_TEST_LABELS}")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} GTest::gtest_main ${FOURLEGS_SANITIZER_LINK})
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  # GoogleTest's header is most of a test file's compile time; parse it once per test program.
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
  _fourlegs_test_program(${name} "${arg_PROCESSES}")
  set(properties LABELS ${arg_LABEL})
  if(arg_TIMEOUT)
    list(APPEND properties TIMEOUT ${arg_TIMEOUT})
  endif()
  # Listing the tests runs the program; under the sanitizers that takes longer than the default 5 s.
  gtest_discover_tests(${name} TEST_PREFIX "${arg_PREFIX}." DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  add_dependencies(fourlegs_tests_${arg_LABEL} ${name})
endfunction()

# Benchmarks print figures; they are run by hand (README, "Benchmarks"), not by ctest.
function(fourlegs_add_bench name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PROCESSES" "" "SOURCES;LINK")
  _fourlegs_check_arguments(fourlegs_add_bench ${name} ${arg_UNPARSED_ARGUMENTS})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} ${FOURLEGS_SANITIZER_LINK})
  _fourlegs_test_program(${name} "${arg_PROCESSES}")
  add_dependencies(fourlegs_benches ${name})
endfunction()
