# Writes OUT from IN with PROJECT_VERSION and SUBTASK_GIT_REVISION (`git describe` of SOURCE_DIR,
# empty outside git). Run at every build (runtime/CMakeLists.txt), so --version names the
# revision built, not the one configured; configure_file leaves OUT alone when nothing changed.
#   cmake -DIN=... -DOUT=... -DSOURCE_DIR=... -DPROJECT_VERSION=... -P version.cmake
set(SUBTASK_GIT_REVISION "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} describe --always --dirty
    OUTPUT_VARIABLE SUBTASK_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(${IN} ${OUT} @ONLY)
