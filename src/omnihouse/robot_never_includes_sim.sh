#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The robot's modules (camera, odometry, robot, vision, navigation, layout) never include the simulator: their
# sources and headers, tests aside (a test may build a world to check the robot against), name no
# omnihouse/sim/ header. Usage: robot_never_includes_sim.sh SRC_DIR (src/omnihouse).
set -u
src=${1:?usage: robot_never_includes_sim.sh src/omnihouse}
found=$(grep -nE '#include[[:space:]]*["<]omnihouse/sim/' \
  "$src"/camera/*.{h,cc} "$src"/odometry/*.{h,cc} "$src"/robot/*.h "$src"/vision/*.{h,cc} "$src"/navigation/*.{h,cc} \
  "$src"/layout/*.{h,cc} 2>/dev/null |
  grep -v '_test\.cc:')
if [ -n "$found" ]; then
  echo "The robot's modules include the simulator (DESIGN.md, Honesty rules):"
  echo "$found"
  exit 1
fi
# The check itself must see the files it guards.
n=$(ls "$src"/camera/*.h "$src"/navigation/*.h "$src"/layout/*.h "$src"/vision/*.h 2>/dev/null | wc -l)
if [ "$n" -lt 10 ]; then
  echo "robot_never_includes_sim.sh: only $n headers found under $src: wrong folder?"
  exit 1
fi
echo "ok: no sim/ include in camera/, odometry/, robot/, vision/, navigation/, layout/ ($n headers checked, and their sources)"
