#!/usr/bin/env bash
# Builds the chapters for the browser (WebGL2) with Debian's emscripten, from the same sources
# (the CMake preset `web`, in build-web/), and gathers each chapter's page, script, WebAssembly
# and packaged shaders into build-web/site/. Installs nothing: it needs the packages emscripten,
# libglm-dev and libstb-dev (chromium to look at the pages: scripts/web-check.py).
#   scripts/build-web.sh [NN...]     the chapters by number; default: all eight
#   then: python3 -m http.server --bind 127.0.0.1 --directory build-web/site 8080
#         and open http://127.0.0.1:8080/ch01.html?time=2&size=640x360
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$repo/build-web"
site="$build/site"

chapters=("$@")
if [ ${#chapters[@]} -eq 0 ]; then
    chapters=(01 02 03 04 05 06 07 08)
fi

for tool in emcc cmake; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "build-web.sh: $tool is missing: install the packages emscripten cmake" >&2
        exit 1
    fi
done

targets=()
for number in "${chapters[@]}"; do
    folder=$(cd "$repo/chapters" && compgen -G "${number}_*" | head -n 1 || true)
    if [ -z "$folder" ]; then
        echo "build-web.sh: no chapter $number in chapters/" >&2
        exit 2
    fi
    targets+=("ch$folder")
done

cmake --preset web -S "$repo" >/dev/null
cmake --build "$build" --target "${targets[@]}" -j "${JOBS:-2}"

mkdir -p "$site"
for target in "${targets[@]}"; do
    number="${target:2:2}"
    cp "$build/bin/$target.js" "$build/bin/$target.wasm" "$build/bin/$target.data" \
        "$build/bin/ch$number.html" "$site/"
done
cp "$build/bin/panel.js" "$site/"
echo "build-web.sh: ${targets[*]} in $site"
