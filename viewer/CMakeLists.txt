# The browser page of `macromd view` (docs/viewer.md): npm packages pinned by package-lock.json,
# installed with `npm ci` into the build tree (the source tree stays clean), bundled by esbuild
# into <build>/viewer/, beside the macromd binary, where the server finds it. Rebuilt when a
# source or the lock file changes.
find_program(MACROMD_NPM npm)
find_program(MACROMD_NODE node)
if(NOT MACROMD_NPM OR NOT MACROMD_NODE)
  message(WARNING "node/npm not found: `macromd view` will serve its API without the page "
                  "(scripts/setup installs them)")
  return()
endif()

set(VIEWER_NPM ${CMAKE_BINARY_DIR}/viewer-npm)
set(VIEWER_OUT ${CMAKE_BINARY_DIR}/viewer)
set(VIEWER_MODULES ${VIEWER_NPM}/node_modules PARENT_SCOPE)
set(VIEWER_MODULES ${VIEWER_NPM}/node_modules)
file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)

add_custom_command(
  OUTPUT ${VIEWER_NPM}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VIEWER_NPM}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${VIEWER_NPM}
  COMMAND ${MACROMD_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${VIEWER_NPM}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "viewer: npm ci")

add_custom_command(
  OUTPUT ${VIEWER_OUT}/index.html ${VIEWER_OUT}/assets/app.js ${VIEWER_OUT}/assets/app.css
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${VIEWER_MODULES}
          ${VIEWER_MODULES}/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle
          --minify --sourcemap --target=es2020 --log-level=warning
          --outfile=${VIEWER_OUT}/assets/app.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/src/index.html ${VIEWER_OUT}/index.html
  DEPENDS ${VIEWER_SOURCES} ${VIEWER_NPM}/node_modules/.package-lock.json
  COMMENT "viewer: esbuild bundle")

add_custom_target(viewer_page ALL DEPENDS ${VIEWER_OUT}/index.html ${VIEWER_OUT}/assets/app.js)
add_dependencies(macromd_cli viewer_page)

# End-to-end tests in headless Chromium (Debian's), driven by playwright-core; no browser is
# downloaded. Screenshots go to <build>/viewer-e2e/.
find_program(MACROMD_CHROMIUM chromium)
if(MACROMD_TESTS AND MACROMD_CHROMIUM)
  add_test(NAME viewer.e2e
           COMMAND ${MACROMD_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/e2e.cjs)
  set_tests_properties(viewer.e2e PROPERTIES TIMEOUT 180 ENVIRONMENT
    "NODE_PATH=${VIEWER_MODULES};MACROMD_BINARY=$<TARGET_FILE:macromd_cli>;MACROMD_CHROMIUM=${MACROMD_CHROMIUM};MACROMD_SOURCE_DIR=${CMAKE_SOURCE_DIR};MACROMD_E2E_OUT=${CMAKE_BINARY_DIR}/viewer-e2e;OMP_NUM_THREADS=1")
elseif(MACROMD_TESTS)
  message(WARNING "chromium not found: the viewer's browser tests are not registered")
endif()
