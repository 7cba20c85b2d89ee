#!/usr/bin/env python3
"""The costs page, docs/performance.md, and its plots, from scripts/benchmark.sh's results.

    performance_page.py RESULTS [--repo REPO]

RESULTS is build/benchmark/results.txt: the programs' own output, one block per run, each under
a line "### kind key=value ..." (kinds: machine, startup, frame, bench, end). Writes
  REPO/docs/performance.md                       the page (every number on it from RESULTS),
  REPO/docs/images/performance_passes.png        each chapter's passes in U, stacked,
  REPO/docs/images/performance_startup.png       start-up against chapter 01's, resident memory,
  RESULTS with the suffix .json                  the medians the page shows, for other tools.
The plots need matplotlib (Debian's python3-matplotlib, for /usr/bin/python3); reading the
results does not, so tests can import this file without it.
"""
import argparse
import json
import os
import pathlib
import re
import statistics
import sys
import textwrap

# Frame budgets in U at 1280x720, by label ("NN" or "NN variant"), and where they come from.
FRAME_BUDGETS = {
    "02": (2.7, "the course's budget"),
    "03": (3.0, "the course's budget, with the panels on"),
    "08": (4.0, "the course's budget, the complete scene"),
    "08 photons": (5.0, "the photons within 1.0 U of the bands"),
}
STARTUP_MAX_MS = 1000.0     # the whole process under 1 s
STARTUP_MAX_RATIO = 1.5     # within 1.5x chapter 01's in the same run
RESIDENT_MAX_MB = 200.0     # resident memory <= 200 MB
NOISE_MIN_SPEEDUP = 50.0    # the generator >= 50x the literal reference in the same run
NOISE_MAX_DIFFERENCE = 1e-5  # values within 1e-5 of the reference

# The passes from the bottom of a bar up, in the order a frame draws them; a pass not named
# here goes on top, in the order the chapters print it.
PASS_ORDER = ["caustics", "reflection", "refraction", "scene", "water", "sky", "insets",
              "panels", "ui"]
PASS_COLOURS = {
    "caustics": "#e6b800", "reflection": "#4c72b0", "refraction": "#64b5cd",
    "scene": "#55a868", "water": "#1f3d7a", "sky": "#a6cee3", "insets": "#8172b2",
    "panels": "#da8bc3", "ui": "#8c8c8c",
}
OTHER_COLOURS = ["#c44e52", "#937860", "#ccb974", "#dd8452"]

MISS = " ✗"  # after a bold figure that misses its target


class ResultsError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Reading the results


def fields(text):
    """key=value words of a header line; the value of "args=" is the rest of the line."""
    out = {}
    rest = text
    while rest:
        match = re.match(r"\s*(\w+)=", rest)
        if not match:
            break
        key = match.group(1)
        rest = rest[match.end():]
        if key == "args":
            out[key] = rest.strip()
            break
        value, _, rest = rest.partition(" ")
        out[key] = value
    return out


def blocks(text):
    """(kind, header fields, body lines) for each "### " block of the results."""
    out = []
    for line in text.splitlines():
        if line.startswith("### "):
            kind, _, rest = line[4:].partition(" ")
            out.append((kind, fields(rest), []))
        elif out:
            out[-1][2].append(line)
    return out


NUMBER = r"(-?[0-9]+(?:\.[0-9]+)?)"
PASS_ROW = re.compile(r"^(\S+)" + (r"\s+" + NUMBER) * 7 + r"\s*$")
FRAME_ROW = re.compile(r"^whole frame" + (r"\s+" + NUMBER) * 4 + r"\s*$")
CALIBRATION = re.compile(r"^calibration: 1\.00 U = " + NUMBER + r" ms \(min " + NUMBER +
                         r", max " + NUMBER + r"\)")
HEADER = re.compile(r"^benchmark: ([^,]+), (\d+) frames at (\d+)x(\d+), (.*)$")


# scripts/web-benchmark.py's --gpu, as the page names it.
WEB_BACKENDS = {"mesa": "OpenGL, that is Mesa's llvmpipe (the desktop's rasteriser)",
                "swiftshader": "SwiftShader, Chromium's own CPU rasteriser"}


