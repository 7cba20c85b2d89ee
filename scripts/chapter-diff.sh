#!/usr/bin/env bash
# The lesson as a diff: what chapter MM adds to chapter NN.
#
#   scripts/chapter-diff.sh NN MM [--stat]
#       Each chapter builds on the one before it: its lesson is the files of its own folders
#       (chapters/MM_*/ and shaders/MM_*/), and its main.cpp names the chapter and composes.
#       This prints the files of every chapter after NN up to MM, each in full as new lines
#       (found from the folders themselves), then the diff of the two main.cpp files
#       (whitespace-only changes hidden). --stat: lines added and removed per file instead.
#   scripts/chapter-diff.sh --check
#       checks the header of every chapter (chapters/[0-9][0-9]_*/main.cpp): each after the
#       first says "Builds on: chapter <the one before>", as its CMakeLists.txt does
#       (water_add_lesson(MM BUILDS_ON NN ...)), every file its "New in this chapter:"
#       sentence names exists, and its main.cpp removes at most 30 lines of the one before it
#       (whitespace-only changes not counted): the diff is the new lesson, not the old one
#       deleted. Exit 1 naming each fault. The tests run it.
#
# The header's two sentences are machine-read, so their form is fixed (docs/adding_a_chapter.md):
#   // Builds on: chapter 03 (the noise volume on chapter 02's water: NoisyWater).
#   // New in this chapter: waves.cpp (the waves), wave_plot.cpp, water.vert.
# Each starts at its words and ends with the first comment line that ends in a full stop (or at
# a blank comment line). A bare file name is in the chapter's own folders (chapters/MM_*/ or
# shaders/MM_*/); a path with a folder is from the repository root. No build is needed.
# CHAPTER_DIFF_ROOT=DIR reads the chapters of another tree (the tests use a broken one).
set -euo pipefail
repo="${CHAPTER_DIFF_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"

form="usage: scripts/chapter-diff.sh NN MM [--stat] | --check"
bad_usage() {
    echo "chapter-diff.sh: $1" >&2
    echo "$form" >&2
    exit 2
}

