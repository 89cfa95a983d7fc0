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
# Cyclone's builtin security plugins, for --security-dir: Debian keeps them in a folder of
# their own beside libddsc (libddsc0debian), where dlopen does not look by name.
get_target_property(interop_ddsc_location CycloneDDS::ddsc LOCATION)
get_filename_component(interop_ddsc_dir ${interop_ddsc_location} DIRECTORY)
find_path(CYCLONE_SECURITY_PLUGIN_DIR libdds_security_auth.so
          PATHS ${interop_ddsc_dir}/libddsc0debian ${interop_ddsc_dir} NO_DEFAULT_PATH REQUIRED)
target_compile_definitions(fourlegs_interop_reader PRIVATE
                           SECURITY_PLUGIN_DIR="${CYCLONE_SECURITY_PLUGIN_DIR}")
# Warnings apply to our own code only; generated IDL code is compiled without them.
set_source_files_properties(reader.c PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic")

# A whole match (launcher, simulator, controller, four agents) with the Cyclone reader
# listening in; the script picks a random domain so parallel tests never cross.
add_test(NAME interop.cyclone_reads_match
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
                 $<TARGET_FILE_DIR:world_sim> $<TARGET_FILE:fourlegs_interop_reader>)
set_tests_properties(interop.cyclone_reads_match PROPERTIES LABELS multiprocess TIMEOUT 120)
# The same in a secure match (match.security on): Cyclone's own security plugins, the match's
# tool/reader certificate, governance and permissions.
add_test(NAME interop.cyclone_reads_secure_match
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
                 $<TARGET_FILE_DIR:world_sim> $<TARGET_FILE:fourlegs_interop_reader> --secure)
set_tests_properties(interop.cyclone_reads_secure_match PROPERTIES LABELS multiprocess TIMEOUT 120)
add_dependencies(fourlegs_interop_reader fourlegs_processes)
add_dependencies(fourlegs_tests_multiprocess fourlegs_interop_reader)
