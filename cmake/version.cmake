# Project version plus the git revision (when built from a git checkout), written into
# <build>/generated/catenaria/version.hpp at configure time.
set(CATENARIA_GIT_REVISION "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=10
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE CATENARIA_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(CATENARIA_GIT_REVISION)
  set(CATENARIA_VERSION_STRING "${PROJECT_VERSION} (git ${CATENARIA_GIT_REVISION})")
else()
  set(CATENARIA_VERSION_STRING "${PROJECT_VERSION}")
endif()
configure_file(${CMAKE_SOURCE_DIR}/core/version.hpp.in
               ${CMAKE_BINARY_DIR}/generated/catenaria/version.hpp @ONLY)
