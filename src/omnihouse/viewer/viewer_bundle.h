// SPDX-License-Identifier: MIT
// The 3-D viewer's JavaScript, built from viewer/ (three.js and viewer/src/viewer.js bundled by
// esbuild during the normal build, viewer/README.md) and embedded in the binary as data.
#pragma once

#include <string_view>

namespace omnihouse::viewer {

// The bundled viewer script, UTF-8 (in fact ASCII): one minified IIFE meant for a plain inline
// <script> after the page's DOM contract (viewer/README.md). It never contains "</script" or
// "<!--" (the build fails otherwise), so it can be inlined as is. Static storage, never empty.
std::string_view ViewerScript();

}  // namespace omnihouse::viewer
