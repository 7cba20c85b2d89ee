#!/usr/bin/env bash
# Installs what this project needs to build, run and test, from the distribution's packages.
# Debian/Ubuntu: apt-get (as root, or through sudo). Elsewhere: prints what to install.
#   scripts/install-deps.sh              what the build and the tests need
#   scripts/install-deps.sh PACKAGE...   these instead, when missing (e.g. python3-matplotlib,
#                                        which only scripts/benchmark.sh needs, for its plots)
set -euo pipefail

packages=(
    build-essential cmake pkg-config        # compiler and build tools
    libglfw3-dev libglm-dev libimgui-dev    # window, math, UI
    python3-glad                            # the glad 2 loader generator
    catch2 libstb-dev                       # tests, PNG output
    libgl-dev libgl1-mesa-dri libglx-mesa0  # OpenGL, with Mesa's llvmpipe for no-GPU machines
    xvfb xauth                              # a virtual display for headless runs
    mkdocs mkdocs-material python3-pymdownx # the course site (scripts/build-site.sh) and
    libjs-katex                             # its formulas, KaTeX served from the site
    emscripten chromium                     # the chapters in the browser, and its tests
)
if [ $# -gt 0 ]; then
    packages=("$@")
fi

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "This is not a Debian/Ubuntu system. Install the equivalents of:" >&2
    echo "  ${packages[*]}" >&2
    echo "(GLFW 3.3, GLM 0.9.9, Dear ImGui 1.86 with its GLFW/OpenGL3 backends, glad 2," >&2
    echo " Catch2 2.13, stb, CMake 3.25+) and run this again with SKIP_DEPS=1." >&2
    exit 1
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

echo "Installing: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
    as_root=()
elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
else
    echo "Not root and no sudo: install these packages, then run this again: ${missing[*]}" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
