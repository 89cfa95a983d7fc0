# Behaviour in the thesis's layers (DESIGN.md): formation/ (chapter 7) -> role/ (chapter 6) ->
# skill/ (chapters 2-5). Each family declares its library in its own file.
include(${CMAKE_CURRENT_LIST_DIR}/skill/action_selection.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/skill/skills.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/role/role.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/formation/formation.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/player/player.cmake OPTIONAL)
