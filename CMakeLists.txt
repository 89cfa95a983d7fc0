cmake_minimum_required(VERSION 3.25)
project(fourlegs VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Every executable lands in one folder, so the launcher finds its siblings.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED)  # DDS Security: the subject of a certificate (team_comms)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# Every target is declared through the helpers of cmake/FourlegsTargets.cmake: one folder, one
# CMakeLists.txt, one target, with the warnings (errors by default) and the test labels applied there.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FourlegsTargets)

# Sanitizers (deploy/sanitize.sh): -DFOURLEGS_SANITIZE=address,undefined or =thread instruments
# every target of this project, compile and link; the Debian libraries stay as they are
# (deploy/sanitizers/ says what that costs). UBSan stops at its first finding like ASan does.
set(FOURLEGS_SANITIZE "" CACHE STRING "Sanitizers for fourlegs' own targets: address,undefined or thread")
if(FOURLEGS_SANITIZE)
  set(sanitize_flags -fsanitize=${FOURLEGS_SANITIZE} -fno-omit-frame-pointer)
  if(FOURLEGS_SANITIZE MATCHES "undefined")
    # Every UBSan check but vptr (the dynamic type behind each member access of a polymorphic
    # class): it reported nothing in any run so far and cost 30 % of a heavy file's compile
    # time (runtime/src/shell.cpp at -O1: 58 s with it, 41 s without). ASan still catches the
    # use of a freed or wrongly sized object, the usual way a wrong dynamic type shows.
    list(APPEND sanitize_flags -fno-sanitize-recover=all -fno-sanitize=vptr)
  endif()
  add_compile_options(${sanitize_flags})
  add_link_options(${sanitize_flags})
  # GCC's -Wmaybe-uninitialized reports false positives in instrumented code (its manual says
  # the sanitizers change what it sees): libstdc++'s std::regex at -O1 with ASan. The optimised
  # build keeps the warning.
  list(APPEND FOURLEGS_WARNINGS -Wno-maybe-uninitialized)
  # ThreadSanitizer misses the timed locks of Debian's Fast DDS without this stand-in (its
  # comment says why); every program of the build links it (cmake/FourlegsTargets.cmake).
  if(FOURLEGS_SANITIZE MATCHES "thread")
    add_library(fourlegs_tsan_clocklock OBJECT deploy/sanitizers/tsan_clocklock.cpp)
    target_link_options(fourlegs_tsan_clocklock INTERFACE -Wl,--export-dynamic-symbol=pthread_mutex_clocklock)
    set(FOURLEGS_SANITIZER_LINK fourlegs_tsan_clocklock)
  endif()
endif()

# Unity build (deploy/sanitize.sh turns it on): the files of each library and process are
# compiled together in batches, so the heavy headers (Fast DDS, spdlog, CLI11, nlohmann json,
# yaml-cpp, OpenCV, Eigen) are parsed once per batch rather than once per file: a quarter less
# compile time for the ASan folder, which CI builds from scratch. The optimised build keeps one
# file per unit, so it still finds a file that misses an include, and deploy/check_tidy.sh
# reads its per-file compile commands; tests stay one file per unit everywhere
# (cmake/FourlegsTargets.cmake).
option(FOURLEGS_UNITY "Compile each target's files in batches (CMake's unity build)" OFF)
if(FOURLEGS_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
  # A .cpp file's classes may hold types of its anonymous namespace; in a batch the file is an
  # include, which this warning (meant for real headers, which the optimised build checks) flags.
  list(APPEND FOURLEGS_WARNINGS -Wno-subobject-linkage)
endif()

enable_testing()

add_subdirectory(idl)
add_subdirectory(league)
add_subdirectory(ers7)
add_subdirectory(team_comms)
add_subdirectory(runtime)
add_subdirectory(world_sim)
add_subdirectory(game_controller)
add_subdirectory(robot_agent)
add_subdirectory(experiments)
add_subdirectory(deploy)
add_subdirectory(tests)
