#!/usr/bin/env python3
"""Checks that scripts/performance_page.py reads what the chapters print, and sums it right.

    check_benchmark_results.py SCRIPTS_DIR CHAPTER_EXECUTABLE

1. Hand-made results of three runs (units 10, 20 and 40 ms): the medians over the runs, the
   passes in drawing order, and the budget marks on the page, against values worked by hand.
2. One real `--benchmark` run of the chapter (320x180, a few frames): the reader finds the
   calibration, every pass row and the whole frame, and its U agree with the U the chapter
   prints, so a change of --benchmark's format fails here, not in the middle of
   scripts/benchmark.sh. Needs an OpenGL 3.3 context; never needs matplotlib.
Prints every fault and exits 1 if there is one.
"""
import re
import subprocess
import sys
import tempfile
import pathlib

sys.path.insert(0, sys.argv[1])
import performance_page as page  # noqa: E402  (from SCRIPTS_DIR)

faults = []


def expect(what, got, want, tolerance=1e-9):
    if isinstance(want, (int, float)) and isinstance(got, (int, float)):
        good = abs(got - want) <= tolerance
    else:
        good = got == want
    if not good:
        faults.append(f"{what}: got {got!r}, expected {want!r}")


def benchmark_block(exe, run, unit, passes, frame):
    """A results block as scripts/benchmark.sh writes it, with --benchmark's own layout."""
    rows = [f"### frame exe={exe} variant=default run={run} args=",
            f"benchmark: {exe[2:]}, 9 frames at 1280x720, OpenGL 4.5 (Core Profile) Mesa test",
            f"calibration: 1.00 U = {unit:.3f} ms (min {unit:.3f}, max {unit:.3f}): one pass",
            "             GPU timer query, ms      pass finished, clock, ms    units",
            "pass         min    median       max        min    median       max        U"]
    for name, ms in passes:
        rows.append(f"{name:<12} 0.100 0.200 0.300  {ms - 1:.3f} {ms:.3f} {ms + 1:.3f}  "
                    f"{ms / unit:.2f}")
    rows.append(f"whole frame  {frame - 1:.3f} {frame:.3f} {frame + 1:.3f}  {frame / unit:.2f}")
    return "\n".join(rows)


