#!/usr/bin/env bash
# Serves the course site on this machine only (127.0.0.1), building it first when it is
# missing or older than a page, an image, mkdocs.yml or the site's scripts.
#   scripts/serve-site.sh [PORT]     default 8000 (PORT also sets it); Ctrl-C stops it
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

port="${1:-${PORT:-8000}}"
if ! [[ "$port" =~ ^[0-9]+$ ]] || [ "$port" -lt 1 ] || [ "$port" -gt 65535 ]; then
    echo "serve-site.sh: the port is a number from 1 to 65535, not '$port'" >&2
    exit 2
fi
site="${SITE_DIR:-$build/site}"
stamp="$site/index.html"
if [ ! -f "$stamp" ] || [ -n "$(find "$repo/docs" "$repo/mkdocs.yml" "$repo/scripts/site" \
        "$repo/scripts/build-site.sh" -newer "$stamp" -print -quit)" ]; then
    bash "$repo/scripts/build-site.sh" "$site"
fi
echo "Serving the course site at http://127.0.0.1:$port/ (Ctrl-C stops it)"
exec /usr/bin/python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port"
