# SPDX-License-Identifier: MIT
# The viewer's bundle (viewer/README.md): npm ci, esbuild, the script embedded as data in the
# library omnihouse_viewer_bundle; and the browser test of report.html. Added by cmake/viewer.cmake,
# which checks for node and npm and sets OMNIHOUSE_NODE, OMNIHOUSE_NPM and OMNIHOUSE_VIEWER_*.

# npm ci wipes and reinstalls node_modules, so it runs only when the manifest or the lock changed;
# the stamp records that it ran. --ignore-scripts: no package runs code at install time (esbuild's
# postinstall only re-checks its platform binary, which its launcher finds by itself).
add_custom_command(
  OUTPUT ${OMNIHOUSE_VIEWER_BUILD_DIR}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${OMNIHOUSE_VIEWER_BUILD_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OMNIHOUSE_VIEWER_SOURCE_DIR}/package.json
          ${OMNIHOUSE_VIEWER_SOURCE_DIR}/package-lock.json ${OMNIHOUSE_VIEWER_BUILD_DIR}
  COMMAND ${CMAKE_COMMAND} -E chdir ${OMNIHOUSE_VIEWER_BUILD_DIR}
          ${OMNIHOUSE_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${OMNIHOUSE_VIEWER_BUILD_DIR}/npm-ci.stamp
  DEPENDS ${OMNIHOUSE_VIEWER_SOURCE_DIR}/package.json ${OMNIHOUSE_VIEWER_SOURCE_DIR}/package-lock.json
  COMMENT "Installing the viewer's npm packages (npm ci, pinned by viewer/package-lock.json)"
  VERBATIM)

# One minified IIFE for a plain <script>. --platform=browser makes esbuild write "</script" inside
# strings, templates and regular expressions as "<\/script" (its inline-script feature), and the
# default ASCII charset escapes everything else, so the script is pure ASCII; embed_bundle.cmake
# checks both anyway. Legal comments (three.js' licence) stay, at the end of the file.
add_custom_command(
  OUTPUT ${OMNIHOUSE_VIEWER_BUNDLE}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${OMNIHOUSE_VIEWER_BUILD_DIR}/src
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${OMNIHOUSE_VIEWER_SOURCE_DIR}/src ${OMNIHOUSE_VIEWER_BUILD_DIR}/src
  COMMAND ${CMAKE_COMMAND} -E chdir ${OMNIHOUSE_VIEWER_BUILD_DIR}
          node_modules/.bin/esbuild src/viewer.js --bundle --minify --format=iife --platform=browser
          --target=es2022 --legal-comments=eof --log-level=warning --outfile=viewer.js
  DEPENDS ${OMNIHOUSE_VIEWER_BUILD_DIR}/npm-ci.stamp ${omnihouse_viewer_sources}
  COMMENT "Bundling the 3-D viewer (esbuild viewer/src/viewer.js)"
  VERBATIM)

set(generated ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cc)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DBUNDLE=${OMNIHOUSE_VIEWER_BUNDLE}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/viewer_bundle.cc.in -DOUTPUT=${generated}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
  DEPENDS ${OMNIHOUSE_VIEWER_BUNDLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_bundle.cc.in
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
  COMMENT "Embedding the viewer's bundle (viewer_bundle.cc)"
  VERBATIM)
omnihouse_add_library(viewer_bundle SOURCES ${generated})

if(OMNIHOUSE_BUILD_TESTS)
  # Tests are named viewer/..., so `ctest -R viewer/` runs them all.
  add_executable(viewer_bundle_test viewer_bundle_test.cc)
  target_link_libraries(viewer_bundle_test PRIVATE omnihouse_viewer_bundle GTest::gtest GTest::gtest_main)
  target_compile_definitions(viewer_bundle_test PRIVATE "OMNIHOUSE_VIEWER_BUNDLE_FILE=\"${OMNIHOUSE_VIEWER_BUNDLE}\"")
  add_test(NAME viewer/viewer_bundle_test COMMAND viewer_bundle_test)
  set_tests_properties(viewer/viewer_bundle_test PROPERTIES LABELS viewer TIMEOUT 60)

  # A fresh survey's report.html in headless Chromium (viewer/README.md). Needs the omnihouse
  # command (the survey), the bundle and the build's node_modules (playwright-core).
  add_test(NAME viewer/report_browser_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:omnihouse>
                   ${OMNIHOUSE_NODE} ${OMNIHOUSE_VIEWER_BUILD_DIR})
  set_tests_properties(viewer/report_browser_test PROPERTIES LABELS "viewer;browser" TIMEOUT 300
    ENVIRONMENT "OMNIHOUSE_SHARED_DIR=${OMNIHOUSE_SHARED_DIR}")
endif()
