#!/bin/bash
# The main job on a new machine: install, build, and mesh the built-in LV phantom (the Land et al.
# 2015 truncated ellipsoid). Writes build/phantom.vtu and prints the JSON summary.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MYOMESH_BUILD:-$here/build}
"$here/scripts/setup.sh"
"$build/bin/myomesh" --phantom -o "$build/phantom.vtu" --json "$@"
echo "wrote $build/phantom.vtu" >&2
