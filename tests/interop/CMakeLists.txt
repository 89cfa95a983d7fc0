# Interoperability: a C reader built on Cyclone DDS, with types idlc generates at build time
# from the same IDL files as the Fast DDS side, joins a live match and checks what it reads.
# It shows the contracts are standard DDS, not Fast DDS specifics.
find_package(CycloneDDS REQUIRED)
find_program(IDLC idlc REQUIRED)

# idlc compiles one file per run; game_state.h and team_message.h include "common.h".
set(interop_idls common game_state team_message)
set(interop_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${interop_gen_dir})

set(interop_gen_sources "")
foreach(name IN LISTS interop_idls)
  set(idl ${FOURLEGS_IDL_DIR}/${name}.idl)
  add_custom_command(
    OUTPUT ${interop_gen_dir}/${name}.c ${interop_gen_dir}/${name}.h
    COMMAND ${IDLC} -I ${FOURLEGS_IDL_DIR} -o ${interop_gen_dir} ${idl}
    DEPENDS ${idl} ${FOURLEGS_IDL_DIR}/common.idl
    WORKING_DIRECTORY ${interop_gen_dir}
    COMMENT "idlc ${name}.idl (Cyclone DDS C)"
    VERBATIM)
  list(APPEND interop_gen_sources ${interop_gen_dir}/${name}.c)
endforeach()

add_executable(fourlegs_interop_reader reader.c ${interop_gen_sources})
set_target_properties(fourlegs_interop_reader PROPERTIES
  C_STANDARD 11
  C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_include_directories(fourlegs_interop_reader PRIVATE ${interop_gen_dir})
target_link_libraries(fourlegs_interop_reader PRIVATE CycloneDDS::ddsc)
# Warnings apply to our own code only; generated IDL code is compiled without them.
set_source_files_properties(reader.c PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic")

# A whole match (launcher, simulator, controller, four agents) with the Cyclone reader
# listening in; the script picks a random domain so parallel tests never cross.
add_test(NAME interop.cyclone_reads_match
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
                 $<TARGET_FILE_DIR:world_sim> $<TARGET_FILE:fourlegs_interop_reader>)
set_tests_properties(interop.cyclone_reads_match PROPERTIES LABELS multiprocess TIMEOUT 120)
add_dependencies(fourlegs_interop_reader fourlegs_processes)
add_dependencies(fourlegs_tests_multiprocess fourlegs_interop_reader)