def parse_benchmark(lines, where="--benchmark output"):
    """One chapter's --benchmark output (common/app/app.cpp, printBenchmark) as a dict:
    gl, unit_ms (the calibration pass's median), unit_min_ms, unit_max_ms, passes (name -> the
    clock median in ms, in the order printed), frame_ms (the whole frame's median)."""
    run = {"passes": {}}
    for line in lines:
        if match := HEADER.match(line):
            run["id"], run["gl"] = match.group(1), match.group(5)
        elif match := CALIBRATION.match(line):
            run["unit_ms"], run["unit_min_ms"], run["unit_max_ms"] = map(float, match.groups())
        elif match := FRAME_ROW.match(line):
            run["frame_ms"] = float(match.group(2))
        elif match := PASS_ROW.match(line):
            run["passes"][match.group(1)] = float(match.group(6))  # the clock's median
    for key in ("gl", "unit_ms", "frame_ms"):
        if key not in run:
            raise ResultsError(f"{where}: no {key.replace('_', ' ')} line "
                               "(has --benchmark's output changed?)")
    if not run["passes"]:
        raise ResultsError(f"{where}: no pass rows")
    if run["unit_ms"] <= 0:
        raise ResultsError(f"{where}: calibration of {run['unit_ms']} ms")
    return run


def parse_bench(lines):
    """bench_noise's or bench_waves's last line ("speedup: ...") and largest difference."""
    out = {"output": [line for line in lines if line.strip()]}
    for line in lines:
        if match := re.match(r"^speedup: " + NUMBER + r"x \(reference " + NUMBER + r" s, fast " +
                             NUMBER + r" ms", line):
            out["speedup"] = float(match.group(1))
            out["reference_s"] = float(match.group(2))
            out["fast_ms"] = float(match.group(3))
        elif match := re.match(r"^max \|fast - ref\|:\s*(\S+)", line):
            out["max_difference"] = float(match.group(1))
    if "speedup" not in out:
        raise ResultsError("a benchmark's output has no 'speedup:' line")
    return out


def label_of(exe, variant):
    """"08" for ch08_caustics, "08 photons" for its variant."""
    number = exe[2:4]
    return number if variant in ("", "default") else f"{number} {variant}"


def read_results(text):
    """The results file as a dict: machine, startup (exe -> fields), frames (label -> dict with
    exe, variant, args, runs), benches (name -> dict)."""
    results = {"machine": {}, "startup": {}, "frames": {}, "benches": {}, "web": {}}
    for kind, head, body in blocks(text):
        if kind in ("machine", "end"):  # "end": the load average after the measurements
            for line in body:
                key, sep, value = line.partition("=")
                if sep:
                    results["machine"][key.strip()] = value.strip()
        elif kind == "startup":
            for line in body:
                words = line.split()
                if len(words) > 2 and words[0] == "startup":
                    results["startup"][words[1]] = {
                        k: float(v) for k, v in fields(" ".join(words[2:])).items()}
        elif kind == "frame":
            exe, variant = head.get("exe", "?"), head.get("variant", "default")
            label = label_of(exe, variant)
            entry = results["frames"].setdefault(
                label, {"exe": exe, "variant": variant, "args": head.get("args", ""), "runs": []})
            entry["runs"].append(parse_benchmark(body, f"{exe} {variant} run {head.get('run')}"))
        elif kind == "bench":
            results["benches"][head.get("name", "?")] = parse_bench(body)
        elif kind == "web":  # scripts/web-benchmark.py: the same output, from the browser
            exe = head.get("exe", "?")
            entry = results["web"].setdefault(exe, {"backend": head.get("backend", "?"),
                                                    "runs": []})
            entry["runs"].append(parse_benchmark(body, f"{exe} in the browser"))
    if not results["frames"]:
        raise ResultsError("no frame measurements in the results")
    return results


def summarise(results):
    """Per label the medians over the runs: unit_ms, frame_ms, frame_u (and its smallest and
    largest run), fps, passes_u (pass name -> U, in the order the chapter prints them)."""
    summary = {}
    for label, entry in sorted(results["frames"].items()):
        runs = entry["runs"]
        frame_u = [run["frame_ms"] / run["unit_ms"] for run in runs]
        names = []
        for run in runs:
            names += [name for name in run["passes"] if name not in names]
        passes_u = {}
        for name in names:
            values = [run["passes"][name] / run["unit_ms"] for run in runs if name in run["passes"]]
            passes_u[name] = statistics.median(values)
        frame_ms = statistics.median(run["frame_ms"] for run in runs)
        summary[label] = {
            "exe": entry["exe"], "variant": entry["variant"], "args": entry["args"],
            "runs": len(runs),
            "unit_ms": statistics.median(run["unit_ms"] for run in runs),
            "unit_ms_runs": [run["unit_ms"] for run in runs],
            "frame_ms": frame_ms,
            "frame_u": statistics.median(frame_u),
            "frame_u_min": min(frame_u), "frame_u_max": max(frame_u),
            "fps": 1000.0 / frame_ms if frame_ms > 0 else 0.0,
            "passes_u": passes_u,
        }
    return summary


