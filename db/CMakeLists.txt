# catenaria_db: case files and (later) the SQLite catalogue. Qt Core + Sql; maps to core's
# plain structs. Only this target contains SQL.
add_library(catenaria_db STATIC case_json.cpp case_json.hpp result_export.cpp result_export.hpp)
target_include_directories(catenaria_db PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(catenaria_db PUBLIC catenaria_core Qt6::Core Qt6::Sql)
file(GLOB BUNDLED_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/resources/cases/*.json)
qt_add_resources(catenaria_db "bundled_cases" PREFIX "/cases"
                 BASE "${CMAKE_SOURCE_DIR}/resources/cases" FILES ${BUNDLED_CASES})
