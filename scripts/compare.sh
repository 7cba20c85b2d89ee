#!/usr/bin/env bash
# Two chapters side by side, rendered by their own executables with the same camera, time and
# size, in one PNG with a label bar naming each (tools/image_compose.cpp puts them together):
#
#   scripts/compare.sh NN MM [--view V] [--time T] [--size WxH] [--set NAME=VALUE]...
#                      [--difference [--threshold N]] [-o FILE]
#
#   --view V        the camera preset of both chapters (default: each chapter's own default);
#                   --view NN=V sets it for chapter NN alone (chapter 01 has no water views)
#   --time T        the animation clock, seconds (default 2, as the golden images)
#   --size WxH      the size of each frame (default 640x360)
#   --set N=V       a parameter; one that only one of the chapters has goes to that one alone
#   --difference    a third panel: the per-pixel difference, amplified, and a one-line summary:
#                   the share of pixels changed by more than N levels of 255 in some channel
#                   (--threshold N, default 8: rounding alone moves many pixels by one or two)
#   -o FILE         where the PNG goes (default build/compare/compare_NN_MM[_V].png)
#
# Builds the two chapters and the tool first; SKIP_BUILD=1 uses what is in build/bin/.
# Exit status: 0 success, 2 bad usage (a chapter that does not exist, a view one of them lacks,
# a parameter neither has), 1 failure (a render, an unwritable output). No file is left behind
# unless it is complete.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

form="usage: scripts/compare.sh NN MM [--view V|NN=V] [--time T] [--size WxH] [--set NAME=VALUE]... [--difference [--threshold N]] [-o FILE]"
bad_usage() {
    echo "compare.sh: $1" >&2
    echo "$form" >&2
    exit 2
}
fail() {
    echo "compare.sh: $1" >&2
    exit 1
}

# The chapter folder (01_ads_lighting) of a number (1, 01), or nothing.
chapter_folder() {
    local number="$1" dir
    [[ "$number" =~ ^[0-9]{1,2}$ ]] || return 0
    number="$(printf '%02d' "$((10#$number))")"
    for dir in "$repo"/chapters/"$number"_*/; do
        [ -d "$dir" ] && basename "$dir" && return 0
    done
    return 0
}
chapters_there_are() {
    (cd "$repo/chapters" && ls -d [0-9][0-9]_*/ | cut -c1-2 | xargs)
}

[ $# -ge 2 ] || bad_usage "expected two chapter numbers"
first="$1"
second="$2"
shift 2
folders=()
for number in "$first" "$second"; do
    folder="$(chapter_folder "$number")"
    [ -n "$folder" ] || bad_usage "no chapter '$number'; there are: $(chapters_there_are)"
    folders+=("$folder")
done
ids=("${folders[0]:0:2}" "${folders[1]:0:2}")

views=("" "")
time_fixed=2
size=640x360
sets=()
difference=""
threshold=""
output=""
view_name=""
while [ $# -gt 0 ]; do
    case "$1" in
        --view | --time | --size | --set | -o)
            [ $# -ge 2 ] || bad_usage "missing value for '$1'"
            ;;
    esac
    case "$1" in
        --view)
            if [[ "$2" =~ ^([0-9]{1,2})=(.+)$ ]]; then
                number="$(printf '%02d' "$((10#${BASH_REMATCH[1]}))")"
                matched=""
                for k in 0 1; do
                    if [ "${ids[$k]}" = "$number" ]; then
                        views[k]="${BASH_REMATCH[2]}"
                        matched=1
                    fi
                done
                [ -n "$matched" ] || bad_usage "bad argument '--view $2': chapter $number is not one of the two"
            else
                views=("$2" "$2")
            fi
            view_name="${view_name:+${view_name}_}${2//=/-}"
            shift 2
            ;;
        --time) time_fixed="$2"; shift 2 ;;
        --size) size="$2"; shift 2 ;;
        --set)
            [[ "$2" == ?*=* ]] || bad_usage "bad argument '--set $2': expected --set NAME=VALUE"
            sets+=("$2")
            shift 2
            ;;
        --difference) difference=1; shift ;;
        --threshold)
            [[ "${2:-}" =~ ^[0-9]+$ ]] && [ "$2" -le 254 ] ||
                bad_usage "bad argument '--threshold ${2:-}': expected a number of levels, 0..254"
            threshold="$2"
            shift 2
            ;;
        -o) output="$2"; shift 2 ;;
        *) bad_usage "unknown argument '$1'" ;;
    esac
done