def pass_names(summary):
    """Every pass any chapter has, bottom of the bar first."""
    seen = []
    for entry in summary.values():
        seen += [name for name in entry["passes_u"] if name not in seen]
    known = [name for name in PASS_ORDER if name in seen]
    return known + [name for name in seen if name not in PASS_ORDER]


def over_budget(label, frame_u):
    budget = FRAME_BUDGETS.get(label)
    return budget is not None and frame_u > budget[0]


# ---------------------------------------------------------------------------------------------
# The plots


def plot_passes(summary, size, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = list(summary)
    names = pass_names(summary)
    colours = {}
    for name in names:
        colours[name] = PASS_COLOURS.get(name) or OTHER_COLOURS[len(colours) % len(OTHER_COLOURS)]
    fig, ax = plt.subplots(figsize=(10, 5.6), dpi=100)
    xs = range(len(labels))
    bottoms = [0.0] * len(labels)
    for name in names:
        heights = [summary[label]["passes_u"].get(name, 0.0) for label in labels]
        ax.bar(xs, heights, 0.62, bottom=bottoms, color=colours[name], label=name,
               edgecolor="white", linewidth=0.5)
        bottoms = [b + h for b, h in zip(bottoms, heights)]
    frame = [summary[label]["frame_u"] for label in labels]
    low = [summary[label]["frame_u"] - summary[label]["frame_u_min"] for label in labels]
    high = [summary[label]["frame_u_max"] - summary[label]["frame_u"] for label in labels]
    ax.errorbar(xs, frame, yerr=[low, high], fmt="D", color="black", markersize=6, capsize=4,
                label="whole frame (runs' range)", zorder=5)
    for x, label in zip(xs, labels):
        value = summary[label]["frame_u"]
        ax.annotate(f"{value:.2f}", (x, summary[label]["frame_u_max"]), xytext=(0, 6),
                    textcoords="offset points", ha="center", fontsize=9,
                    color="#b00000" if over_budget(label, value) else "black")
        if label in FRAME_BUDGETS:
            budget = FRAME_BUDGETS[label][0]
            # Just wider than the bar, its figure in the gap beside it.
            ax.hlines(budget, x - 0.36, x + 0.36, colors="#d62728", linestyles="dashed",
                      linewidth=2, zorder=6)
            ax.annotate(f"≤ {budget:.1f}", (x + 0.36, budget), xytext=(1, 0),
                        textcoords="offset points", fontsize=7.5, color="#d62728",
                        va="center", zorder=7,
                        bbox={"boxstyle": "square,pad=0.1", "facecolor": "white",
                              "edgecolor": "none", "alpha": 0.85})
    ax.plot([], [], color="#d62728", linestyle="dashed", linewidth=2, label="budget")
    ax.set_xticks(list(xs))
    ax.set_xticklabels([label.replace(" ", "\n") for label in labels])
    ax.set_xlabel("chapter")
    ax.set_ylabel("U (one full-screen lit texture pass)")
    top = max(max(bottoms), max(s["frame_u_max"] for s in summary.values()),
              max(b for b, _ in FRAME_BUDGETS.values()))
    ax.set_ylim(0, top * 1.12)
    ax.set_title(f"What each pass costs at {size.replace('x', '×')}, in U (median of "
                 f"{max(s['runs'] for s in summary.values())} runs)")
    ax.grid(axis="y", alpha=0.3)
    ax.set_axisbelow(True)
    handles, texts = ax.get_legend_handles_labels()
    ax.legend(handles[::-1], texts[::-1], loc="upper left", bbox_to_anchor=(1.01, 1.0),
              frameon=False, fontsize=9)
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def plot_startup(startup, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    exes = sorted(startup)
    labels = [exe[2:4] for exe in exes]
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.0), dpi=100)
    ratio = [startup[e]["ratio_to_ch01"] for e in exes]
    low = [startup[e]["ratio_to_ch01"] - startup[e]["ratio_min"] for e in exes]
    high = [startup[e]["ratio_max"] - startup[e]["ratio_to_ch01"] for e in exes]
    left.bar(labels, ratio, 0.62, yerr=[low, high], capsize=4,
             color=["#c44e52" if r > STARTUP_MAX_RATIO else "#4c72b0" for r in ratio])
    left.axhline(STARTUP_MAX_RATIO, color="#d62728", linestyle="dashed", linewidth=2)
    left.annotate(f"target ≤ {STARTUP_MAX_RATIO:g}×", (0.01, STARTUP_MAX_RATIO),
                  xycoords=("axes fraction", "data"), xytext=(0, 4), textcoords="offset points",
                  fontsize=9, color="#d62728")
    first = startup[exes[0]]["median_ms"]
    left.set_title(f"start-up ÷ chapter {labels[0]}'s ({first:.0f} ms); whiskers: rounds' range",
                   fontsize=11)
    left.set_xlabel("chapter")
    left.set_ylabel("× chapter 01")
    left.set_ylim(0, max(max(startup[e]["ratio_max"] for e in exes), STARTUP_MAX_RATIO) * 1.15)
    rss = [startup[e]["max_rss_mb"] for e in exes]
    right.bar(labels, rss, 0.62,
              color=["#c44e52" if r > RESIDENT_MAX_MB else "#55a868" for r in rss])
    right.axhline(RESIDENT_MAX_MB, color="#d62728", linestyle="dashed", linewidth=2)
    right.annotate(f"target ≤ {RESIDENT_MAX_MB:g} MB", (0.01, RESIDENT_MAX_MB),
                   xycoords=("axes fraction", "data"), xytext=(0, 4), textcoords="offset points",
                   fontsize=9, color="#d62728")
    right.set_title("peak resident memory")
    right.set_xlabel("chapter")
    right.set_ylabel("MB")
    right.set_ylim(0, max(max(rss), RESIDENT_MAX_MB) * 1.15)
    for ax in (left, right):
        ax.grid(axis="y", alpha=0.3)
        ax.set_axisbelow(True)
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def save(fig, path):
    temporary = path.with_name(path.name + ".tmp.png")
    fig.savefig(temporary, metadata={"Software": None})
    os.replace(temporary, path)


