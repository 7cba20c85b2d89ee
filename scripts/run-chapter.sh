#!/usr/bin/env bash
# Builds and runs one chapter:  scripts/run-chapter.sh [CHAPTER] [chapter options...]
# CHAPTER is a number (01) or a folder name (01_ads_lighting); default 01.
# With a display it opens a window. Without one it renders headless through xvfb-run and
# prints where the PNG went.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

chapter="${1:-01}"
[ $# -gt 0 ] && shift
folder="$(cd "$repo/chapters" && ls -d "${chapter#ch}"*/ 2>/dev/null | head -n 1 || true)"
folder="${folder%/}"
if [ -z "$folder" ]; then
    echo "no chapter '$chapter'; there are: $(cd "$repo/chapters" && ls -d [0-9]*/ | tr -d / | xargs)" >&2
    exit 2
fi

prepare
cmake --build "$build" --target "ch$folder" -j 2
exe="$build/bin/ch$folder"

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec "$exe" "$@"
fi
mkdir -p "$build/screenshots"
shot="$build/screenshots/ch$folder.png"
echo "No display: rendering headless (xvfb-run, Mesa's software OpenGL)."
with_display "$exe" --headless --screenshot "$shot" "$@"