chapter_folder() {
    local number="$1" dir
    [[ "$number" =~ ^[0-9]{1,2}$ ]] || return 0
    number="$(printf '%02d' "$((10#$number))")"
    for dir in "$repo"/chapters/"$number"_*/; do
        [ -d "$dir" ] && basename "$dir" && return 0
    done
    return 0
}

# The sentence of a main.cpp's header that starts with $2 ("Builds on:"), on one line. One line
# per sentence when there are several (--check refuses that); nothing when there is none.
header_sentence() {
    awk -v start="$2" '
        !/^[[:space:]]*\/\// { exit }      # the header is the leading comment block
        {
            line = $0
            sub(/^[[:space:]]*\/\/[[:space:]]?/, "", line)
            if (collecting) {
                if (line ~ /^[[:space:]]*$/) { print text; collecting = 0; next }
                text = text " " line
            } else if (index(line, start) == 1) {
                text = substr(line, length(start) + 1)
                collecting = 1
            } else {
                next
            }
            if (text ~ /\.[[:space:]]*$/) { print text; collecting = 0 }
        }
        END { if (collecting) print text }
    ' "$1"
}

# The files a sentence names, one per line, as paths from the repository root.
named_files() {
    local folder="$1" text="$2" word
    grep -oE '[A-Za-z0-9_./-]+\.(cpp|hpp|h|glsl|vert|frag|geom|comp|cmake|py|sh|md)\b' <<<"$text" |
        while read -r word; do
            if [[ "$word" == */* ]]; then
                echo "$word"
            elif [ -e "$repo/shaders/$folder/$word" ]; then
                echo "shaders/$folder/$word"
            else
                echo "chapters/$folder/$word"
            fi
        done
}

# Lines added and removed between two files, whitespace-only changes not counted.
count_changes() {
    diff -w -B "$1" "$2" | awk '/^>/ { a++ } /^</ { r++ } END { printf "+%d -%d", a, r }' || true
}
check_headers() {
    local faults=0 previous="" previous_folder="" dir folder file builds count number lesson path
    local names removed
    for dir in "$repo"/chapters/[0-9][0-9]_*/; do
        [ -d "$dir" ] || continue
        folder="$(basename "$dir")"
        file="chapters/$folder/main.cpp"
        builds="$(header_sentence "$repo/$file" "Builds on:")"
        count=$(grep -c . <<<"$builds" || true)
        if [ -z "$previous" ]; then
            if [ "$count" -gt 0 ]; then
                echo "$file: the first chapter has no chapter before it, but says 'Builds on:'" >&2
                faults=$((faults + 1))
            fi
        elif [ "$count" -ne 1 ]; then
            echo "$file: expected one header sentence 'Builds on: chapter $previous ...', found $count" >&2
            faults=$((faults + 1))
        else
            number="$(grep -oE '^ *chapter [0-9][0-9]' <<<"$builds" | grep -oE '[0-9]{2}' || true)"
            if [ "$number" != "$previous" ]; then
                echo "$file: says 'Builds on: chapter ${number:-??}', but the chapter before it is $previous" >&2
                faults=$((faults + 1))
            fi
            lesson="$(grep -oE 'BUILDS_ON +[0-9]+' "$dir/CMakeLists.txt" 2>/dev/null | grep -oE '[0-9]+' || true)"
            if [ "$lesson" != "$previous" ]; then
                echo "chapters/$folder/CMakeLists.txt: its lesson library builds on '${lesson:-nothing}', not on chapter $previous" >&2
                faults=$((faults + 1))
            fi
        fi
        names=""
        while read -r path; do
            [ -n "$path" ] || continue
            if [ -e "$repo/$path" ]; then
                names="$names $path"
            else
                echo "$file: 'New in this chapter:' names $path, which does not exist" >&2
                faults=$((faults + 1))
            fi
        done < <(named_files "$folder" "$(header_sentence "$repo/$file" "New in this chapter:")")
        if [ -n "$previous" ]; then
            removed="$(count_changes "$repo/chapters/$previous_folder/main.cpp" "$repo/$file")"
            removed="${removed##*-}"
            if [ "$removed" -gt 30 ]; then
                echo "$file: removes $removed lines of chapters/$previous_folder/main.cpp (at most 30)" >&2
                faults=$((faults + 1))
            fi
        fi
        echo "ok: $file names$names"
        previous="${folder:0:2}"
        previous_folder="$folder"
    done
    if [ "$faults" -gt 0 ]; then
        echo "chapter-diff.sh: $faults fault(s) in the chapters' headers" >&2
        exit 1
    fi
}

total_added=0
total_removed=0
file_count=0
stat_line() {
    local counts
    counts="$(count_changes "$2" "$3")"
    printf '  %-52s %s%s\n' "$1" "$counts" "${4:-}"
    counts="${counts#+}"
    total_added=$((total_added + ${counts%% *}))
    total_removed=$((total_removed + ${counts##*-}))
    file_count=$((file_count + 1))
}

if [ "${1:-}" = "--check" ]; then
    [ $# -eq 1 ] || bad_usage "--check takes no other argument"
    check_headers
    exit 0
fi
[ $# -ge 2 ] || bad_usage "expected two chapter numbers"
old="$(chapter_folder "$1")"
new="$(chapter_folder "$2")"
for pair in "$1:$old" "$2:$new"; do
    [ -n "${pair#*:}" ] || bad_usage "no chapter '${pair%%:*}'; there are: $(cd "$repo/chapters" && ls -d [0-9][0-9]_*/ | cut -c1-2 | xargs)"
done
[ "$((10#${old:0:2}))" -lt "$((10#${new:0:2}))" ] ||
    bad_usage "chapter ${new:0:2} does not come after chapter ${old:0:2}"
stat=""
shift 2
while [ $# -gt 0 ]; do
    case "$1" in
        --stat) stat=1 ;;
        *) bad_usage "unknown argument '$1'" ;;
    esac
    shift
done

cd "$repo"
# The lesson files of each chapter after the old one, up to the new one: its folders' files,
# but for main.cpp, which is compared below.
lesson=()
for dir in chapters/[0-9][0-9]_*/; do
    folder="$(basename "$dir")"
    number=$((10#${folder:0:2}))
    [ "$number" -gt "$((10#${old:0:2}))" ] && [ "$number" -le "$((10#${new:0:2}))" ] || continue
    while read -r f; do
        [ "$f" = "chapters/$folder/main.cpp" ] || lesson+=("$f")
    done < <(find "chapters/$folder" "shaders/$folder" -type f 2>/dev/null | sort)
done

echo "chapter ${new:0:2} ($new) against chapter ${old:0:2} ($old); whitespace-only changes hidden"
first=$((10#${old:0:2} + 1))
if [ "$first" -eq "$((10#${new:0:2}))" ]; then
    span="chapter ${new:0:2}"
else
    span="chapters $(printf '%02d' "$first")-${new:0:2}"
fi
echo "new in $span:"
for f in "${lesson[@]+"${lesson[@]}"}"; do
    echo "  $f ($(wc -l <"$f") lines)"
done
echo

if [ -n "$stat" ]; then
    stat_line "chapters/$new/main.cpp" "chapters/$old/main.cpp" "chapters/$new/main.cpp"
    for f in "${lesson[@]+"${lesson[@]}"}"; do
        stat_line "$f" /dev/null "$f" " (new)"
    done
    echo "  $file_count files, +$total_added -$total_removed lines"
else
    # diff exits 1 when the files differ: that is the point, not a failure.
    # Labels without dates, so the same two chapters always print the same text.
    lesson_diff() { diff -u -w -B --label "$1" --label "$2" "$1" "$2" || [ $? -eq 1 ]; }
    for f in "${lesson[@]+"${lesson[@]}"}"; do
        lesson_diff /dev/null "$f"
    done
    lesson_diff "chapters/$old/main.cpp" "chapters/$new/main.cpp"
fi
