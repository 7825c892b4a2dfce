# SPDX-License-Identifier: MIT
# Build step (cmake -P): writes the C++ source that embeds the bundled viewer script.
#   cmake -DBUNDLE=<viewer.js> -DTEMPLATE=<viewer_bundle.cc.in> -DOUTPUT=<viewer_bundle.cc> -P embed_bundle.cmake
# Fails the build when the script could not be inlined in a plain <script> as is: it must not
# contain "</script" (it would end the element) nor "<!--" (it can switch the HTML parser into
# the script's escaped states), in any letter case, and must be ASCII.
# An unsigned char array rather than raw-string literals: any byte is safe in it, no delimiter can
# collide, and GCC compiles the ~650 KB of it in about a second.
foreach(var BUNDLE TEMPLATE OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "embed_bundle.cmake: -D${var}=... is required")
  endif()
endforeach()

file(SIZE ${BUNDLE} BUNDLE_SIZE)
if(BUNDLE_SIZE EQUAL 0)
  message(FATAL_ERROR "${BUNDLE}: the bundled viewer script is empty")
endif()
file(READ ${BUNDLE} text)
string(TOLOWER "${text}" lower)
foreach(bad "</script" "<!--")
  string(FIND "${lower}" "${bad}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${BUNDLE}: the bundled viewer script contains \"${bad}\" at byte ${at}, so it "
                        "cannot be inlined in report.html's <script>; write it differently in viewer/src "
                        "(esbuild escapes \"</script\" only inside strings and regular expressions)")
  endif()
endforeach()

# Printable ASCII, tab and line breaks only.
string(REGEX MATCH "[^\t\n\r -~]" other "${text}")
if(NOT other STREQUAL "")
  string(FIND "${text}" "${other}" at)
  message(FATAL_ERROR "${BUNDLE}: the bundled viewer script is not plain ASCII (at byte ${at}); "
                      "esbuild's default --charset=ascii should have escaped it")
endif()

file(READ ${BUNDLE} hex HEX)
# 0x.., for every byte; no line breaks needed (GCC and Clang take long lines).
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," BUNDLE_BYTES "${hex}")
get_filename_component(BUNDLE_NAME ${BUNDLE} NAME)
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
# configure_file keeps an unchanged file's time; the build must see the output as new.
file(TOUCH ${OUTPUT})
