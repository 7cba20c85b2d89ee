#!/usr/bin/env bash
# Measures what the course's performance targets talk about, on this machine and driver, and
# makes the costs page from it (docs/performance.md):
#   - start-up: each chapter, --headless --frames 1 at 1280x720, whole process: the median
#     time, its ratio to chapter 01's in the same rounds, and the peak resident memory;
#   - frame time: each chapter (and chapter 08 with caustics.model=photons), --benchmark N at
#     1280x720, BENCHMARK_RUNS times (default 3) in rounds: the frame and each pass, in ms and
#     in the calibration unit U of the same run;
#   - the noise generator and the wave volume against their literal references (bench_noise,
#     bench_waves).
# The programs' own output goes to build/benchmark/results.txt, one block per run under a
# line "### kind key=value ...". Then scripts/performance_page.py reads that file and writes
# docs/performance.md, docs/images/performance_passes.png and performance_startup.png. To make
# the page again from the same results without measuring:
#   /usr/bin/python3 scripts/performance_page.py build/benchmark/results.txt
# Environment: BENCHMARK_FRAMES (default 120), BENCHMARK_RUNS (3), STARTUP_RUNS (11),
# SKIP_DEPS=1 (install nothing), SKIP_BUILD=1 (use what is in build/bin/).
# Figures depend on the machine and its load: compare them with each other (that is what U is
# for), not across machines.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

frames="${BENCHMARK_FRAMES:-120}"
runs="${BENCHMARK_RUNS:-3}"
size=1280x720
# The system's Python: Debian's matplotlib is installed for it, not for another python3 on PATH.
page_python=/usr/bin/python3

if [ "${SKIP_BUILD:-0}" != 1 ]; then
    prepare
    cmake --build "$build" -j 2 >/dev/null
fi
# The plots need matplotlib (Debian's python3-matplotlib); the tests do not.
if ! "$page_python" -c "import matplotlib" 2>/dev/null; then
    if [ "${SKIP_DEPS:-0}" = 1 ]; then
        echo "benchmark.sh: $page_python has no matplotlib: install python3-matplotlib" >&2
        exit 1
    fi
    bash "$repo/scripts/install-deps.sh" python3-matplotlib
fi

mkdir -p "$build/benchmark"
results="$build/benchmark/results.txt"
partial="$results.partial"  # renamed when complete: never a half-written results file
: >"$partial"
cd "$build/bin"
chapters=(ch[0-9][0-9]_*)
if [ ! -x "${chapters[0]}" ]; then
    echo "benchmark.sh: no chapter executables in $build/bin" >&2
    exit 1
fi

{
    echo "### machine"
    echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
    echo "cores=$(nproc)"
    echo "memory_kib=$(sed -n 's/^MemTotal:[[:space:]]*\([0-9]*\) kB/\1/p' /proc/meminfo)"
    echo "kernel=$(uname -sr)"
    echo "load_before=$(cut -d' ' -f1-3 /proc/loadavg)"
    echo "commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)$(
        git -C "$repo" diff --quiet HEAD -- chapters common shaders 2>/dev/null || echo +changes)"
    echo "frames=$frames"
    echo "size=$size"
} >>"$partial"

# Start-up: the chapters take turns, round after round, all on one display, so that a
# change in the machine's load hits every chapter alike; each round's times are also divided
# by chapter 01's in that round. One line per chapter, "startup" then key=value fields, e.g.
#   startup ch03_noise runs=11 median_ms=612.3 ratio_to_ch01=1.38 ratio_min=1.30 ratio_max=1.49 cpu_ms=701.2 max_rss_kib=159700 max_rss_mb=163.5
# median_ms: wall time; ratio_*: of the rounds' ratios to chapter 01; cpu_ms: user + system
# time of all the process's threads (median); max_rss: the largest of the runs (MB = 10^6
# bytes). Both from the kernel's accounting of the process (wait4). STARTUP_RUNS sets the
# number of rounds (default 11).
echo "== start-up: --headless --frames 1 --size $size, whole process, ${STARTUP_RUNS:-11} rounds"
echo "### startup" >>"$partial"
with_display python3 - "${STARTUP_RUNS:-11}" "${chapters[@]}" <<'PYTHON' | tee -a "$partial"
import os, statistics, subprocess, sys, time

