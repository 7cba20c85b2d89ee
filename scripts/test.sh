#!/usr/bin/env bash
# Builds everything and runs every test: unit tests, GLSL parity and golden images on the
# real OpenGL driver, and the command-line tests. Without a display, under xvfb-run.
# Then the same tests again in the sanitizer build (the `asan` preset: AddressSanitizer and
# UBSan, in build-asan/), so that a memory error or undefined behaviour fails the run too
# (all but the golden images and the browser's tests, which check pixels, not this code).
# Extra arguments go to both ctest runs (e.g. -L unit, -R golden).
# Environment: SANITIZERS=0 runs the release build's tests only.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

prepare
cmake --build "$build" -j 2
# The chapters for the browser (the web tests load them in headless Chromium).
bash "$repo/scripts/build-web.sh" >/dev/null
(cd "$build" && with_display ctest --output-on-failure -j 2 "$@")

if [ "${SANITIZERS:-1}" != 0 ]; then
    echo "== the same tests under AddressSanitizer and UBSan (preset asan, build-asan/)"
    cd "$repo"
    cmake --preset asan >/dev/null
    cmake --build --preset asan
    # Not the golden images nor the browser (labels golden, web): pixels the release build has
    # checked, and no code of the sanitized build; every other test runs again.
    with_display ctest --preset asan -LE "golden|web" "$@"
fi
