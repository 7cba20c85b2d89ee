#!/usr/bin/env bash
# Regenerates the reference images in tests/golden/ from the current build, on purpose
# (after a change that is meant to change a picture). Look at each image before committing.
# Extra arguments select tests, e.g. -R 02_reflection.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

prepare
cmake --build "$build" -j 2
cd "$build"
WATER_UPDATE_GOLDEN=1 with_display ctest -L golden --output-on-failure "$@"
git -C "$repo" status --short tests/golden