def check_hand_made():
    # ch02: frames 30/10, 50/20, 100/40 = 3.0, 2.5, 2.5 U; scene 15/10, 30/20, 100/40 = 1.5,
    # 1.5, 2.5 U; water 0.5 U in each; ui only in run 1, printed first: 2/10 = 0.2 U.
    # ch03: one run, 64 ms at 20 ms = 3.2 U, over its 3.0 U budget.
    text = "\n".join([
        "### machine", "cpu=Test CPU", "cores=2", "frames=9", "size=1280x720",
        benchmark_block("ch02_reflection_refraction", 1, 10, [("ui", 2), ("scene", 15),
                                                             ("water", 5)], 30),
        benchmark_block("ch02_reflection_refraction", 2, 20, [("scene", 30), ("water", 10)], 50),
        benchmark_block("ch02_reflection_refraction", 3, 40, [("scene", 100), ("water", 20)], 100),
        benchmark_block("ch03_noise", 1, 20, [("scene", 40)], 64),
        "### startup",
        "startup ch02_reflection_refraction runs=3 median_ms=400.0 ratio_to_ch01=1.20 "
        "ratio_min=1.10 ratio_max=1.30 cpu_ms=300.0 max_rss_kib=100000 max_rss_mb=102.4",
        "startup ch03_noise runs=3 median_ms=1200.0 ratio_to_ch01=1.60 "
        "ratio_min=1.50 ratio_max=1.70 cpu_ms=900.0 max_rss_kib=200000 max_rss_mb=204.8",
        # The browser's run of chapter 02 (scripts/web-benchmark.py): 90 ms at 15 ms = 6.0 U,
        # 2.4 times the desktop's 2.5 U.
        benchmark_block("ch02_reflection_refraction", 1, 15, [("scene", 30)], 90).replace(
            "### frame exe=ch02_reflection_refraction variant=default run=1 args=",
            "### web exe=ch02_reflection_refraction backend=mesa run=1"),
        "### bench name=bench_noise",
        "max |fast - ref|: 1.79e-07",
        "speedup: 49.0x (reference 2.940 s, fast 60.00 ms, 256^3, zoom 32)",
        "### end", "load_after=1.0 1.0 1.0", ""])
    results = page.read_results(text)
    summary = page.summarise(results)
    two = summary["02"]
    expect("02 runs", two["runs"], 3)
    expect("02 frame U (median of 3.0, 2.5, 2.5)", two["frame_u"], 2.5)
    expect("02 frame U smallest", two["frame_u_min"], 2.5)
    expect("02 frame U largest", two["frame_u_max"], 3.0)
    expect("02 frame ms (median of 30, 50, 100)", two["frame_ms"], 50.0)
    expect("02 fps", two["fps"], 20.0)
    expect("02 unit ms", two["unit_ms"], 20.0)
    expect("02 scene U (median of 1.5, 1.5, 2.5)", two["passes_u"]["scene"], 1.5)
    expect("02 water U", two["passes_u"]["water"], 0.5)
    expect("02 ui U (one run)", two["passes_u"]["ui"], 0.2)
    expect("pass order (drawing order, not printing order)", page.pass_names(summary),
           ["scene", "water", "ui"])
    expect("03 frame U", summary["03"]["frame_u"], 3.2)
    expect("02 over budget", page.over_budget("02", two["frame_u"]), False)
    expect("03 over budget", page.over_budget("03", summary["03"]["frame_u"]), True)
    expect("noise speedup", results["benches"]["bench_noise"]["speedup"], 49.0)
    expect("load after", results["machine"]["load_after"], "1.0 1.0 1.0")
    with tempfile.TemporaryDirectory() as repo:
        text = page.page(results, summary, pathlib.Path(repo))
    marks = {
        "03's frame over 3.0 U": "**3.20**" + page.MISS,
        "03's start-up over 1 s": "**1200**" + page.MISS,
        "03's ratio over 1.5": "**1.60**" + page.MISS,
        "03's memory over 200 MB": "**205**" + page.MISS,
        "the noise speedup under 50x": "**49.0×**" + page.MISS,
    }
    for what, marked in marks.items():
        if marked not in text:
            faults.append(f"the page does not mark {what} ({marked})")
    if "**2.50**" in text or "**400**" in text or "**102**" in text:
        faults.append("the page marks a figure of chapter 02 that meets its target")
    expect("02 in the browser, runs", len(results["web"]["ch02_reflection_refraction"]["runs"]),
           1)
    if "| 90.0 | 6.00 | 15.00 | 2.50 | 2.40 |" not in text:
        faults.append("the page's browser table does not give 02 as 90.0 ms, 6.00 U, 1 U = "
                      "15.00 ms, desktop 2.50 U, 2.40 times")
    if "| Test CPU |" not in text:
        faults.append("the page does not name the machine's CPU")


def check_real_run(exe):
    run = subprocess.run([exe, "--headless", "--size", "320x180", "--benchmark", "5"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        faults.append(f"{exe} --benchmark failed: {run.stderr.strip()}")
        return
    lines = run.stdout.splitlines()
    try:
        parsed = page.parse_benchmark(lines, exe)
    except page.ResultsError as error:
        faults.append(str(error))
        return
    printed = {}  # pass -> the U the chapter printed (its last column)
    for line in lines:
        match = page.PASS_ROW.match(line)
        if match:
            printed[match.group(1)] = float(match.group(8))
    expect("passes read", list(parsed["passes"]), list(printed))
    if not printed:
        faults.append("no pass rows in the chapter's output")
    # The same quotient from three-decimal milliseconds: within rounding of the printed U.
    for name, ms in parsed["passes"].items():
        expect(f"{name} in U", ms / parsed["unit_ms"], printed[name],
               0.006 + 0.01 * printed[name])
    frame = re.search(r"frame time: median [0-9.]+ ms = ([0-9.]+) U", run.stdout)
    if not frame:
        faults.append("no 'frame time:' line")
    else:
        want = float(frame.group(1))
        expect("whole frame in U", parsed["frame_ms"] / parsed["unit_ms"], want,
               0.006 + 0.01 * want)
    if not parsed["gl"].startswith("OpenGL"):
        faults.append(f"the GL line reads '{parsed['gl']}'")


def main():
    check_hand_made()
    check_real_run(sys.argv[2])
    for fault in faults:
        print(fault, file=sys.stderr)
    if faults:
        print(f"check_benchmark_results: {len(faults)} fault(s)", file=sys.stderr)
        return 1
    print("check_benchmark_results: the hand-made medians and marks, and a real run, read right")
    return 0


if __name__ == "__main__":
    sys.exit(main())
