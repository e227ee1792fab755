# Catenaria: pantograph–catenary dynamic interaction.
# Targets, one per folder, dependencies in one direction only:
#   catenaria_core (Eigen, CHOLMOD; no Qt) <- catenaria_db (Qt Core, Sql) <- catenaria_ui
#   (Qt Widgets, PrintSupport, QCustomPlot, FFmpeg) <- app (catenaria, catenaria-cli).
cmake_minimum_required(VERSION 3.25)
project(Catenaria VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CATENARIA_WERROR "Treat compiler warnings as errors" OFF)
option(CATENARIA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CATENARIA_CORE_ONLY "Build only the solver core and its tests (no Qt needed)" OFF)
option(CATENARIA_TESTS "Build the tests" ON)
option(CATENARIA_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; everything with ASan+UBSan)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CATENARIA_WERROR)
  add_compile_options(-Werror)
endif()
if(CATENARIA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CATENARIA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CATENARIA_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/version.cmake)

add_subdirectory(core)
if(NOT CATENARIA_CORE_ONLY)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Sql PrintSupport Concurrent)
  find_package(QCustomPlotQt6 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(db)
  add_subdirectory(ui)
  add_subdirectory(app)
  if(CATENARIA_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()

if(CATENARIA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
