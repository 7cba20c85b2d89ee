# Shared by the scripts: paths, dependencies, configure and build.
# shellcheck shell=bash
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${WATER_BUILD_DIR:-$repo/build}"

prepare() {
    if [ "${SKIP_DEPS:-0}" != 1 ]; then
        bash "$repo/scripts/install-deps.sh"
    fi
    cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
}

# Runs a command on the display there is, or on a virtual one when there is none.
with_display() {
    if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
        "$@"
    else
        xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
    fi
}