# ---------------------------------------------------------------------------------------------
# The page


def mark(text, missed):
    return f"**{text}**{MISS}" if missed else text


def chapter_cell(exe, variant, args, repo):
    page = exe[2:] + ".md"
    name = f"[`{exe}`]({page})" if (repo / "docs" / page).exists() else f"`{exe}`"
    return name if variant in ("", "default") else f"{name} {variant} (`{args}`)"


def table(head, rows):
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def frame_section(results, summary, repo):
    names = pass_names(summary)
    frames = results["machine"].get("frames", "?")
    size = results["machine"].get("size", "?")
    runs = max(entry["runs"] for entry in summary.values())
    units = [u for entry in summary.values() for u in entry["unit_ms_runs"]]
    out = ["## Frame time", ""]
    out.append(
        f"Each chapter as it starts (its default view and parameters), `--headless --benchmark "
        f"{frames} --size {size}`, {runs} run{'s' if runs != 1 else ''} taking turns with the "
        "other chapters. A pass's "
        "cost is the median, over the frames, of the clock around it with the GPU finished "
        "before and after it (on llvmpipe the timer queries cannot separate passes that share a "
        "framebuffer), divided by the calibration pass of the same run; each figure here is the "
        "median of the runs. The whole frame is timed in the other frames, where the passes are "
        "not finished one by one and overlap as usual, so the bar (the sum of the finished "
        "passes) and the marker (the whole frame) need not agree: each finish costs a little, "
        "and the frame also pays for what lies between the passes.")
    out.append("")
    out.append("![each chapter's passes in U, stacked, with the whole frame and the "
               "budgets](images/performance_passes.png)")
    out.append("")
    rows = []
    for label, entry in summary.items():
        budget = FRAME_BUDGETS.get(label)
        missed = over_budget(label, entry["frame_u"])
        rows.append([
            chapter_cell(entry["exe"], entry["variant"], entry["args"], repo),
            f"{entry['frame_ms']:.1f}",
            mark(f"{entry['frame_u']:.2f}", missed),
            f"{entry['frame_u_min']:.2f}–{entry['frame_u_max']:.2f}",
            f"{entry['fps']:.0f}",
            f"{entry['unit_ms']:.2f}",
            f"≤ {budget[0]:.1f} ({budget[1]})" if budget else "—",
        ])
    out.append(table(["chapter", "frame, ms", "frame, U", "U, runs' range", "fps", "1 U, ms",
                      "budget, U"], rows))
    out.append("")
    out.append(f"The unit itself was {min(units):.2f} to {max(units):.2f} ms across the runs: the "
               "milliseconds move with the machine's load, the ratios much less.")
    out.append("")
    out.append("Each pass, in U (median of the runs; — where the chapter has no such pass):")
    out.append("")
    rows = []
    for label, entry in summary.items():
        cells = [chapter_cell(entry["exe"], entry["variant"], entry["args"], repo)]
        for name in names:
            value = entry["passes_u"].get(name)
            cells.append("—" if value is None else f"{value:.2f}")
        cells.append(f"{sum(entry['passes_u'].values()):.2f}")
        cells.append(mark(f"{entry['frame_u']:.2f}", over_budget(label, entry["frame_u"])))
        rows.append(cells)
    out.append(table(["chapter"] + names + ["sum of passes", "whole frame"], rows))
    out.append("")
    missed = [label for label, entry in summary.items() if over_budget(label, entry["frame_u"])]
    met = [label for label in FRAME_BUDGETS if label in summary and label not in missed]
    if missed:
        out.append("Over budget in this run: " + ", ".join(
            f"{label} ({summary[label]['frame_u']:.2f} U against {FRAME_BUDGETS[label][0]:.1f})"
            for label in missed) + ".")
    if met:
        out.append(("Within budget: " if missed else "Every budget is met: ") + ", ".join(
            f"{label} ({summary[label]['frame_u']:.2f} U, ≤ {FRAME_BUDGETS[label][0]:.1f})"
            for label in met) + ".")
    absent = [label for label in FRAME_BUDGETS if label not in summary]
    if absent:
        out.append("Not measured: " + ", ".join(absent) + ".")
    return out


