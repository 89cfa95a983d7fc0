target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/script.cpp ${CMAKE_CURRENT_LIST_DIR}/src/script_lexer.cpp
                                                ${CMAKE_CURRENT_LIST_DIR}/src/script_parser.cpp ${CMAKE_CURRENT_LIST_DIR}/src/script_printer.cpp)