if [ "${SKIP_BUILD:-0}" != 1 ]; then
    prepare
    cmake --build "$build" --target "ch${folders[0]}" "ch${folders[1]}" image_compose -j 2
fi
exes=("$build/bin/ch${folders[0]}" "$build/bin/ch${folders[1]}")
tool="$build/bin/image_compose"
for exe in "${exes[@]}" "$tool"; do
    [ -x "$exe" ] || fail "$exe is not built (run without SKIP_BUILD=1)"
done

# What each chapter knows, from the executables themselves (no display needed).
titles=()
params=()
chapter_views=()
for k in 0 1; do
    help="$("${exes[$k]}" --help)"
    titles+=("$(head -n 1 <<<"$help" | sed 's/: .*//')")
    chapter_views+=("$(sed -n 's/^views: *//p' <<<"$help")")
    params+=(" $("${exes[$k]}" --list-params | awk 'NR > 1 { printf "%s ", $1 }')")
done

for k in 0 1; do
    view="${views[$k]}"
    if [ -n "$view" ] && [[ " ${chapter_views[$k]} " != *" $view "* ]]; then
        bad_usage "chapter ${ids[$k]} has no view '$view'; its views: ${chapter_views[$k]}"
    fi
done

# Each --set goes to the chapters that have the parameter.
args0=()
args1=()
for setting in "${sets[@]+"${sets[@]}"}"; do
    name="${setting%%=*}"
    known=""
    for k in 0 1; do
        if [[ "${params[$k]}" == *" $name "* ]]; then
            known="$known $k"
            if [ "$k" = 0 ]; then args0+=(--set "$setting"); else args1+=(--set "$setting"); fi
        fi
    done
    case "$known" in
        "") bad_usage "bad argument '--set $setting': neither chapter ${ids[0]} nor ${ids[1]} has a parameter '$name'" ;;
        " 0") echo "--set $setting: chapter ${ids[0]} only" ;;
        " 1") echo "--set $setting: chapter ${ids[1]} only" ;;
    esac
done
for k in 0 1; do
    if [ -n "${views[$k]}" ]; then
        if [ "$k" = 0 ]; then args0+=(--view "${views[$k]}"); else args1+=(--view "${views[$k]}"); fi
    fi
done

# Every argument checked by the chapters themselves before anything is rendered: a bad
# --time, --size or value is refused here (status 2, the chapter's own message).
for k in 0 1; do
    if [ "$k" = 0 ]; then mine=("${args0[@]+"${args0[@]}"}"); else mine=("${args1[@]+"${args1[@]}"}"); fi
    if ! message="$("${exes[$k]}" --time "$time_fixed" --size "$size" "${mine[@]+"${mine[@]}"}" --list-params 2>&1 >/dev/null)"; then
        echo "$message" >&2
        bad_usage "chapter ${ids[$k]} refused the arguments above"
    fi
done

if [ -z "$output" ]; then
    mkdir -p "$build/compare"
    output="$build/compare/compare_${ids[0]}_${ids[1]}${view_name:+_$view_name}${difference:+_difference}.png"
fi
folder="$(dirname "$output")"
if [ -d "$output" ]; then
    fail "cannot write $output: it is a folder"
elif [ ! -d "$folder" ]; then
    fail "cannot write $output: folder $folder does not exist"
elif [ ! -w "$folder" ]; then
    fail "cannot write $output: folder $folder is not writable"
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for k in 0 1; do
    if [ "$k" = 0 ]; then mine=("${args0[@]+"${args0[@]}"}"); else mine=("${args1[@]+"${args1[@]}"}"); fi
    if ! with_display "${exes[$k]}" --headless --time "$time_fixed" --size "$size" \
        "${mine[@]+"${mine[@]}"}" --screenshot "$tmp/$k.png" >"$tmp/log" 2>&1; then
        cat "$tmp/log" >&2
        fail "rendering chapter ${ids[$k]} failed (the message above says why)"
    fi
done

# The tool writes through a temporary file and a rename: the output is complete or absent.
output="$(cd "$folder" && pwd)/$(basename "$output")"
"$tool" side-by-side "$output" "${titles[0]}" "$tmp/0.png" "${titles[1]}" "$tmp/1.png" \
    ${difference:+--difference} ${threshold:+--threshold "$threshold"} || fail "putting the frames together failed"
echo "left: ${titles[0]}${views[0]:+ (${views[0]})}, right: ${titles[1]}${views[1]:+ (${views[1]})}, at $size, --time $time_fixed"