def web_section(results, summary, repo):
    """The chapters in the browser (scripts/web-benchmark.py) beside the desktop's figures."""
    web = results["web"]
    if not web:
        return []
    backend = next(iter(web.values()))["backend"]
    out = ["## In the browser", ""]
    out.append(
        "The same chapters built for WebGL2 (`scripts/build-web.sh`) and run in headless Chromium "
        "with `?benchmark=N` (`scripts/web-benchmark.py`, on the real clock), which prints what "
        "`--benchmark` prints, the calibration pass included, measured in the browser. Chromium "
        f"draws WebGL2 through ANGLE, here on {WEB_BACKENDS.get(backend, backend)}. The browser "
        "has no timer queries, and its finish() returns before the GPU is done, so each pass is "
        "timed to a one-pixel read, which waits for it.")
    out.append("")
    rows = []
    for exe, entry in sorted(web.items()):
        frame_ms = statistics.median(r["frame_ms"] for r in entry["runs"])
        unit_ms = statistics.median(r["unit_ms"] for r in entry["runs"])
        frame_u = statistics.median(r["frame_ms"] / r["unit_ms"] for r in entry["runs"])
        desktop = summary.get(label_of(exe, "default"))
        rows.append([
            chapter_cell(exe, "default", "", repo), f"{frame_ms:.1f}", f"{frame_u:.2f}",
            f"{unit_ms:.2f}", f"{desktop['frame_u']:.2f}" if desktop else "—",
            f"{frame_u / desktop['frame_u']:.2f}" if desktop else "—"])
    out.append(table(["chapter", "frame, ms", "frame, U", "1 U, ms", "desktop, U",
                      "browser ÷ desktop"], rows))
    out.append("")
    out.append(
        "Both columns are in their own run's unit, so the ratio says what the browser adds to a "
        "frame beyond what the same pixels cost there: the page's own copy of each frame to the "
        "canvas (WebGL2 cannot encode the canvas to sRGB, so the frame is copied by a draw that "
        "encodes it), the compositor, and ANGLE's translation of each call. On a machine with a "
        "GPU the unit shrinks by one or two orders of magnitude and the browser's share of a "
        "frame, mostly CPU work per call, weighs more in U, though far less in milliseconds.")
    out.append("")
    return out