rounds, chapters = int(sys.argv[1]), sorted(sys.argv[2:])
args = ["--headless", "--frames", "1", "--size", "1280x720"]
times = {c: [] for c in chapters}
cpu = {c: [] for c in chapters}
rss = {c: 0 for c in chapters}
ratios = {c: [] for c in chapters}
for _ in range(rounds):
    for c in chapters:
        start = time.perf_counter()
        child = subprocess.Popen(["./" + c] + args, stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(child.pid, 0)
        times[c].append(time.perf_counter() - start)
        code = os.waitstatus_to_exitcode(status)
        if code != 0:
            sys.exit(f"{c} failed at start-up (exit {code})")
        cpu[c].append(usage.ru_utime + usage.ru_stime)
        rss[c] = max(rss[c], usage.ru_maxrss)  # KiB on Linux
    for c in chapters:
        ratios[c].append(times[c][-1] / times[chapters[0]][-1])
for c in chapters:
    print(f"startup {c} runs={rounds} median_ms={1e3 * statistics.median(times[c]):.1f} "
          f"ratio_to_ch01={statistics.median(ratios[c]):.2f} ratio_min={min(ratios[c]):.2f} "
          f"ratio_max={max(ratios[c]):.2f} cpu_ms={1e3 * statistics.median(cpu[c]):.1f} "
          f"max_rss_kib={rss[c]} "
          f"max_rss_mb={rss[c] * 1024 / 1e6:.1f}")
PYTHON

# Frame time: every chapter as it starts, plus these variants ("chapter name settings...").
# Runs go in rounds (every chapter once, then again), like the start-up.
variants=(
    "ch08_caustics photons --set caustics.model=photons"
)
benchmark_run() {  # exe variant run [--set ...]
    local exe="$1" variant="$2" run="$3"
    shift 3
    echo "-- $exe $variant, run $run"
    echo "### frame exe=$exe variant=$variant run=$run args=$*" >>"$partial"
    with_display "./$exe" --headless --benchmark "$frames" --size "$size" "$@" |
        tee -a "$partial" | tail -n +2
}
echo
echo "== frame time: --benchmark $frames --size $size, $runs rounds"
for run in $(seq 1 "$runs"); do
    for exe in "${chapters[@]}"; do
        benchmark_run "$exe" default "$run"
        for variant in "${variants[@]}"; do
            read -r -a words <<<"$variant"
            if [ "${words[0]}" = "$exe" ] && [ -x "$exe" ]; then
                benchmark_run "$exe" "${words[1]}" "$run" "${words[@]:2}"
            fi
        done
    done
done

# The chapters in the browser, where they are built (scripts/build-web.sh) and Chromium is
# installed: the same --benchmark output, from each page with ?benchmark=N.
web_site="$repo/build-web/site"
if [ -d "$web_site" ] && command -v chromium >/dev/null 2>&1; then
    web_chapters=()
    for page in "$web_site"/ch[0-9][0-9].html; do
        [ -e "$page" ] && web_chapters+=("$(basename "$page" .html | cut -c3-4)")
    done
    echo
    echo "== in the browser: ?benchmark=$frames&size=$size, chapters ${web_chapters[*]}"
    for run in $(seq 1 "$runs"); do
        "$page_python" "$repo/scripts/web-benchmark.py" --frames "$frames" --size "$size" \
            --results "$partial" --run "$run" "${web_chapters[@]}" | grep -E "^==|^frame time"
    done
fi

echo
echo "== noise volume and wave volume"
for bench in bench_noise bench_waves; do
    echo "### bench name=$bench" >>"$partial"
    "./$bench" | tee -a "$partial"
done
{
    echo "### end"
    echo "load_after=$(cut -d' ' -f1-3 /proc/loadavg)"
} >>"$partial"
mv "$partial" "$results"

echo
echo "== the costs page"
"$page_python" "$repo/scripts/performance_page.py" "$results"
