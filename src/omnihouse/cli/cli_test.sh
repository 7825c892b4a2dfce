#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end checks of the omnihouse command: help, usage errors and exit codes, the calibration
# calibration scene and the landmarks path. Usage: cli_test.sh <path/to/omnihouse>
set -uo pipefail
bin="$1"
tmp=$(mktemp -d)
[ -n "${KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT; [ -n "${KEEP_TMP:-}" ] && echo "tmp: $tmp"
failures=0
passes=0
check() {  # check <description> <condition...>
  local what="$1"; shift
  if "$@"; then echo "ok   $what"; passes=$((passes + 1)); else echo "FAIL $what"; failures=$((failures + 1)); fi
}
contains() { grep -q -- "$2" "$1"; }
# json <file> <JavaScript condition on j>: the whole file is one JSON document and the condition holds.
json() { node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); process.exit(eval(process.argv[2]) ? 0 : 1)' "$1" "$2"; }

"$bin" --help >"$tmp/help" 2>&1; code=$?
check "--help exits 0" [ "$code" -eq 0 ]
check "--help lists calibrate with its one-line description" contains "$tmp/help" "calibrate.*pano-mapping table"

"$bin" calibrate --help >"$tmp/chelp" 2>&1; code=$?
check "calibrate --help exits 0" [ "$code" -eq 0 ]
check "calibrate --help shows an example" contains "$tmp/chelp" "omnihouse calibrate --landmarks"

"$bin" calibrate --refine-corners --landmarks x.json --out "$tmp/z.json" >"$tmp/refl.log" 2>&1; code=$?
check "--refine-corners without --corners exits 2" [ "$code" -eq 2 ]

"$bin" --no-such-flag >"$tmp/unk" 2>&1; code=$?
check "unknown argument exits 2" [ "$code" -eq 2 ]
check "unknown argument is named" contains "$tmp/unk" "no-such-flag"

"$bin" calibrate --frob >"$tmp/unk3" 2>&1; code=$?
check "unknown calibrate argument exits 2" [ "$code" -eq 2 ]
check "unknown calibrate argument is named" contains "$tmp/unk3" "frob"
check "a command's usage error names the command and its help" \
  bash -c "grep -q '^omnihouse calibrate: ' '$tmp/unk3' && grep -q \"omnihouse calibrate --help\" '$tmp/unk3'"

"$bin" calibrate --scene default --out "$tmp/demo/rig.json" --azimuth-samples 100000 >"$tmp/big" 2>&1; code=$?
check "an absurd table size exits 2" [ "$code" -eq 2 ]

"$bin" frobnicate >"$tmp/unk2" 2>&1; code=$?
check "unknown subcommand exits 2" [ "$code" -eq 2 ]

"$bin" calibrate --out "$tmp/x.json" >"$tmp/none" 2>&1; code=$?
check "calibrate without an input exits 2" [ "$code" -eq 2 ]

"$bin" calibrate --landmarks "$tmp/missing.json" --out "$tmp/x.json" >"$tmp/miss" 2>&1; code=$?
check "missing landmarks file exits 2" [ "$code" -eq 2 ]
check "missing landmarks file is named" contains "$tmp/miss" "missing.json"

# The ideal unit (the robot's nominal assumptions, an exact tape): the algorithms' own accuracy.
"$bin" calibrate --scene default --hardware ideal --out "$tmp/demo/rig-calibrated.json" >"$tmp/demo.log" 2>&1; code=$?
check "calibrate --scene default --hardware ideal exits 0" [ "$code" -eq 0 ]
check "the scene calibration says where its output went" contains "$tmp/demo.log" "Output written to"
check "it wrote the calibrated rig" [ -s "$tmp/demo/rig-calibrated.json" ]
check "it wrote the lower landmarks" [ -s "$tmp/demo/rig-calibrated.lower.landmarks.json" ]
check "it wrote the upper table" [ -s "$tmp/demo/rig-calibrated.upper.table.json" ]
check "it wrote the rendered lower scene" [ -s "$tmp/demo/rig-calibrated.lower.scene.png" ]
check "every mark was detected in both images" [ "$(grep -c '194 marks detected' "$tmp/demo.log")" -eq 2 ]
# (3.13) from the focal pair, the far mark rendered behind the near one.
focal=$(sed -n 's/.*focal point (3.13): \([0-9.]*\) cm.*/\1/p' "$tmp/demo.log" | tr '\n' ' ')
check "the focal points by (3.13) are within 0.1 cm ($focal)" awk -v f="$focal" \
  'BEGIN { split(f, v, " "); exit !(v[1] > 34.9 && v[1] < 35.1 && v[2] > 54.9 && v[2] < 55.1) }'
rms=$(sed -n 's/.*residual: *RMS \([0-9.]*\) px.*/\1/p' "$tmp/demo.log" | tr '\n' ' ')
check "landmark residuals of the detected marks are below 0.15 px RMS ($rms)" awk -v f="$rms" \
  'BEGIN { split(f, v, " "); exit !(v[1] < 0.15 && v[2] < 0.15) }'
# The built-in imperfect unit, measured with a tape 3 mm off: its focal heights come out as the unit's
# really are (34.65 and 54.64 cm) give or take the tape, and its yaw is estimated.
"$bin" calibrate --scene default --out "$tmp/unit/rig-calibrated.json" >"$tmp/unit.log" 2>&1; code=$?
check "calibrate --scene default (the default unit) exits 0" [ "$code" -eq 0 ]
focal=$(sed -n 's/.*focal point (3.13): \([0-9.]*\) cm.*/\1/p' "$tmp/unit.log" | tr '\n' ' ')
check "the default unit's focal points are its own, not the design's ($focal)" awk -v f="$focal" \
  'BEGIN { split(f, v, " "); exit !(v[1] > 34.0 && v[1] < 34.9 && v[2] > 54.0 && v[2] < 54.9) }'
check "the default unit's calibration estimates the cameras' yaw (true -0.947 and -0.189 deg)" \
  bash -c "grep -q 'yaw -0.95 deg' '$tmp/unit.log' && grep -q 'yaw -0.19 deg' '$tmp/unit.log'"
check "calibrate --scene also calibrates the odometer beside a wall" contains "$tmp/unit.log" "odometer: 21 straight moves beside a wall"
# Issue 13 §3: each camera's lean on the mast (the cameras 0.68 and 0.49 deg against it, the mast 0.38
# deg), estimated from the marks: measured 1.00 and 0.72 deg, the residual from 1.12 and 0.80 px
# without it down to 0.18 and 0.08 px.
lean=$(sed -n 's/.*lean on the mast: *\([0-9.]*\) deg (without it, RMS \([0-9.]*\) px).*/\1 \2/p' "$tmp/unit.log" | tr '\n' ' ')
rms=$(sed -n 's/.*residual: *RMS \([0-9.]*\) px.*/\1/p' "$tmp/unit.log" | tr '\n' ' ')
check "the default unit's calibration estimates each camera's lean ($lean; RMS $rms)" awk -v l="$lean" -v r="$rms" \
  'BEGIN { split(l, v, " "); split(r, w, " "); exit !(v[1] > 0.3 && v[1] < 1.5 && v[3] > 0.3 && v[3] < 1.5 && v[2] > 0.5 && v[4] > 0.5 && w[1] < 0.25 && w[2] < 0.25) }'
"$bin" calibrate --landmarks "$tmp/unit/rig-calibrated.lower.landmarks.json" --out "$tmp/unit-lower.table.json" >"$tmp/unitlm.log" 2>&1
# The entries are written to 1e-4 px.
check "calibrate --landmarks on the unit's landmarks file gives the scene's table, lean and all" node -e '
  const fs = require("fs"), a = JSON.parse(fs.readFileSync(process.argv[1])), b = JSON.parse(fs.readFileSync(process.argv[2]));
  process.exit(a.entries.length === b.entries.length && a.entries.every((x, k) => Math.abs(x - b.entries[k]) < 1e-3) &&
               b.calibration.lean_rad.length === 2 && Math.hypot(...b.calibration.lean_rad) > 0.01 ? 0 : 1)' \
  "$tmp/unit/rig-calibrated.lower.table.json" "$tmp/unit-lower.table.json"
check "a calibrated rig holds no mirror" bash -c "! grep -q '\"mirror\"' '$tmp/unit/rig-calibrated.json'"
"$bin" gen-hardware --seed 7 --out "$tmp/unit-7.json" >"$tmp/genhw.log" 2>&1; code=$?
check "gen-hardware writes a unit" bash -c "[ $code -eq 0 ] && grep -q '\"format\": \"omnihouse.hardware/1\"' '$tmp/unit-7.json'"
"$bin" gen-hardware --seed 7 --out "$tmp/unit-7b.json" >/dev/null 2>&1
check "gen-hardware: the same seed gives the same bytes" cmp -s "$tmp/unit-7.json" "$tmp/unit-7b.json"
sed 's/"tilt_deg": [0-9.e-]*/"tilt_deg": 9/' "$tmp/unit-7.json" >"$tmp/unit-bad.json"
"$bin" gen-room --seed 3 --walls 4 --out "$tmp/hwroom.json" >/dev/null 2>&1
"$bin" render --room "$tmp/hwroom.json" --x 300 --y 50 --heading 178 --hardware "$tmp/unit-bad.json" \
  --out "$tmp/render-bad" >"$tmp/hwbad.log" 2>&1; code=$?
check "a hardware file out of range exits 2 and names the field" \
  bash -c "[ $code -eq 2 ] && grep -q 'unit-bad.json: cameras.lower.tilt_deg: expected a tilt in \[0, 5\] degrees, got 9' '$tmp/hwbad.log'"

"$bin" calibrate --landmarks "$tmp/demo/rig-calibrated.lower.landmarks.json" --out "$tmp/lower.table.json" >"$tmp/lm.log" 2>&1; code=$?
check "calibrate --landmarks exits 0" [ "$code" -eq 0 ]
check "landmark summary prints RMS and max residual" contains "$tmp/lm.log" "RMS .* px, max .* px"
check "landmark summary prints the elevation range" contains "$tmp/lm.log" "elevation range: *-63.5 to 8.5 deg"
check "landmark summary prints the table's range" contains "$tmp/lm.log" "table: *360 x 161 entries, -65.0 to 10.0 deg"
check "table file written" contains "$tmp/lower.table.json" '"format": *"omnihouse.pano_table/1"'
check "table file records its calibration" contains "$tmp/lower.table.json" '"method": *"landmarks"'

"$bin" calibrate --landmarks "$tmp/demo/rig-calibrated.lower.landmarks.json" --out "$tmp" >"$tmp/dir.log" 2>&1; code=$?
check "--out naming a folder exits 2 and says so" [ "$code" -eq 2 ]
check "--out naming a folder is named" contains "$tmp/dir.log" "is a folder"

# A landmark outside the image is refused, naming it.
sed 's/"pixel": *\[[^]]*\]/"pixel": [900.0, 10.0]/' "$tmp/demo/rig-calibrated.lower.landmarks.json" >"$tmp/bad.json"
"$bin" calibrate --landmarks "$tmp/bad.json" --out "$tmp/y.json" >"$tmp/bad.log" 2>&1; code=$?
check "landmark outside the image exits 2" [ "$code" -eq 2 ]
check "landmark outside the image is named" contains "$tmp/bad.log" "L0"

# Rendering a shared room (when the shared data is there): two PNGs of the mirrors' size.
box="${OMNIHOUSE_SHARED_DIR:-}/rooms/box.json"
if [ -f "$box" ]; then
  "$bin" render --room "$box" --x 300 --y 50 --heading 178 --samples 1 --out "$tmp/render" >"$tmp/render.log" 2>&1; code=$?
  check "render exits 0" [ "$code" -eq 0 ]
  check "render says where its output went" contains "$tmp/render.log" "Output written to"
  # A PNG's width and height are bytes 16-23, big-endian: 640 = 2*256+128, 480 = 1*256+224.
  check "render wrote a 640 x 480 lower image" sh -c "od -An -tu1 -j16 -N8 '$tmp/render/lower.png' | tr -s ' ' | grep -q '^ 0 0 2 128 0 0 1 224'"
  check "render wrote the upper image" [ -s "$tmp/render/upper.png" ]
  "$bin" render --room "$box" --x 900 --y 50 --heading 0 --out "$tmp/render2" >"$tmp/render2.log" 2>&1; code=$?
  check "render outside the room exits 2" [ "$code" -eq 2 ]
  check "render outside the room says so" contains "$tmp/render2.log" "inside the room"
fi

# Real checkerboard images, when the shared data is there: the held-out RMS the command reports.
vmr="${OMNIHOUSE_SHARED_DIR:-}/data/ocamcalib_omni_samples/vmr"
if [ -f "$vmr/corners_VMRImage.json" ]; then
  "$bin" calibrate --corners "$vmr/corners_VMRImage.json" --images "$vmr" --pixel-origin 1 --holdout 2 --decentering \
    --out "$tmp/vmr.table.json" >"$tmp/vmr.log" 2>&1; code=$?
  check "calibrate --corners on VMR exits 0" [ "$code" -eq 0 ]
  heldout=$(sed -n 's/.*held-out images: *2 (RMS \([0-9.]*\) px.*/\1/p' "$tmp/vmr.log")
  check "VMR held-out RMS ($heldout px) is at most 0.5 px" awk -v x="${heldout:-9}" 'BEGIN { exit !(x <= 0.5) }'
  "$bin" calibrate --corners "$vmr/corners_VMRImage.json" --images "$tmp" --out "$tmp/z.json" >"$tmp/noimg.log" 2>&1; code=$?
  check "corners with a folder lacking the images exits 2" [ "$code" -eq 2 ]
  check "the missing image is named" contains "$tmp/noimg.log" "VMRImage0.jpg: image not found"
else
  echo "skipped: real calibration data not present"
fi
mei="${OMNIHOUSE_SHARED_DIR:-}/data/mei_paracatadioptric"
if [ -f "$mei/corners_img_para.json" ]; then
  # Mei's fold holding out img_para_007 and _008 (reference corners 2-7 px off their saddles).
  node -e 'const f = require("fs"); const j = JSON.parse(f.readFileSync(process.argv[1], "utf8"));
    const i = j.images; j.images = i.slice(0, 6).concat(i.slice(8), i.slice(6, 8));
    f.writeFileSync(process.argv[2], JSON.stringify(j))' "$mei/corners_img_para.json" "$tmp/mei-fold3.json"
  "$bin" calibrate --corners "$tmp/mei-fold3.json" --images "$mei" --pixel-origin 1 --holdout 2 \
    --out "$tmp/mei.table.json" >"$tmp/mei.log" 2>&1
  heldout=$(sed -n 's/.*held-out images: *2 (RMS \([0-9.]*\) px.*/\1/p' "$tmp/mei.log")
  check "Mei fold 3 as stored: held-out RMS ($heldout px) above 1 px" awk -v x="${heldout:-0}" 'BEGIN { exit !(x > 1) }'
  "$bin" calibrate --corners "$tmp/mei-fold3.json" --images "$mei" --pixel-origin 1 --holdout 2 --refine-corners \
    --out "$tmp/mei.table.json" >"$tmp/mei.log" 2>&1; code=$?
  check "calibrate --refine-corners on Mei exits 0" [ "$code" -eq 0 ]
  check "--refine-corners lists each image's kept and rejected corners" contains "$tmp/mei.log" "img_para_008.pgm .* kept, .* rejected"
  heldout=$(sed -n 's/.*held-out images: *2 (RMS \([0-9.]*\) px.*/\1/p' "$tmp/mei.log")
  check "Mei fold 3 refined: held-out RMS ($heldout px) at most 0.5 px" awk -v x="${heldout:-9}" 'BEGIN { exit !(x <= 0.5) }'
  check "the table records the refinement" json "$tmp/mei.table.json" 'j.calibration.refined_corners === true && j.calibration.rejected_corners > 0'
else
  echo "skipped: real calibration data not present"
fi

# gen-room: a valid room, the same bytes for the same seed, other bytes for another seed.
"$bin" gen-room --help >"$tmp/ghelp" 2>&1; code=$?
check "gen-room --help exits 0 and shows an example" [ "$code" -eq 0 ]
check "gen-room --help example" contains "$tmp/ghelp" "omnihouse gen-room --seed"
"$bin" gen-room --seed 7 --walls 12 --out "$tmp/room7.json" >"$tmp/gen.log" 2>&1; code=$?
check "gen-room exits 0" [ "$code" -eq 0 ]
check "gen-room writes a room file" contains "$tmp/room7.json" '"format": *"omnihouse.room/2"'
check "gen-room names the room by seed and walls" contains "$tmp/room7.json" '"name": *"generated-7-12"'
check "gen-room reports walls, perimeter, area, openings and path" \
  bash -c "grep -q 'walls: *12' '$tmp/gen.log' && grep -q 'perimeter:' '$tmp/gen.log' && grep -q 'area:' '$tmp/gen.log' \
    && grep -q 'openings:' '$tmp/gen.log' && grep -q 'room7.json' '$tmp/gen.log'"
"$bin" gen-room --seed 7 --walls 12 --out "$tmp/room7b.json" >/dev/null 2>&1
check "gen-room: same seed, same bytes" cmp -s "$tmp/room7.json" "$tmp/room7b.json"
"$bin" gen-room --seed 8 --walls 12 --out "$tmp/room8.json" >/dev/null 2>&1
check "gen-room: another seed, another room" bash -c "! cmp -s '$tmp/room7.json' '$tmp/room8.json'"
"$bin" gen-room --seed 7 --walls 7 --out "$tmp/odd.json" >"$tmp/odd.log" 2>&1; code=$?
check "gen-room with an odd wall count exits 2" [ "$code" -eq 2 ]
check "gen-room names the odd --walls" contains "$tmp/odd.log" "\-\-walls: 7 is odd"
check "gen-room with an odd wall count writes nothing" [ ! -e "$tmp/odd.json" ]
"$bin" gen-room --walls 8 --out "$tmp/noseed.json" >"$tmp/noseed.log" 2>&1; code=$?
check "gen-room without --seed exits 2" [ "$code" -eq 2 ]
"$bin" gen-room --seed 1 --out "$tmp/no/such/folder/r.json" >"$tmp/nodir.log" 2>&1; code=$?
check "gen-room into a missing folder exits 2" [ "$code" -eq 2 ]
# --realism: plain is the rooms so far, byte for byte; varied keeps the shape and draws the look.
"$bin" gen-room --seed 7 --walls 12 --realism plain --out "$tmp/room7p.json" >/dev/null 2>&1
check "gen-room --realism plain: the same bytes as without it" cmp -s "$tmp/room7.json" "$tmp/room7p.json"
"$bin" gen-room --seed 7 --walls 12 --realism varied --out "$tmp/room7v.json" >"$tmp/genv.log" 2>&1; code=$?
check "gen-room --realism varied exits 0 and says how the room looks" \
  bash -c "[ $code -eq 0 ] && grep -q 'look: .* floor, .* walls; mopboard' '$tmp/genv.log'"
"$bin" gen-room --seed 7 --walls 12 --realism varied --out "$tmp/room7v2.json" >/dev/null 2>&1
check "gen-room --realism varied: the same seed, the same bytes" cmp -s "$tmp/room7v.json" "$tmp/room7v2.json"
check "gen-room --realism varied: the plain room's corners and start, another look" \
  node -e 'const fs = require("fs"); const p = JSON.parse(fs.readFileSync(process.argv[1])), v = JSON.parse(fs.readFileSync(process.argv[2]));
    process.exit(JSON.stringify(p.corners) === JSON.stringify(v.corners) && JSON.stringify(p.start) === JSON.stringify(v.start) &&
      JSON.stringify(p.materials) !== JSON.stringify(v.materials) ? 0 : 1)' "$tmp/room7.json" "$tmp/room7v.json"
"$bin" gen-room --seed 7 --realism fancy --out "$tmp/fancy.json" >"$tmp/fancy.log" 2>&1; code=$?
check "gen-room --realism fancy exits 2 and names the option" bash -c "[ $code -eq 2 ] && grep -q -- '--realism' '$tmp/fancy.log'"
"$bin" gen-room --seed 5 --walls 6 --realism varied --chimney-breasts 1 --niches 1 --jogs 1 --pillars 1 --corridor \
  --out "$tmp/room5f.json" >"$tmp/genf.log" 2>&1; code=$?
check "gen-room with every short-wall feature exits 0 with 6 + 14 walls and a pillar" \
  bash -c "[ $code -eq 0 ] && grep -q 'walls: *20 ' '$tmp/genf.log' && grep -q 'pillars: *1' '$tmp/genf.log' \
    && grep -q '\"name\": *\"generated-5-6-breasts1-niches1-jogs1-pillars1-corridor\"' '$tmp/room5f.json'"
# What render accepts of them: both, rendered from their start.
for r in room7v room5f; do
  pose=$(node -e 'const s = JSON.parse(require("fs").readFileSync(process.argv[1])).start; console.log(s.x, s.y, s.heading_deg)' "$tmp/$r.json")
  read -r x y heading <<<"$pose"
  "$bin" render --room "$tmp/$r.json" --x "$x" --y "$y" --heading "$heading" --samples 1 --out "$tmp/render-$r" >"$tmp/render-$r.log" 2>&1; code=$?
  check "render accepts the generated $r and writes both images" \
    bash -c "[ $code -eq 0 ] && [ -s '$tmp/render-$r/lower.png' ] && [ -s '$tmp/render-$r/upper.png' ]"
done

# evaluate: a layout of the box 1 % long in x against box.json (when the shared data is there),
# then the same with doors, windows, the ceiling's sigma and the mopboard, and bad input.
if [ -f "$box" ]; then
  cat >"$tmp/box.layout.json" <<'LAYOUT'
{"format": "omnihouse.layout/1", "units": "cm", "frame": "gcs",
 "corners": [[0, 0], [0, -404], [300, -404], [300, 0]],
 "walls": [{"length": 404, "sigma": 0.4, "points": 800, "rms": 0.5}, {"length": 300, "sigma": null, "points": 600, "rms": 0.5},
           {"length": 404, "sigma": 0.4, "points": 800, "rms": 0.5}, {"length": 300, "sigma": 0.4, "points": 600, "rms": 0.5}],
 "ceiling_height": 250, "ceiling_sigma": null, "mopboard_height": 8, "openings": [], "perimeter": 1408, "area": 121200, "optimizer": "thesis"}
LAYOUT
  "$bin" evaluate --room "$box" --layout "$tmp/box.layout.json" --out "$tmp/accuracy.json" >"$tmp/eval.log" 2>&1; code=$?
  check "evaluate exits 0" [ "$code" -eq 0 ]
  check "evaluate prints the per-wall table, the mean and the IoU" \
    bash -c "grep -q '^ *0 *400.0 *404.0 *+4.00 *+1.00' '$tmp/eval.log' && grep -q 'mean |error|: 0.500 %, worst 1.000 %' '$tmp/eval.log' \
      && grep -q '2-D IoU: *0.9901' '$tmp/eval.log'"
  check "evaluate --out writes the JSON report" \
    bash -c "grep -q '\"format\": *\"omnihouse.accuracy/1\"' '$tmp/accuracy.json' && grep -q '\"walls_matched\": *true' '$tmp/accuracy.json'"
  check "evaluate of a layout without openings: both of the box's missed, none claimed wrongly" \
    bash -c "grep -q 'recall 0.000, precision 1.000, no edges compared' '$tmp/eval.log' && grep -q '^ *1 *1 *window *missed' '$tmp/eval.log' \
      && grep -q '3-D IoU: *0.9901' '$tmp/eval.log'"
  # The same walls with the ceiling 1 % high (sigma 1.25 cm), the mopboard 0.5 cm low, the door 1.5 cm
  # to the right and 1 cm low at the top, the window typed as a door and an extra window on wall 0.
  sed -e 's/"ceiling_height": 250, "ceiling_sigma": null, "mopboard_height": 8,/"ceiling_height": 252.5, "ceiling_sigma": 1.25, "mopboard_height": 7.5,/' \
      -e 's/"openings": \[\]/"openings": [{"type": "window", "wall": 0, "offset": 150, "width": 100, "bottom": 100, "top": 180, "sigma": null}, {"type": "door", "wall": 1, "offset": 80, "width": 120, "bottom": 100, "top": 180, "sigma": null}, {"type": "door", "wall": 2, "offset": 61.5, "width": 85, "bottom": 0, "top": 204, "sigma": {"offset": 0.5, "width": 1, "bottom": 0.25, "top": 0.5}}]/' \
      "$tmp/box.layout.json" >"$tmp/open.layout.json"
  "$bin" evaluate --room "$box" --layout "$tmp/open.layout.json" --out "$tmp/open.accuracy.json" >"$tmp/evalopen.log" 2>&1; code=$?
  check "evaluate with openings exits 0" [ "$code" -eq 0 ]
  check "evaluate prints recall, precision, the worst edge and the target" contains "$tmp/evalopen.log" \
    "2 real, 3 in the layout, 2 matched, 1 typed right: recall 0.500, precision 0.333, worst edge 1.50 cm (target 3 cm): target not met"
  check "evaluate prints each opening's edge errors, the mistyped one and the extra one" \
    bash -c "grep -q '^ *0 *2 *door *2 door *+1.50 *+1.50 *+0.00 *-1.00 *+0.00$' '$tmp/evalopen.log' \
      && grep -q '^ *1 *1 *window *1 door! *+0.00' '$tmp/evalopen.log' && grep -q 'extra in the layout: opening 0$' '$tmp/evalopen.log'"
  check "evaluate prints the 3-D IoU, the ceiling in sigmas and the mopboard" \
    bash -c "grep -q '3-D IoU: *0.9803' '$tmp/evalopen.log' && grep -q '252.5 +- 1.25 cm estimated, +1.00 % (+2.00 sigma)' '$tmp/evalopen.log' \
      && grep -q 'mopboard: *8.0 cm real, 7.5 cm estimated, -0.50 cm' '$tmp/evalopen.log'"
  check "evaluate --out writes the openings, the 3-D IoU, the ceiling's sigma and the mopboard" \
    bash -c "f='$tmp/open.accuracy.json'; grep -q '\"recall\": 0.5,' \$f && grep -q '\"precision\": 0.333' \$f \
      && grep -q '\"max_abs_edge_error\": 1.5,' \$f && grep -q '\"target_met\": false' \$f \
      && grep -q '\"unmatched_layout_openings\": \[0\]' \$f \
      && grep -q '\"errors_in_sigma\": {\"offset\": 3, \"width\": 0, \"bottom\": 0, \"top\": -2}' \$f \
      && grep -q '\"iou_3d\": {\"value\": 0.9802' \$f && grep -q '\"error_sigmas\": 2$' \$f \
      && grep -q '\"mopboard_height\": {\"real\": 8, \"estimated\": 7.5, \"error\": -0.5' \$f"
  sed 's/, {"length": 300, "sigma": 0.4, "points": 600, "rms": 0.5}\]/]/' "$tmp/box.layout.json" >"$tmp/bad.layout.json"
  "$bin" evaluate --room "$box" --layout "$tmp/bad.layout.json" >"$tmp/evalbad.log" 2>&1; code=$?
  check "evaluate of a layout with fewer walls than corners exits 2, naming the field" \
    bash -c "[ $code -eq 2 ] && grep -q 'bad.layout.json: walls: expected one wall per corner (4), got 3' '$tmp/evalbad.log'"
fi
"$bin" evaluate --room "$tmp/room7.json" --layout "$tmp/no-such-layout.json" >"$tmp/evalmiss.log" 2>&1; code=$?
check "evaluate with a missing layout exits 2 and names it" bash -c "[ $code -eq 2 ] && grep -q 'no-such-layout.json' '$tmp/evalmiss.log'"

# survey: the default room (calibrating first), the session it records, --resume, bad input.
# calibrate-odometry: the thesis' Table 3.2 (one trial per row) fitted as (3.32); the unit's own run.
cat >"$tmp/table32.json" <<'JSON'
{"format": "omnihouse.drift_table/1", "units": "cm", "rows": [
  {"distance": 30, "deviations": [0.31]}, {"distance": 40, "deviations": [0.41]}, {"distance": 50, "deviations": [0.83]},
  {"distance": 60, "deviations": [0.88]}, {"distance": 70, "deviations": [0.93]}, {"distance": 80, "deviations": [1.38]},
  {"distance": 90, "deviations": [1.93]}, {"distance": 100, "deviations": [2.14]}, {"distance": 110, "deviations": [2.55]},
  {"distance": 120, "deviations": [2.70]}, {"distance": 130, "deviations": [2.90]}, {"distance": 140, "deviations": [3.2]},
  {"distance": 150, "deviations": [3.32]}]}
JSON
"$bin" calibrate-odometry --rig "$tmp/unit/rig-calibrated.json" --table "$tmp/table32.json" --out "$tmp/odo/rig.json" \
  >"$tmp/odo.log" 2>&1; code=$?
check "calibrate-odometry --table exits 0 and writes the rig" bash -c "[ $code -eq 0 ] && [ -s '$tmp/odo/rig.json' ] && [ -s '$tmp/odo/rig.lower.table.json' ]"
check "calibrate-odometry --table reproduces (3.32)" \
  json "$tmp/odo/rig.json" 'Math.abs(j.odometer.drift_coefficients[2] - 0.000379467) < 2e-5 && Math.abs(j.odometer.drift_coefficients[3] + 1.4478e-06) < 1e-7'
"$bin" calibrate-odometry --rig "$tmp/unit/rig-calibrated.json" --scene wall --out "$tmp/odo/run.json" >"$tmp/odorun.log" 2>&1; code=$?
check "calibrate-odometry --scene wall: the unit measures its own drift" \
  bash -c "[ $code -eq 0 ] && grep -q 'drove straight beside a wall 21 times' '$tmp/odorun.log' && grep -q 'Drift curve (3.34)' '$tmp/odorun.log'"
# The same with the lengths a tape read: 70340 cm where the encoders counted 70000, a scale 1.00486.
cat >"$tmp/table-taped.json" <<'JSON'
{"format": "omnihouse.drift_table/1", "units": "cm", "rows": [
  {"distance": 50, "deviations": [0.83], "travelled": [50.2, 50.3]},
  {"distance": 100, "deviations": [2.14], "travelled": [100.5, 100.4]},
  {"distance": 150, "deviations": [3.32], "travelled": [150.8, 150.7]}]}
JSON
"$bin" calibrate-odometry --rig "$tmp/unit/rig-calibrated.json" --table "$tmp/table-taped.json" --out "$tmp/odo/taped.json" \
  >"$tmp/odotaped.log" 2>&1; code=$?
check "calibrate-odometry --table with taped lengths fits the wheels' distance scale" \
  bash -c "[ $code -eq 0 ] && grep -q '6 taped moves went 1.0049 times their count' '$tmp/odotaped.log'"
check "the taped scale and its sigma are in the rig" \
  json "$tmp/odo/taped.json" 'j.odometer.noise.distance_scale_sigma > 0 && j.odometer.noise.distance_scale_sigma < 0.002 && j.odometer.distance_scale > 0.99'
sed 's/"deviations": \[0.31\]/"deviations": []/' "$tmp/table32.json" >"$tmp/table-bad.json"
"$bin" calibrate-odometry --rig "$tmp/unit/rig-calibrated.json" --table "$tmp/table-bad.json" --out "$tmp/odo/bad.json" \
  >"$tmp/odobad.log" 2>&1; code=$?
check "calibrate-odometry with a row without trials exits 2 and names it" \
  bash -c "[ $code -eq 2 ] && grep -q 'table-bad.json: rows\[0\].deviations: expected at least one' '$tmp/odobad.log'"

"$bin" survey --hardware ideal --out "$tmp/survey" >"$tmp/survey.log" 2>&1; code=$?
check "survey exits 0" [ "$code" -eq 0 ]
check "survey calibrates first" [ -s "$tmp/survey/rig-calibrated.json" ]
check "survey calibrates the odometer too, by the unit's own run (not the thesis' curve)" \
  bash -c "grep -q 'odometer: 21 straight moves beside a wall' '$tmp/survey.log' && ! grep -q '0.000379467' '$tmp/survey/rig-calibrated.json'"
check "survey summary: back at the start with the thesis lab's 8 walls" contains "$tmp/survey.log" "thesis-lab: back at the start after [0-9]* cycles; 8 walls found"
check "survey summary names the session" contains "$tmp/survey.log" "survey/session"
check "survey prints no progress lines into a pipe" bash -c "! grep -q \$'\\r' '$tmp/survey.log' && ! grep -q '^cycle ' '$tmp/survey.log'"
check "the session holds one line per cycle" bash -c "[ \$(wc -l < '$tmp/survey/session/cycles.jsonl') -ge 30 ]"
check "the session holds the image pairs" [ -s "$tmp/survey/session/images/cycle-0000.lower.png" ]
check "the session holds the rig used" contains "$tmp/survey/session/rig.json" "omnihouse.rig/1"
check "the session holds the simulated unit (for --resume)" contains "$tmp/survey/session/simulation-hardware.json" '"name": "ideal"'
check "the session records each cycle's encoder ticks" contains "$tmp/survey/session/cycles.jsonl" '"ticks":{"adjust":\['

check "survey writes the floor layout" contains "$tmp/survey/layout.json" '"optimizer": *"joint"'
check "survey writes the dimensioned floor plan" bash -c "grep -q '<svg ' '$tmp/survey/floorplan.svg' && [ \$(grep -c '<text' '$tmp/survey/floorplan.svg') -ge 8 ]"
check "survey finds the thesis lab's door and window" \
  bash -c "grep -q '\"type\": *\"door\"' '$tmp/survey/layout.json' && grep -q '\"type\": *\"window\"' '$tmp/survey/layout.json'"
"$bin" survey --rig "$tmp/unit/rig-calibrated.json" --out "$tmp/unit-survey" >"$tmp/unit-survey.log" 2>&1; code=$?
check "the default unit, calibrated as a person does, surveys the lab round (make run's path)" \
  bash -c "[ $code -eq 0 ] && grep -q 'thesis-lab: back at the start after [0-9]* cycles; 8 walls found' '$tmp/unit-survey.log'"
check "survey measures the ceiling" bash -c "grep -q '\"ceiling_height\": *2[0-9][0-9]\\.' '$tmp/survey/layout.json'"
check "survey summary gives the ceiling, the door and the window" contains "$tmp/survey.log" "Ceiling 2[0-9.]* ± [0-9.]* cm, mopboard [0-9.]* cm; 1 door, 1 window"
check "survey writes house.glb (glTF 2.0 binary)" bash -c "[ \"\$(head -c 4 '$tmp/survey/house.glb')\" = glTF ]"
check "survey writes house.obj with its materials" \
  bash -c "grep -q '^mtllib house.mtl' '$tmp/survey/house.obj' && grep -q '^o door_' '$tmp/survey/house.obj' && grep -q '^newmtl window' '$tmp/survey/house.mtl'"
check "survey writes report.html with the model and the viewer inlined" \
  bash -c "grep -q 'id=\"omnihouse-glb\"' '$tmp/survey/report.html' && grep -q 'id=\"table-walls\"' '$tmp/survey/report.html' && grep -q 'id=\"table-accuracy\"' '$tmp/survey/report.html'"
# omnihouse view: serves the folder on loopback, nothing outside it.
port=$((20000 + RANDOM % 20000))
ln -s /etc/passwd "$tmp/survey/leak.txt"
"$bin" view "$tmp/survey" --port "$port" >"$tmp/view.log" 2>&1 &
view_pid=$!
for _ in $(seq 50); do curl -s -o /dev/null "http://127.0.0.1:$port/" && break; sleep 0.1; done
check "view serves report.html" bash -c "[ \"\$(curl -s -o /dev/null -w '%{http_code}' http://127.0.0.1:$port/report.html)\" = 200 ]"
check "view serves the model with its type" bash -c "curl -s -I http://127.0.0.1:$port/house.glb | grep -qi 'content-type: model/gltf-binary'"
check "view refuses ../" bash -c "s=\$(curl -s --path-as-is -o /dev/null -w '%{http_code}' 'http://127.0.0.1:$port/../cli_test_view_secret'); [ \"\$s\" = 403 ] || [ \"\$s\" = 404 ] || [ \"\$s\" = 400 ]"
check "view refuses an absolute path" bash -c "s=\$(curl -s --path-as-is -o /dev/null -w '%{http_code}' 'http://127.0.0.1:$port//etc/passwd'); [ \"\$s\" = 403 ] || [ \"\$s\" = 404 ]"
check "view refuses a symlink that leads out" bash -c "[ \"\$(curl -s -o /dev/null -w '%{http_code}' http://127.0.0.1:$port/leak.txt)\" = 403 ]"
check "view prints its URL" contains "$tmp/view.log" "http://127.0.0.1:$port/"
kill "$view_pid" 2>/dev/null; wait "$view_pid" 2>/dev/null
rm -f "$tmp/survey/leak.txt"
"$bin" survey --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --out "$tmp/json" --json >"$tmp/json.out" 2>"$tmp/json.err"; code=$?
check "survey --json exits 0" [ "$code" -eq 0 ]
check "survey --json prints one JSON summary and nothing else" \
  json "$tmp/json.out" 'j.format === "omnihouse.survey_summary/1" && j.back_at_start && j.layout.walls === 8 && j.layout.doors === 1 && j.files.includes("report.html")'
"$bin" survey --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --out "$tmp/quiet" --quiet >"$tmp/quiet.out" 2>&1; code=$?
check "survey --quiet prints nothing and still writes the result" bash -c "[ $code -eq 0 ] && [ ! -s '$tmp/quiet.out' ] && [ -s '$tmp/quiet/report.html' ]"
"$bin" rebuild --session "$tmp/survey/session" --out "$tmp/rebuilt" >"$tmp/rebuild.log" 2>&1; code=$?
check "rebuild from the session exits 0" [ "$code" -eq 0 ]
check "rebuild gives the same layout.json as the survey that recorded it" cmp -s "$tmp/survey/layout.json" "$tmp/rebuilt/layout.json"
check "rebuild gives the same house.obj" cmp -s "$tmp/survey/house.obj" "$tmp/rebuilt/house.obj"
"$bin" rebuild --session "$tmp/survey/session" --out "$tmp/rebuilt-thesis" --optimizer thesis --json >"$tmp/rebuild.json" 2>"$tmp/rebuild.err"; code=$?
check "rebuild --json exits 0" [ "$code" -eq 0 ]
check "rebuild --json prints its summary, with the layout's walls" \
  json "$tmp/rebuild.json" 'j.format === "omnihouse.rebuild_summary/1" && j.exit_code === 0 && j.optimizer === "thesis" && j.cycles > 10 && j.layout.walls === 8'
check "rebuild --optimizer thesis writes Alg. 5.1's layout" contains "$tmp/rebuilt-thesis/layout.json" '"optimizer": *"thesis"'
"$bin" rebuild --session "$tmp/survey/session" --out "$tmp/rebuilt-plaster" --mopboard-depth 2 >"$tmp/plaster.log" 2>&1; code=$?
check "rebuild --mopboard-depth 2 exits 0 and says the walls are plaster to plaster" \
  bash -c "[ $code -eq 0 ] && grep -q 'plaster to plaster' '$tmp/rebuilt-plaster/layout.json'"
# The lab turns left at 6 of its corners and right at 2: each wall's line 2 cm out, 4 x 2 x 2 cm more.
check "rebuild --mopboard-depth 2 puts the lab's walls 2 cm further out: the perimeter 16 cm longer" \
  node -e 'const r = f => JSON.parse(require("fs").readFileSync(f, "utf8")); const d = r(process.argv[2]).perimeter - r(process.argv[1]).perimeter; process.exit(Math.abs(d - 16) < 0.01 ? 0 : 1)' \
  "$tmp/rebuilt/layout.json" "$tmp/rebuilt-plaster/layout.json"
"$bin" rebuild --session "$tmp/survey/session" --out "$tmp/rebuilt-deep" --mopboard-depth 9 >"$tmp/deep.log" 2>&1; code=$?
check "rebuild refuses a mopboard deeper than 5 cm (exit 2, naming the option)" \
  bash -c "[ $code -eq 2 ] && grep -q -- '--mopboard-depth' '$tmp/deep.log'"
"$bin" experiment --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --runs 2 --out "$tmp/exp" --json >"$tmp/exp.json" 2>"$tmp/exp.err"; code=$?
check "experiment --runs 2 exits 0" [ "$code" -eq 0 ]
check "experiment --json: both runs compared, joint better than 0.5 % mean" \
  json "$tmp/exp.json" 'j.format === "omnihouse.experiment_summary/1" && j.runs.length === 2 && j.over_the_runs.compared === 2 && j.over_the_runs.joint.mean_error_percent < 0.5 && j.runs[1].seed === 2'
check "experiment writes Table 6.1 for both optimizers" \
  bash -c "grep -q '2 of 2 surveys closed their loop with every wall matched' '$tmp/exp/experiment-thesis-lab.md' && grep -q '^| thesis (Alg. 5.1) |' '$tmp/exp/experiment-thesis-lab.md' && grep -q '^| joint |' '$tmp/exp/experiment-thesis-lab.md'"
"$bin" stress --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --rooms 2 --min-walls 4 --max-walls 6 --seed 100 --out "$tmp/stress" \
  --json >"$tmp/stress.json" 2>"$tmp/stress.err"; code=$?
check "stress over 2 generated rooms exits 0 (every target met)" [ "$code" -eq 0 ]
check "stress --json: a 4- and a 6-wall room, each closed and meeting every target" \
  json "$tmp/stress.json" 'j.format === "omnihouse.stress_summary/1" && j.realism === "plain" && j.rooms.length === 2 && j.rooms[0].walls === 4 && j.rooms[1].walls === 6 && j.rooms.every((r) => r.closed && r.targets_met && r.joint.mean_abs_error_percent < 0.5) && j.rooms_surveyed === 2 && j.rooms_skipped === 0 && j.rooms_meeting_every_target === 2'
check "stress writes its table" contains "$tmp/stress/stress.md" "Every target met in 2 of 2 rooms surveyed"
"$bin" gen-room --seed 101 --walls 6 --out "$tmp/gen101.json" >/dev/null 2>&1
check "stress's room file is gen-room's for the same seed and walls" cmp -s "$tmp/gen101.json" "$tmp/stress/rooms/generated-101-6.json"
# --realism varied: each room's look from its own seed, as gen-room draws it (the survey's outcome aside).
"$bin" stress --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --rooms 1 --min-walls 4 --max-walls 4 --seed 100 \
  --realism varied --mopboard-depth-ruler --out "$tmp/stress-varied" --json >"$tmp/stress-varied.json" 2>/dev/null
"$bin" gen-room --seed 100 --walls 4 --realism varied --out "$tmp/gen100v.json" >/dev/null 2>&1
check "stress --realism varied surveys gen-room --realism varied's room" \
  cmp -s "$tmp/gen100v.json" "$tmp/stress-varied/rooms/generated-100-4.json"
check "stress --realism varied says so in its table" contains "$tmp/stress-varied/stress.md" "--realism varied"
check "stress --mopboard-depth-ruler tells the survey the room's own depth as a ruler reads it (to the mm, within 5 sigma)" \
  node -e 'const r = f => JSON.parse(require("fs").readFileSync(f, "utf8")); const s = r(process.argv[1]), room = r(process.argv[2]);
    const read = s.rooms[0].mopboard_depth_cm, truth = room.mopboard.depth || 0;
    process.exit(s.mopboard_depth === "ruler" && truth > 0.5 && Math.abs(read - truth) < 0.5 && Math.abs(read * 10 - Math.round(read * 10)) < 1e-9 ? 0 : 1)' \
  "$tmp/stress-varied.json" "$tmp/gen100v.json"
"$bin" stress --rooms 1 --mopboard-depth-ruler --mopboard-depth-sigma 0.5 --out "$tmp/stress-ruler-sigma" >"$tmp/stress-ruler-sigma.log" 2>&1; code=$?
check "stress --mopboard-depth-ruler with --mopboard-depth-sigma exits 2 and names both (the ruler's sigma is its own)" \
  bash -c "[ $code -eq 2 ] && grep -q -- '--mopboard-depth-ruler' '$tmp/stress-ruler-sigma.log' && grep -q -- '--mopboard-depth-sigma' '$tmp/stress-ruler-sigma.log'"
# Short walls (issue 13 §5): the features cut as gen-room cuts them, their walls counted.
"$bin" stress --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --rooms 1 --min-walls 4 --max-walls 4 --seed 100 \
  --jogs 1 --out "$tmp/stress-jog" --json >"$tmp/stress-jog.json" 2>/dev/null
"$bin" gen-room --seed 100 --walls 4 --jogs 1 --out "$tmp/gen100j.json" >/dev/null 2>&1
check "stress --jogs surveys gen-room --jogs's room" cmp -s "$tmp/gen100j.json" "$tmp/stress-jog/rooms/generated-100-4-jogs1.json"
check "stress --jogs: the room's walls include the jog's two, and the summary names the feature" \
  json "$tmp/stress-jog.json" 'j.rooms[0].walls === 6 && j.features.jogs === 1 && j.features.short_walls === false && j.rooms[0].generated'
"$bin" stress --rooms 1 --short-walls --jogs 1 --out "$tmp/stress-excl" >"$tmp/stress-excl.log" 2>&1; code=$?
check "stress --short-walls with --jogs exits 2 and names both" \
  bash -c "[ $code -eq 2 ] && grep -q -- '--short-walls' '$tmp/stress-excl.log' && grep -q -- '--jogs' '$tmp/stress-excl.log'"
# On a terminal (a pty from util-linux's script, Debian-essential) the same run shows a progress bar
# with an ETA, rewritten in place.
script -qec "'$bin' stress --hardware ideal --rig '$tmp/survey/rig-calibrated.json' --rooms 2 --min-walls 4 --max-walls 4 --seed 100 --out '$tmp/stress-tty'" \
  /dev/null >"$tmp/stress-tty.log" 2>&1; code=$?
check "stress on a terminal shows a progress bar with an ETA" \
  bash -c "[ $code -eq 0 ] && grep -q 'ETA [0-9]' '$tmp/stress-tty.log' && grep -q 'room 2 of 2' '$tmp/stress-tty.log' && grep -q \$'\\r' '$tmp/stress-tty.log'"
"$bin" stress --rooms 1 --min-walls 5 --out "$tmp/stress-odd" >"$tmp/stress-odd.log" 2>&1; code=$?
check "stress with an odd wall count exits 2 and says so" bash -c "[ $code -eq 2 ] && grep -q 'expected even wall counts' '$tmp/stress-odd.log'"
if [ -n "${OMNIHOUSE_SHARED_DIR:-}" ] && [ -f "$OMNIHOUSE_SHARED_DIR/rooms/thesis-lab.json" ]; then
  "$bin" evaluate --room "$OMNIHOUSE_SHARED_DIR/rooms/thesis-lab.json" --layout "$tmp/survey/layout.json" >"$tmp/seval.log" 2>&1; code=$?
  check "evaluate of the survey's layout against thesis-lab matches its 8 walls" bash -c "[ $code -eq 0 ] && grep -q '8 walls matched' '$tmp/seval.log'"
  "$bin" evaluate --room "$OMNIHOUSE_SHARED_DIR/rooms/thesis-lab.json" --layout "$tmp/survey/layout.json" --json >"$tmp/seval.json" 2>"$tmp/seval.err"; code=$?
  check "evaluate --json prints the accuracy report" \
    json "$tmp/seval.json" 'j.format === "omnihouse.accuracy/1" && j.walls_matched && j.walls.length === 8 && j.mean_abs_error_percent < 0.5'
fi
full=$(wc -l < "$tmp/survey/session/cycles.jsonl")
head -n 12 "$tmp/survey/session/cycles.jsonl" > "$tmp/cut" && head -c 200 <(sed -n 13p "$tmp/survey/session/cycles.jsonl") >> "$tmp/cut"
mv "$tmp/cut" "$tmp/survey/session/cycles.jsonl"
"$bin" survey --resume "$tmp/survey" >"$tmp/resume.log" 2>&1; code=$?
check "survey --resume of an interrupted survey exits 0" [ "$code" -eq 0 ]
check "survey --resume replays the recorded cycles" contains "$tmp/resume.log" "after 12 recorded cycles"
check "survey --resume finishes the same survey" bash -c "[ \$(wc -l < '$tmp/survey/session/cycles.jsonl') -eq $full ]"
"$bin" rebuild --session "$tmp/survey" --out "$tmp/wrong" >"$tmp/wrongsession.log" 2>&1; code=$?
check "rebuild given an output folder exits 2 and names its session folder" \
  bash -c "[ $code -eq 2 ] && grep -q -- '--session $tmp/survey/session' '$tmp/wrongsession.log'"
"$bin" survey --resume "$tmp/survey/session" >"$tmp/wrongresume.log" 2>&1; code=$?
check "survey --resume given a folder with no session/ exits 2 and says what it takes" \
  bash -c "[ $code -eq 2 ] && grep -q 'the --out folder of an interrupted survey' '$tmp/wrongresume.log'"
"$bin" survey --resume "$tmp/survey" >"$tmp/resume2.log" 2>&1; code=$?
check "survey --resume of a finished survey exits 0 and says so" bash -c "[ $code -eq 0 ] && grep -q 'already ended' '$tmp/resume2.log'"
sed -i '5s/.*/{"cycle": 4, broken/' "$tmp/survey/session/cycles.jsonl"
"$bin" survey --resume "$tmp/survey" >"$tmp/broken.log" 2>&1; code=$?
check "survey --resume of a broken log exits 2" [ "$code" -eq 2 ]
check "the broken log line is named by file and line" contains "$tmp/broken.log" "cycles.jsonl: line 5"
# A session with a missing or a truncated image: --resume names the cycle and the file.
"$bin" survey --hardware ideal --rig "$tmp/survey/rig-calibrated.json" --out "$tmp/s3" >/dev/null 2>&1
head -n 10 "$tmp/s3/session/cycles.jsonl" > "$tmp/cut3" && mv "$tmp/cut3" "$tmp/s3/session/cycles.jsonl"
mv "$tmp/s3/session/images/cycle-0003.lower.png" "$tmp/kept.png"
"$bin" survey --resume "$tmp/s3" >"$tmp/noimg.log" 2>&1; code=$?
check "survey --resume with a missing image exits 2" [ "$code" -eq 2 ]
check "the missing image is named with its cycle" contains "$tmp/noimg.log" "cycle-0003.lower.png: cycle 3: the lower image is missing"
mv "$tmp/kept.png" "$tmp/s3/session/images/cycle-0003.lower.png"
head -c 2000 "$tmp/s3/session/images/cycle-0004.upper.png" > "$tmp/cut.png" && mv "$tmp/cut.png" "$tmp/s3/session/images/cycle-0004.upper.png"
"$bin" survey --resume "$tmp/s3" >"$tmp/trunc.log" 2>&1; code=$?
check "survey --resume with a truncated image exits 2" [ "$code" -eq 2 ]
check "the truncated image is named with its cycle" contains "$tmp/trunc.log" "cycle-0004.upper.png: cycle 4: the upper image is truncated"
"$bin" survey --room "$tmp/no-such-room.json" --out "$tmp/s2" >"$tmp/noroom.log" 2>&1; code=$?
check "survey with a missing room exits 2" [ "$code" -eq 2 ]
check "survey names the missing room" contains "$tmp/noroom.log" "no-such-room.json"

# Never a confident wrong answer (issue 13 §6): a varied room whose wall and ceiling are the same
# white, on its own unit, calibrated as the survey calibrates it. The ceiling's edge found scatters
# 13 cm between the views, so the result is written but marked unreliable, and the survey exits 3.
"$bin" gen-room --seed 1003 --walls 10 --realism varied --out "$tmp/r1003.json" >/dev/null 2>&1
"$bin" gen-hardware --seed 1003 --out "$tmp/u1003.json" >/dev/null 2>&1
"$bin" survey --room "$tmp/r1003.json" --hardware "$tmp/u1003.json" --seed 1003 --detector floor --out "$tmp/s1003" \
  --json >"$tmp/s1003.json" 2>"$tmp/s1003.log"; code=$?
check "an unreliable survey exits 3" [ "$code" -eq 3 ]
check "its layout.json is written, marked unreliable, naming the ceiling's scatter" json "$tmp/s1003/layout.json" \
  'j.status === "unreliable" && j.problems.some(p => p.includes("ceiling\u0027s edge scatters"))'
check "its --json summary says unreliable with the same problem" json "$tmp/s1003.json" \
  'j.exit_code === 3 && j.layout.status === "unreliable" && j.layout.problems.some(p => p.includes("ceiling"))'
check "its report carries the banner" contains "$tmp/s1003/report.html" 'class="unreliable"'
check "stderr says the layout is written but unreliable" contains "$tmp/s1003.log" "written but UNRELIABLE"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
