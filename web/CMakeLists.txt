# subtask::web: the live view's built-in page. esbuild bundles src/ with the packages pinned in
# package-lock.json (installed in node_modules/ by scripts/install-deps.sh: the build fetches
# nothing) into one script, which page.cpp builds into the program with index.html.
set(SUBTASK_WEB_ESBUILD ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${SUBTASK_WEB_ESBUILD})
  message(FATAL_ERROR "web/node_modules is not installed: run scripts/install-deps.sh (it runs npm ci in web/)")
endif()
file(GLOB SUBTASK_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(SUBTASK_WEB_APP_JS ${CMAKE_CURRENT_BINARY_DIR}/app.js)
add_custom_command(OUTPUT ${SUBTASK_WEB_APP_JS}
  COMMAND ${SUBTASK_WEB_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle --minify --format=iife
          --platform=browser --target=es2020 --log-level=warning --outfile=${SUBTASK_WEB_APP_JS}
  DEPENDS ${SUBTASK_WEB_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling the live view's page")
set(SUBTASK_WEB_INDEX_HTML ${CMAKE_CURRENT_SOURCE_DIR}/index.html)
subtask_add_library(web page.cpp)
target_link_libraries(subtask_web PUBLIC subtask::live)
target_compile_definitions(subtask_web PRIVATE SUBTASK_WEB_INDEX_HTML="${SUBTASK_WEB_INDEX_HTML}"
                                               SUBTASK_WEB_APP_JS="${SUBTASK_WEB_APP_JS}")
set_source_files_properties(page.cpp PROPERTIES OBJECT_DEPENDS "${SUBTASK_WEB_APP_JS};${SUBTASK_WEB_INDEX_HTML}")