def startup_section(results, repo):
    startup = results["startup"]
    out = ["## Start-up and memory", ""]
    if not startup:
        return out + ["Not measured in this run.", ""]
    runs = int(max(entry["runs"] for entry in startup.values()))
    out.append(
        f"Each chapter's whole process, `--headless --frames 1 --size 1280x720` (under xvfb-run), "
        f"{runs} round{'s' if runs != 1 else ''} in which every chapter runs once, in turn, "
        "so that the machine's load "
        "hits them alike; the time is the median wall time, the ratio the median of the rounds' "
        "ratios to chapter 01 in the same round, the resident memory the largest of the runs "
        "(MB = 10^6 bytes), CPU time user + system of all threads. The course's targets: under "
        f"{STARTUP_MAX_MS / 1000:g} s, within {STARTUP_MAX_RATIO:g}× chapter 01's, at most "
        f"{RESIDENT_MAX_MB:g} MB.")
    out.append("")
    out.append("![start-up as a ratio to chapter 01, and peak resident memory, against the "
               "targets](images/performance_startup.png)")
    out.append("")
    rows = []
    for exe in sorted(startup):
        entry = startup[exe]
        rows.append([
            chapter_cell(exe, "default", "", repo),
            mark(f"{entry['median_ms']:.0f}", entry["median_ms"] > STARTUP_MAX_MS),
            mark(f"{entry['ratio_to_ch01']:.2f}", entry["ratio_to_ch01"] > STARTUP_MAX_RATIO),
            f"{entry['ratio_min']:.2f}–{entry['ratio_max']:.2f}",
            f"{entry['cpu_ms']:.0f}",
            mark(f"{entry['max_rss_mb']:.0f}", entry["max_rss_mb"] > RESIDENT_MAX_MB),
        ])
    out.append(table(["chapter", "start-up, ms", "× chapter 01", "rounds' range", "CPU, ms",
                      "resident, MB"], rows))
    out.append("")
    out.append(
        "Where the time goes (`perf record --call-graph dwarf` of a start-up): the window and "
        "the OpenGL context, which chapter 01 pays too, are the largest part; beyond them, the "
        "first touch of the driver's new textures and framebuffers (page faults: a 256³ volume "
        "of halves is 32 MiB), compiling the shaders, and the noise and wave volumes. What "
        "keeps the start-up of chapters 03–08 down:")
    out.append("")
    out.append(
        "- the tiles' mip chains are made on the CPU (`halveImage`): `glGenerateMipmap` first "
        "compiles a shader on llvmpipe, which its shader cache does not keep;")
    out.append(
        "- the sky's six faces are made on other threads while the window opens "
        "(`PoolWater::declare`);")
    out.append(
        "- the scene's shader variants are compiled when first drawn, not also beforehand with "
        "the defines a chapter replaces in its first frame.")
    out.append("")
    return out


def bench_section(results):
    benches = results["benches"]
    out = ["## The noise and wave volumes", ""]
    if not benches:
        return out + ["Not measured in this run.", ""]
    out.append(
        "`build/bin/bench_noise` times chapter 03's generator (256³, zoom 32) against the literal "
        "one-call-per-texel reference in the same run; its headline is what a chapter pays in a "
        "fresh process (allocation and first touch included). `build/bin/bench_waves` does the "
        "same for chapter 04's wave volume. The course's targets (noise only): at least "
        f"{NOISE_MIN_SPEEDUP:g}× the reference, values within 10⁻⁵ of it.")
    out.append("")
    rows = []
    for name in sorted(benches):
        bench = benches[name]
        noise = name == "bench_noise"
        difference = bench.get("max_difference")
        rows.append([
            f"`{name}`",
            f"{bench['fast_ms']:.1f}",
            f"{bench['reference_s']:.2f}",
            mark(f"{bench['speedup']:.1f}×", noise and bench["speedup"] < NOISE_MIN_SPEEDUP),
            "—" if difference is None else
            mark(f"{difference:.2g}", noise and difference > NOISE_MAX_DIFFERENCE),
            f"≥ {NOISE_MIN_SPEEDUP:g}×, ≤ 1e-5" if noise else "—",
        ])
    out.append(table(["benchmark", "fast, ms", "reference, s", "speedup", "max difference",
                      "target"], rows))
    out.append("")
    for name in sorted(benches):
        out += [f"`{name}` printed:", "", "```"] + benches[name]["output"] + ["```", ""]
    return out


