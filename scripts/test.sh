#!/usr/bin/env bash
# Builds everything and runs every test: unit tests, GLSL parity and golden images on the
# real OpenGL driver, and the command-line tests. Without a display, under xvfb-run.
# Extra arguments go to ctest (e.g. -L unit, -R golden).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

prepare
cmake --build "$build" -j 2
cd "$build"
with_display ctest --output-on-failure -j 2 "$@"
