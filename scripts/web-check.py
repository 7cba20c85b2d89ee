#!/usr/bin/env python3
"""Runs the browser build of chapters in headless Chromium and compares each picture with the
desktop's golden image of the same view, size and time (tests/golden/). Standard library only.

    scripts/build-web.sh && python3 scripts/web-check.py [--gpu mesa|swiftshader] [NN:VIEW ...]

Default: the golden views without labels or plots (chapters 01, 02, 05, 07, 08). For each, the page
build-web/site/chNN.html is loaded with ?time=2&size=320x180&view=VIEW (the golden tests'
settings), in a window of that size, and its screenshot compared with
tests/golden/<chapter>_<view>.png. Any message on the page's console fails the check (a chapter
prints nothing while it runs well). Then the panel cases (--panel NN:VIEW:NAME=VALUE): the
page moves that parameter's control in its own panel (?try=), and the picture must match the
desktop chapter run with --set NAME=VALUE (rendered by the chapter in --native) within the same
tolerance, and differ from the default view by a mean of at least 2 levels. Then the plain
cases (--plain NN:VIEW:NAME=VALUE,...): the chapters whose pictures hold labels or plots (03,
04, 06: drawn in another font in the browser), with those switched off by the address (?set=),
against the desktop with the same --set, within the same tolerance.

Chromium draws WebGL2 through ANGLE, on one of two CPU rasterisers:
  mesa         (default) ANGLE on OpenGL, that is Mesa's llvmpipe on a virtual display
               (xvfb-run): the rasteriser the references were made with. The default views
               measured a mean of at most 0.007 levels there, and at most 2 pixels beyond 16.
  swiftshader  ANGLE on SwiftShader (--use-angle=swiftshader), which needs no display. Its
               edges and roundings differ a little (chapter 01: a mean of 0.04 to 0.18 levels,
               0.04% to 0.21% of the pixels beyond 16), and from under the water (02:below,
               05:below, 08:below fail) it shows, through the surface, a piece of a wall that
               the clip distance discards on llvmpipe: the clip distance, interpolated as a
               varying (WebGL2 has no gl_ClipDistance), is probably wrong there on triangles
               that reach behind the eye.
The tolerance holds for both: a mean difference of at most 0.5 levels, and at most 0.5% of the
pixels off by more than 16 levels in a channel.
"""
import argparse
import functools
import http.server
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import zlib

REPO = pathlib.Path(__file__).resolve().parent.parent
SITE = REPO / "build-web" / "site"
GOLDEN = REPO / "tests" / "golden"
WIDTH, HEIGHT, TIME = 320, 180, 2
MAX_MEAN, MAX_BEYOND_SHARE, BEYOND = 0.5, 0.005, 16
# The chapters whose pictures hold no label or plot: those are drawn in another font in the
# browser (web/README.md), and differ there by their glyphs and curves only.
DEFAULT_CASES = ["01:front", "01:side", "01:top", "02:above", "02:below", "05:above", "05:below",
                 "05:up", "07:above", "07:below", "08:above", "08:below"]
# One parameter moved through the page's panel (its control, as a hand would), against the
# desktop chapter run with --set of the same: the picture must change as the desktop's does.
PANEL_CASES = ["01:front:light.intensity=2.5", "02:above:water.tintStrength=1",
               "08:below:caustics.model=bands"]
