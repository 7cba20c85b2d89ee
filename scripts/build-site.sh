#!/usr/bin/env bash
# Builds the course site: the pages of docs/ as HTML, with the formulas typeset by KaTeX, into
# build/site/ (or the folder given), offline from Debian's packages: mkdocs, mkdocs-material,
# python3-pymdownx and libjs-katex (installed when missing unless SKIP_DEPS=1). The build is
# strict: a broken link or any other warning fails it. scripts/serve-site.sh serves it.
#   scripts/build-site.sh [OUTPUT_DIR]     default build/site (SITE_DIR also sets it)
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

out="${1:-${SITE_DIR:-$build/site}}"
# The system's Python: Debian's mkdocs is installed for it, not for another python3 on PATH.
site_python=/usr/bin/python3
site_packages=(mkdocs mkdocs-material python3-pymdownx libjs-katex)
katex_dir="${KATEX_DIR:-/usr/share/javascript/katex}"

have_site_deps() {
    [ -x "$site_python" ] && "$site_python" -c "import mkdocs, material, pymdownx.arithmatex" \
        2>/dev/null && [ -f "$katex_dir/katex.min.js" ]
}
if ! have_site_deps; then
    if [ "${SKIP_DEPS:-0}" = 1 ]; then
        echo "build-site.sh: mkdocs, mkdocs-material, pymdownx or KaTeX is missing: install" \
            "${site_packages[*]}" >&2
        exit 1
    fi
    bash "$repo/scripts/install-deps.sh" "${site_packages[@]}"
fi

# The chapters in the browser, each at the top of its page (scripts/build-web.sh; WEB=0 leaves
# them out, and a machine without emscripten builds the pages alone, saying so).
live_dir=""
if [ "${WEB:-1}" != 0 ]; then
    if command -v emcc >/dev/null 2>&1; then
        bash "$repo/scripts/build-web.sh" >/dev/null
        live_dir="$repo/build-web/site"
    else
        echo "build-site.sh: no emcc (package emscripten): the pages without their live" \
            "chapters" >&2
    fi
fi

mkdir -p "$out"
out="$(cd "$out" && pwd)"
# mkdocs empties the folder first: never the repository, a folder holding it, or docs/.
case "$repo/" in
    "$out"/*) echo "build-site.sh: $out holds the repository: give an empty folder" >&2; exit 2 ;;
esac
case "$out/" in
    "$repo/docs/"*) echo "build-site.sh: $out is inside docs/" >&2; exit 2 ;;
esac
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# Debian's Jinja2 warns of its own deprecated escapes while it reads Material's templates;
# mkdocs reports each problem of the site itself as a WARNING, which fails the build.
status=0
(cd "$repo" && PYTHONWARNINGS=ignore::DeprecationWarning KATEX_DIR="$katex_dir" LIVE_DIR="$live_dir" \
    "$site_python" -m mkdocs build --strict --clean --config-file mkdocs.yml \
    --site-dir "$out") >"$log" 2>&1 || status=$?
if [ "$status" -ne 0 ] || grep -q "WARNING" "$log"; then
    cat "$log" >&2
    echo "build-site.sh: the site did not build cleanly (status $status)" >&2
    exit 1
fi
echo "The course site is in $out (scripts/serve-site.sh serves it)."