def machine_section(results, summary):
    machine = results["machine"]
    gl = sorted({run["gl"] for entry in results["frames"].values() for run in entry["runs"]})
    memory = machine.get("memory_kib")
    rows = [
        ["CPU", machine.get("cpu", "?")],
        ["cores", machine.get("cores", "?")],
        ["memory", f"{int(memory) / 1024 / 1024:.1f} GiB" if memory else "?"],
        ["OpenGL", "; ".join(gl)],
        ["system", machine.get("kernel", "?")],
        ["measured", machine.get("date", "?")],
        ["code", f"commit {machine.get('commit', '?')}"],
        ["load average (1, 5, 15 min)", f"{machine.get('load_before', '?')} before, "
                                        f"{machine.get('load_after', '?')} after"],
    ]
    return ["## The machine", "", table(["", ""], rows), "",
            "A load average above the number of cores means other work shared the machine "
            "while it was measured: the milliseconds suffer, the ratios much less.", ""]


def design_section():
    """What the figures above depend on that is not in the lessons: how the noise generator is
    made fast, and what of this machine shows in the figures. Prose only: the numbers are in the
    measured sections."""
    return [
        "## The noise generator's fast path",
        "",
        "Chapter 03's lesson, `chapters/03_noise/noise.cpp`, computes the four stages as "
        "`docs/03_noise.md` defines them, and is too slow to run at every start-up (with the "
        "random stage stored as a 64 MiB float volume). The chapters make the volume with a fast "
        "path in separate files, which `tests/unit/test_fast_noise.cpp` proves equal to the "
        "lesson and to the literal reference within 10⁻⁶:",
        "",
        "- `fast_noise.cpp` keeps the random stage as the generator's state at the start of each "
        "z slice (640 KiB for 256³) and draws a lattice plane again where it is read. The "
        "turbulence of one slice shares its work between texels: per level, one blend along z "
        "and one along y, then all levels along x in one coarse-to-fine pass.",
        "- `noise_threads.cpp` makes the volume in slabs of 4 slices. Worker threads fill a ring "
        "of threads + 1 slabs; the calling thread uploads them in order and makes one itself "
        "while it waits. The GPU texture is the only whole copy of the volume.",
        "- `half_float.cpp` converts to halves in a loop the compiler vectorises.",
        "",
        "## What of this machine shows in the figures",
        "",
        "- The driver is Mesa's llvmpipe: the GPU is the CPU, so every pass competes with the "
        "program's own threads and with anything else on the machine. Overdraw (a pixel shaded "
        "several times) costs in proportion; texture lookups cost more than on a GPU, so a "
        "shadow-map lookup or an anti-aliasing pass weighs more in U than it would there.",
        "- The machine is a virtual machine where first touching memory is expensive (tens of "
        "microseconds per 4 KiB page). A fresh float volume of 256³ costs more to allocate than "
        "to compute, which is why the fast path draws the lattice again rather than keeping a "
        "copy, and why `glTexImage3D` (which zero-fills the texture on the calling thread) is a "
        "large part of chapter 03's start-up.",
        "- llvmpipe shades pixels in lockstep and runs both sides of a branch that differs "
        "between pixels, and often of one that does not. So a choice made once for a whole pass "
        "is compiled in as a define rather than tested per pixel: chapter 08's sun shadows, for "
        "instance, compile their under-water case only into the passes that can draw a point "
        "under the water (`shaders/08_caustics/sun_shadows.glsl`), which took 1.5 U off the "
        "complete scene's main pass from above.",
        "- The edge smoothing (`antialias`, page 01) costs more in U here than on a GPU: about "
        "2.4 U of every chapter's frame at 1280×720, which is why chapters 02 and 03 miss their "
        "budgets on this driver (chapter 08 misses by more: its shadows, photons and passes are "
        "also over). Of those 2.4 U in chapter 02, measured by leaving each step out: the copy "
        "of the frame's bytes "
        "0.6, the search for edges (five fetches at every pixel) 0.9, the smoothing of the "
        "marked pixels 0.7, the clear of the stencil 0.06.",
        "- The water's passes cost by the pixels the pool covers. Since the `above` view came "
        "closer, so that the pool fills the frame, chapter 08's water and refraction passes take "
        "3.2 U together, about 1 U more than from the farther view before (2.3 U), because more "
        "of the frame is water.",
        "- With other work on the two cores, the noise generator's two threads share them while "
        "the single-threaded reference hardly suffers: its speed-up then falls. The start-up "
        "ratios move by a tenth between rounds on a loaded machine.",
        "",
    ]


