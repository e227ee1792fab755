# The two executables: catenaria (GUI) and catenaria-cli (headless).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.hpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/process_memory.hpp)
add_executable(catenaria-cli ${CLI_SOURCES})
add_dependencies(catenaria-cli catenaria_version)  # the version header names this commit
target_include_directories(catenaria-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catenaria-cli PRIVATE catenaria_ui)

add_executable(catenaria gui/main.cpp)
target_include_directories(catenaria PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catenaria PRIVATE catenaria_ui)