MIN_CHANGE = 2.0  # mean levels between the moved picture and the default one, at least
# The chapters whose pictures hold labels or plots (03, 04, 06) with those switched off by the
# address (?set=), against the desktop with the same --set: the rest of their picture.
PLAIN_CASES = ["03:above:noise.panels=off", "03:below:noise.panels=off",
               "04:above:waves.plot=off,waves.slicePanel=off",
               "04:below:waves.plot=off,waves.slicePanel=off",
               "06:above:fresnel.plot=off", "06:below:fresnel.plot=off"]


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB or RGBA PNG without interlacing."""
    data = pathlib.Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise ValueError(f"{path}: only 8-bit RGB or RGBA PNGs without interlacing are read")
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = row[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + left) & 255
            elif kind == 2:
                row[i] = (row[i] + up) & 255
            elif kind == 3:
                row[i] = (row[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                row[i] = (row[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        previous = row
        rgb = bytearray()
        for x in range(width):
            rgb += row[x * channels:x * channels + 3]
        rows.append(bytes(rgb))
    return width, height, rows


def difference(rendered, reference):
    """(mean difference in levels, share of pixels off by more than BEYOND in a channel)."""
    (w, h, a), (w2, h2, b) = read_png(rendered), read_png(reference)
    if (w, h) != (w2, h2):
        raise ValueError(f"{rendered} is {w}x{h}, {reference} is {w2}x{h2}")
    total, beyond = 0, 0
    for row_a, row_b in zip(a, b):
        for x in range(0, len(row_a), 3):
            d = [abs(row_a[x + c] - row_b[x + c]) for c in range(3)]
            total += sum(d)
            beyond += max(d) > BEYOND
    return total / (w * h * 3), beyond / (w * h)


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(folder):
    """An HTTP server for `folder` on 127.0.0.1, on a free port, in a thread."""
    handler = functools.partial(QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def screenshot(chromium, gpu, url, out):
    """Loads `url` in headless Chromium and writes its screenshot to `out`. Returns the page's
    console messages."""
    backend = {"mesa": ["--use-gl=angle", "--use-angle=gl", "--ignore-gpu-blocklist"],
               "swiftshader": ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]}[gpu]
    display = ["xvfb-run", "-a"] if gpu == "mesa" else []
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run(
            display + [chromium, "--headless=new", "--no-sandbox", *backend,
                       "--enable-logging=stderr", "--log-level=0", f"--user-data-dir={profile}",
                       f"--screenshot={out}", f"--window-size={WIDTH},{HEIGHT}",
                       "--virtual-time-budget=5000", url],
            capture_output=True, text=True, timeout=180)
    if not pathlib.Path(out).exists():
        raise RuntimeError(f"chromium wrote no screenshot of {url}:\n{result.stderr}")
    return [line for line in result.stderr.splitlines() if re.search(r":CONSOLE[(:]", line)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cases", nargs="*", default=DEFAULT_CASES, help="NN:VIEW, e.g. 01:front")
    parser.add_argument("--keep", help="folder to keep the screenshots in")
    parser.add_argument("--gpu", choices=["mesa", "swiftshader"], default="mesa",
                        help="the rasteriser under Chromium's WebGL2 (see above)")
    parser.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    parser.add_argument("--panel", nargs="*", default=PANEL_CASES,
                        help="NN:VIEW:NAME=VALUE, moved through the panel (default: %(default)s)")
    parser.add_argument("--plain", nargs="*", default=PLAIN_CASES,
                        help="NN:VIEW:NAME=VALUE[,...] set by the address: the chapters with "
                        "labels, those switched off (default: %(default)s)")
    parser.add_argument("--native", default=str(REPO / "build" / "bin"),
                        help="the desktop chapters, which render the panel cases' references")
    args = parser.parse_args()
    out_dir = pathlib.Path(args.keep or tempfile.mkdtemp(prefix="web-check-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    server = serve(SITE)
    failed = 0
    for case in args.cases:
        number, _, view = case.partition(":")
        page = SITE / f"ch{number}.html"
        references = sorted(GOLDEN.glob(f"{number}_*_{view}.png"))
        if not page.exists() or len(references) != 1:
            print(f"{case}: no page {page.name} in {SITE} (scripts/build-web.sh {number}), "
                  f"or no single golden image of view '{view}'")
            failed += 1
            continue
        reference = references[0]
        shot = out_dir / f"web_{reference.name}"
        url = (f"http://127.0.0.1:{server.server_port}/{page.name}"
               f"?time={TIME}&size={WIDTH}x{HEIGHT}&view={view}&nopanel")
        console = screenshot(args.chromium, args.gpu, url, shot)
        mean, share = difference(shot, reference)
        ok = mean <= MAX_MEAN and share <= MAX_BEYOND_SHARE and not console
        failed += not ok
        print(f"{case}: {'ok' if ok else 'FAILED'}: mean {mean:.3f} levels (at most {MAX_MEAN}), "
              f"{100 * share:.2f}% of pixels beyond {BEYOND} (at most {100 * MAX_BEYOND_SHARE}%), "
              f"{len(console)} console messages; {shot} against {reference.relative_to(REPO)}")
        for line in console:
            print(f"    console: {line}")
    for case in args.panel:
        failed += not panel_case(case, args, server, out_dir)
    for case in args.plain:
        failed += not panel_case(case, args, server, out_dir, through_panel=False)
    server.shutdown()
    return 1 if failed else 0


def panel_case(case, args, server, out_dir, through_panel=True):
    """One parameter moved through the live panel (the page's ?try=), against the desktop's
    --set of it, and against the picture before (it must have changed). Without the panel:
    the settings (NAME=VALUE, comma-separated) in the address, against the desktop's --set."""
    number, view, setting = case.split(":", 2)
    settings = [setting] if through_panel else setting.split(",")
    page = SITE / f"ch{number}.html"
    natives = sorted(pathlib.Path(args.native).glob(f"ch{number}_*"))
    references = sorted(GOLDEN.glob(f"{number}_*_{view}.png"))
    if not page.exists() or len(natives) != 1 or len(references) != 1:
        print(f"{case}: FAILED: needs {page.name}, one desktop chapter {number} in "
              f"{args.native} and one golden image of view '{view}'")
        return False
    tag = f"{number}_{view}_{setting.replace('=', '_').replace(',', '_')}"
    native, shot = out_dir / f"native_{tag}.png", out_dir / f"web_{tag}.png"
    sets = [word for item in settings for word in ("--set", item)]
    subprocess.run(["xvfb-run", "-a", str(natives[0]), "--headless", "--size",
                    f"{WIDTH}x{HEIGHT}", "--time", str(TIME), "--view", view, *sets,
                    "--screenshot", str(native)], check=True, capture_output=True, timeout=120)
    how = f"try={setting}" if through_panel else "&".join(f"set={item}" for item in settings)
    url = (f"http://127.0.0.1:{server.server_port}/{page.name}"
           f"?time={TIME}&size={WIDTH}x{HEIGHT}&view={view}&nopanel&{how}")
    console = screenshot(args.chromium, args.gpu, url, shot)
    mean, share = difference(shot, native)
    moved, _ = difference(shot, references[0])
    changed = moved >= MIN_CHANGE or not through_panel
    ok = mean <= MAX_MEAN and share <= MAX_BEYOND_SHARE and changed and not console
    print(f"{case}: {'ok' if ok else 'FAILED'}: "
          f"{'through the panel' if through_panel else 'set by the address'} against the "
          f"desktop's --set: mean {mean:.3f} levels, {100 * share:.2f}% beyond {BEYOND}; changed "
          f"from the default by a mean of {moved:.2f} levels"
          f"{f' (at least {MIN_CHANGE})' if through_panel else ''}; {len(console)} console "
          f"messages")
    for line in console:
        print(f"    console: {line}")
    return ok


if __name__ == "__main__":
    sys.exit(main())
