#!/usr/bin/env python3
"""The browser's benchmark: each chapter's page with ?benchmark=N in headless Chromium, in real
time, printing what the desktop's --benchmark prints (the calibration pass first, in the same
run, then every pass and the whole frame in its unit U). Standard library only.

    scripts/build-web.sh && python3 scripts/web-benchmark.py [--frames N] [--size WxH] [NN ...]

A screenshot's virtual time would make every frame free, so the page runs on the real clock:
Chromium is driven over its DevTools protocol on a pipe (--remote-debugging-pipe), and the
chapter's console lines are read until it prints its frame time. --gpu as in web-check.py:
mesa (ANGLE on OpenGL, Mesa's llvmpipe under xvfb-run) or swiftshader. --out FILE writes every
chapter's lines, each under a line "== chNN", for scripts/performance_page.py.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from importlib import import_module  # noqa: E402

web_check = import_module("web-check")

BACKENDS = {"mesa": ["--use-gl=angle", "--use-angle=gl", "--ignore-gpu-blocklist"],
            "swiftshader": ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]}


class DevTools:
    """Chromium's DevTools protocol over --remote-debugging-pipe: the browser reads commands
    on its fd 3 and writes answers and events on its fd 4, each a JSON text ended by a NUL."""

    def __init__(self, command):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        # The pipes where Chromium looks for them: a shell puts them at 3 and 4, then becomes
        # the command (bash: dash's redirections take one-digit descriptors only).
        place = f'exec "$@" 3<&{to_browser_r} 4>&{from_browser_w}'
        self.process = subprocess.Popen(["bash", "-c", place, "bash", *command],
                                        pass_fds=(to_browser_r, from_browser_w),
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self._from_browser, 65536)
            if not chunk:
                raise RuntimeError("chromium closed its pipe")
            self._buffer += chunk
        text, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(text)

    def call(self, method, params=None, session=None, timeout=30):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def next_event(self, deadline):
        if self.events:
            return self.events.pop(0)
        return self._read_message(deadline)

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        os.close(self._to_browser)
        os.close(self._from_browser)


def console_text(event):
    return " ".join(str(a.get("value", a.get("description", ""))) for a in event["params"]["args"])


def run_page(chromium, gpu, url, timeout):
    """The page's console lines, up to and with the one that gives the frame time."""
    display = ["xvfb-run", "-a"] if gpu == "mesa" else []
    profile = pathlib.Path(tempfile.mkdtemp(prefix="water-bench-"))  # one of its own a page
    command = display + [chromium, "--headless=new", "--no-sandbox", *BACKENDS[gpu],
                         "--remote-debugging-pipe", f"--user-data-dir={profile}",
                         "--window-size=1400,900", "about:blank"]
    tools = DevTools(command)
    lines = []
    try:
        target = tools.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = tools.call("Target.attachToTarget",
                             {"targetId": target, "flatten": True})["sessionId"]
        tools.call("Runtime.enable", session=session)
        tools.call("Page.navigate", {"url": url}, session=session)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            event = tools.next_event(deadline)
            if event.get("method") == "Runtime.consoleAPICalled":
                for line in console_text(event).splitlines():
                    lines.append(line)
                if any(line.startswith("frame time:") for line in lines):
                    break
            elif event.get("method") == "Runtime.exceptionThrown":
                lines.append("exception: " + json.dumps(event["params"])[:300])
                break
    finally:
        tools.close()
        shutil.rmtree(profile, ignore_errors=True)
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chapters", nargs="*", default=["01", "02"])
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--gpu", choices=sorted(BACKENDS), default="mesa")
    parser.add_argument("--timeout", type=float, default=300, help="seconds a chapter may take")
    parser.add_argument("--out", help="write every chapter's lines here")
    parser.add_argument("--results", help="append each chapter's lines to this file as a block "
                        "'### web exe=... backend=... run=N' (scripts/benchmark.sh's results)")
    parser.add_argument("--run", type=int, default=1, help="the run's number in --results")
    parser.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    args = parser.parse_args()
    server = web_check.serve(web_check.SITE)
    failed, report = 0, []
    for number in args.chapters:
        url = (f"http://127.0.0.1:{server.server_port}/ch{number}.html"
               f"?benchmark={args.frames}&size={args.size}&nopanel")
        try:
            lines = run_page(args.chromium, args.gpu, url, args.timeout)
        except (RuntimeError, TimeoutError, OSError) as error:
            # A browser that did not start (xvfb-run -a may race a display that is going away
            # for a free number): once more, a moment later.
            print(f"ch{number}: {error}; once more")
            time.sleep(3)
            lines = run_page(args.chromium, args.gpu, url, args.timeout)
        done = any(line.startswith("frame time:") for line in lines)
        failed += not done
        report += [f"== ch{number}"] + lines
        if args.results and done:
            exe = next(web_check.SITE.glob(f"ch{number}_*.js")).stem
            with open(args.results, "a") as results:
                results.write(f"### web exe={exe} backend={args.gpu} run={args.run}\n")
                results.write("\n".join(lines) + "\n")
        print(f"== ch{number} ({args.gpu}{'' if done else ': no frame time printed'})")
        print("\n".join(lines))
    server.shutdown()
    if args.out:
        pathlib.Path(args.out).write_text("\n".join(report) + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
