#!/usr/bin/env bash
# The two pictures of the course site in docs/images/ (docs/README.md shows them): chapter 02's
# and chapter 08's pages with their chapters running, from headless Chromium, its WebGL2 on
# Mesa's llvmpipe (ANGLE on OpenGL, on a virtual display when there is none).
#   scripts/build-site.sh && scripts/site-screenshots.sh
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

site="${SITE_DIR:-$build/site}"
if [ ! -f "$site/index.html" ]; then
    echo "site-screenshots.sh: no site in $site: run scripts/build-site.sh first" >&2
    exit 1
fi
port=$((20000 + $$ % 20000))
python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port" >/dev/null 2>&1 &
server=$!
profile="$(mktemp -d)"
trap 'kill "$server" 2>/dev/null; rm -rf "$profile"' EXIT
sleep 1
for page in 02_reflection_refraction 08_caustics; do
    out="$repo/docs/images/site_${page:0:2}.png"
    with_display chromium --headless=new --no-sandbox --use-gl=angle --use-angle=gl \
        --ignore-gpu-blocklist --user-data-dir="$profile" --window-size=1280,900 \
        --virtual-time-budget=15000 --screenshot="$out" "http://127.0.0.1:$port/$page/" \
        >/dev/null 2>&1
    echo "wrote $out"
done
