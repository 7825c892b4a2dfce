# SPDX-License-Identifier: MIT
# The 3-D viewer of report.html (viewer/README.md): during the normal build, viewer/package.json,
# package-lock.json and src/ are copied into <build>/viewer/, `npm ci` installs the pinned packages
# there (again only when package.json or the lock file changed), esbuild bundles src/viewer.js into
# one minified script, <build>/viewer/viewer.js, which the library omnihouse_viewer_bundle embeds.
# This file checks the tools and sets the paths; src/omnihouse/viewer/ holds the steps and the tests.

find_program(OMNIHOUSE_NODE node)
find_program(OMNIHOUSE_NPM npm)
foreach(tool node npm)
  string(TOUPPER ${tool} var)
  if(NOT OMNIHOUSE_${var})
    message(FATAL_ERROR "omnihouse builds its 3-D viewer with Node.js and npm, and `${tool}` is not on "
                        "PATH: run scripts/bootstrap (as root), then configure again.")
  endif()
endforeach()
execute_process(COMMAND ${OMNIHOUSE_NODE} --version OUTPUT_VARIABLE OMNIHOUSE_NODE_VERSION
                OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^v" "" OMNIHOUSE_NODE_VERSION "${OMNIHOUSE_NODE_VERSION}")
# esbuild 0.28 and playwright-core 1.61 (the last for Node.js 18, Debian 12's) need Node.js 18.
if(OMNIHOUSE_NODE_VERSION VERSION_LESS 18)
  message(FATAL_ERROR "omnihouse's viewer needs Node.js 18 or later (esbuild, playwright-core), ${OMNIHOUSE_NODE} is "
                      "${OMNIHOUSE_NODE_VERSION}: put a newer node on PATH, then configure again.")
endif()

set(OMNIHOUSE_VIEWER_SOURCE_DIR ${PROJECT_SOURCE_DIR}/viewer)
set(OMNIHOUSE_VIEWER_BUILD_DIR ${PROJECT_BINARY_DIR}/viewer)
# The bundled script, as a plain file (viewer/viewer_bundle_test compares the embedded copy with it).
set(OMNIHOUSE_VIEWER_BUNDLE ${OMNIHOUSE_VIEWER_BUILD_DIR}/viewer.js)
file(MAKE_DIRECTORY ${OMNIHOUSE_VIEWER_BUILD_DIR})
file(GLOB_RECURSE omnihouse_viewer_sources CONFIGURE_DEPENDS ${OMNIHOUSE_VIEWER_SOURCE_DIR}/src/*)

# The steps themselves are in src/omnihouse/viewer/CMakeLists.txt: a custom command's output is
# seen only by targets of the same directory.
add_subdirectory(${PROJECT_SOURCE_DIR}/src/omnihouse/viewer ${PROJECT_BINARY_DIR}/src/omnihouse/viewer)