def page(results, summary, repo):
    units = [u for entry in summary.values() for u in entry["unit_ms_runs"]]
    lines = [
        "# What the chapters cost",
        "",
        "<!-- Written by scripts/benchmark.sh (scripts/performance_page.py) from its measurements:",
        "     do not edit by hand, run the script again. -->",
        "",
        "Every chapter measured on one machine in one session: the frame and each of its passes, "
        "the start-up and the memory, and the noise and wave generators. Each chapter's own page "
        "explains what its passes cost and why; this page puts them side by side. Figures that "
        f"miss their target are in bold with{MISS}.",
        "",
        "## The unit U, and why ratios",
        "",
        "The course's frame budgets are not in milliseconds but in calibration units U: one full-screen "
        "pass whose fragment shader takes one bilinear fetch from an RGBA8 texture of the frame's "
        "size and lights it with a diffuse and a Blinn-Phong term, the kind of work a chapter "
        "does for each pixel. Every `--benchmark` run times that pass first, in the same process, "
        "and prints every pass and the whole frame also in U (\"1.00 U = x ms\"). Absolute times "
        "differ several-fold between machines of the same kind and by a third from run to run on "
        "one machine; a chapter's frame divided by the unit "
        "moves much less, because both suffer the same load. So a budget of 4.0 U means a frame "
        "that costs four screens of lit texturing: 60 frames per second or better wherever the "
        f"unit costs 4.1 ms or less. In this session 1 U was {min(units):.2f} to "
        f"{max(units):.2f} ms.",
        "",
    ]
    lines += machine_section(results, summary)
    lines += frame_section(results, summary, repo)
    lines.append("")
    lines += web_section(results, summary, repo)
    lines += startup_section(results, repo)
    lines += bench_section(results)
    lines += design_section()
    lines += [
        "## Making this page again",
        "",
        "```",
        "scripts/benchmark.sh",
        "```",
        "",
        "builds the project, measures everything above (a few minutes; leave the machine alone "
        "meanwhile if you can), writes the programs' own output to `build/benchmark/results.txt` "
        "and then this page and its two plots (`scripts/performance_page.py`, with matplotlib: "
        "the script installs Debian's `python3-matplotlib` when it is missing). A new chapter "
        "is measured as soon as it is built. `BENCHMARK_FRAMES`, `BENCHMARK_RUNS` and "
        "`STARTUP_RUNS` set the frames per run and the numbers of runs; "
        "`/usr/bin/python3 scripts/performance_page.py build/benchmark/results.txt` makes the "
        "page again from the same results without measuring. A test (`docs: the costs page "
        "names every chapter`) fails when a chapter is missing from this page.",
        "",
    ]
    return wrap_prose("\n".join(lines))


def wrap_prose(text, width=100):
    """Wraps the paragraphs at the width of the other pages; tables, headings, images, comments
    and code blocks stay as they are."""
    out, in_code = [], False
    for line in text.split("\n"):
        if line.startswith("```"):
            in_code = not in_code
        keep = in_code or line.startswith(("```", "|", "#", "!", "<!--")) or len(line) <= width
        out.append(line if keep else textwrap.fill(line, width, break_long_words=False,
                                                   break_on_hyphens=False))
    return "\n".join(out)


def write_text(path, text):
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=pathlib.Path)
    parser.add_argument("--repo", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent.parent)
    args = parser.parse_args(argv)
    try:
        results = read_results(args.results.read_text(encoding="utf-8"))
    except (OSError, ResultsError) as error:
        print(f"performance_page.py: {args.results}: {error}", file=sys.stderr)
        return 1
    summary = summarise(results)
    images = args.repo / "docs" / "images"
    images.mkdir(parents=True, exist_ok=True)
    plot_passes(summary, results["machine"].get("size", "1280x720"),
                images / "performance_passes.png")
    if results["startup"]:
        plot_startup(results["startup"], images / "performance_startup.png")
    write_text(args.results.with_suffix(".json"),
               json.dumps({"machine": results["machine"], "frames": summary,
                           "startup": results["startup"],
                           "benches": {k: {key: v for key, v in b.items() if key != "output"}
                                       for k, b in results["benches"].items()}}, indent=1))
    write_text(args.repo / "docs" / "performance.md", page(results, summary, args.repo))
    print(f"wrote {args.repo / 'docs' / 'performance.md'} and its plots in {images}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
