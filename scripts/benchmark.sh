#!/usr/bin/env bash
# Measures what SPEC's performance targets talk about, on this machine and driver:
#   - start-up: each chapter, --headless --frames 1 at 1280x720, whole process (best of 3);
#   - frame time: each chapter, --benchmark 60 at 1280x720 (median CPU frame, GPU per pass);
#   - the noise generator against its literal reference (bench_noise).
# Figures depend on the machine: compare them with each other, not across machines.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

prepare
cmake --build "$build" -j 2 >/dev/null
cd "$build/bin"

echo "== start-up: --headless --frames 1 --size 1280x720, whole process, best of 3"
for exe in ch[0-9][0-9]_*; do
    best=0
    for _ in 1 2 3; do
        start=$(date +%s%N)
        with_display "./$exe" --headless --frames 1 --size 1280x720 >/dev/null
        ms=$((($(date +%s%N) - start) / 1000000))
        if [ "$best" -eq 0 ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
    done
    printf "%-30s %5d ms (with xvfb-run's own start when there is no display)\n" "$exe" "$best"
done

echo
echo "== frame time: --benchmark 60 --size 1280x720"
for exe in ch[0-9][0-9]_*; do
    echo "-- $exe"
    with_display "./$exe" --headless --benchmark 60 --size 1280x720 | tail -n +2
done

echo
echo "== noise volume"
./bench_noise
