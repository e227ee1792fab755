# catenaria_ui: Qt Widgets + PrintSupport, QCustomPlot (Qt6 build), FFmpeg for video export.
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB UI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(catenaria_ui STATIC ${UI_SOURCES} ${UI_HEADERS})
target_include_directories(catenaria_ui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(catenaria_ui PUBLIC catenaria_db Qt6::Widgets Qt6::PrintSupport
                                          QCustomPlotQt6::QCustomPlotQt6 PkgConfig::FFMPEG)
