# The message contracts, compiled by fastddsgen at build time. Each generated file depends
# on its IDL and on every IDL it includes, so an edited contract is never stale.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(FOURLEGS_IDLS common game_state game_event team_message sensors actuator_command
    world_state sim_control net_faults)
set(FOURLEGS_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "IDL folder")
set(FOURLEGS_IDL_FILES "" CACHE INTERNAL "")
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/fourlegs/idl)
file(MAKE_DIRECTORY ${gen_dir})
# fastddsgen preprocesses into a temp folder; keep it in the build tree, not in /tmp.
set(gen_temp_dir ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
file(MAKE_DIRECTORY ${gen_temp_dir})

set(gen_sources "")
set(idl_files "")
foreach(name IN LISTS FOURLEGS_IDLS)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND idl_files ${idl})
  # One temp folder per file: fastddsgen writes the preprocessed IDL there under fixed names, so
  # two runs of a parallel build sharing one folder overwrote each other's common.idl.
  file(MAKE_DIRECTORY ${gen_temp_dir}/${name})
  set(outputs ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
              ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -cs -replace -t ${gen_temp_dir}/${name} -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl}
    DEPENDS ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/common.idl
    WORKING_DIRECTORY ${gen_dir}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()
set(FOURLEGS_IDL_FILES ${idl_files} CACHE INTERNAL "IDL files")

# Each contract's IDL as one self-contained text: the match log's omgidl schemas.
set(schemas_source ${gen_dir}/schemas.cpp)
add_custom_command(
  OUTPUT ${schemas_source}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} "-DNAMES=${FOURLEGS_IDLS}" -DOUT=${schemas_source}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/schema_text.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/schema_text.cmake
  COMMENT "IDL schema texts"
  VERBATIM)

add_library(fourlegs_idl STATIC ${gen_sources} ${schemas_source})
# Generated headers include each other as "common.h"; users include <fourlegs/idl/game_state.h>.
target_include_directories(fourlegs_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated
                                               ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fourlegs_idl PUBLIC fastrtps fastcdr)
set_target_properties(fourlegs_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
