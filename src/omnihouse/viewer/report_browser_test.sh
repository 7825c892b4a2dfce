#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The browser test of report.html (issue 6 §4): surveys the default room into a temporary folder,
# then drives headless Chromium over that survey's report.html (report_browser_test.mjs).
# Screenshots go to <viewer build dir>/screenshots/. KEEP_TMP=1 keeps the survey's folder.
#   report_browser_test.sh <path/to/omnihouse> <path/to/node> <viewer build dir>
set -euo pipefail
bin="$1"
node="$2"
viewer_dir="$3"
here="$(cd "$(dirname "$0")" && pwd)"
tmp=$(mktemp -d)
[ -n "${KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT; [ -n "${KEEP_TMP:-}" ] && echo "tmp: $tmp"

if ! "$bin" survey --out "$tmp/out" >"$tmp/survey.log" 2>&1; then
  cat "$tmp/survey.log"
  echo "FAIL omnihouse survey --out $tmp/out"
  exit 1
fi
echo "ok   omnihouse survey --out <tmp>/out"

report="$tmp/out/report.html"
if [ ! -f "$report" ]; then
  echo "FAIL omnihouse survey wrote no report.html"
  exit 1
fi

exec "$node" "$here/report_browser_test.mjs" "$report" "$viewer_dir" "$viewer_dir/screenshots"
