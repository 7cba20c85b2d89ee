#!/usr/bin/env python3
"""The browser's panel (web/panel.js) built from a chapter's real parameters, in headless
Chromium: tests/web/panel_test.html moves one control of each kind and checks what reached the
chapter and the page's address.

    panel_test.py CHAPTER_BINARY REPO_DIR

Runs CHAPTER_BINARY --params-json, copies the page, panel.js and the JSON (as a script) into a
temporary folder, loads the page with --dump-dom and reads its verdict. Exit 0 on PASS."""
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile


def main():
    chapter, repo = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        print("panel_test: no chromium on PATH (scripts/install-deps.sh installs it)")
        return 1
    info = json.loads(subprocess.run([str(chapter), "--params-json"], check=True,
                                     capture_output=True, text=True).stdout)
    with tempfile.TemporaryDirectory(prefix="water-panel-") as folder:
        folder = pathlib.Path(folder)
        shutil.copy(repo / "tests" / "web" / "panel_test.html", folder)
        shutil.copy(repo / "web" / "panel.js", folder)
        (folder / "panel_params.js").write_text("const PANEL_JSON = " + json.dumps(info) + ";\n")
        page = (folder / "panel_test.html").as_uri()
        # A profile of its own, removed with the folder: runs side by side do not share one.
        dom = subprocess.run([browser, "--headless=new", "--no-sandbox", "--disable-gpu",
                              "--user-data-dir=" + str(folder / "profile"), "--dump-dom", page],
                             capture_output=True, text=True, timeout=90).stdout
    verdict = re.search(r'<pre id="result">([^<]*)</pre>', dom)
    text = verdict.group(1) if verdict else "no verdict in the page (did it load?)"
    print(f"panel_test: {info['chapter']}, {len(info['params'])} parameters: {text}")
    return 0 if text.startswith("PASS") else 1


if __name__ == "__main__":
    sys.exit(main())
