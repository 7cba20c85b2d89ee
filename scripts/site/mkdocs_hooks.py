"""MkDocs hooks of the course site (mkdocs.yml: hooks): the navigation, links out of docs/,
and the site's own copy of KaTeX.

- The navigation is made from docs/ when mkdocs.yml has none: the index (README.md), the
  chapters in order (NN_name.md), then the glossary, the costs page, adding a chapter, and any
  other page, so a new chapter's page is in the menu without editing mkdocs.yml.
- A link from a page to a file outside docs/ (../chapters/05_wave_normals/main.cpp,
  ../README.md) has no page on the site: it becomes the file's repository path as code.
- A list nested under an item the way GitHub reads it (indented to the item's text: 2 spaces
  under "- ", 3 under "1. ") is indented by 4 spaces a level, as Python-Markdown needs.
- Each chapter's page opens with the chapter itself, running in the browser (an iframe of
  live/chNN.html, with a link that opens it full-window), when the browser build has it:
  scripts/build-site.sh builds it (scripts/build-web.sh) and names its folder in LIVE_DIR;
  the hooks copy that folder into the site as live/. A chapter not built for the browser gets
  a line that says so instead.
- KaTeX (Debian's libjs-katex, under /usr/share/javascript/katex, or KATEX_DIR) and the small
  script that calls it are copied into the site, under assets/katex/: nothing is loaded from
  another host.
"""

import os
import re
import shutil

from mkdocs.exceptions import PluginError

HERE = os.path.dirname(os.path.abspath(__file__))
KATEX_DIR = os.environ.get("KATEX_DIR", "/usr/share/javascript/katex")
# Each file of the site's assets/katex/ and where the package may have it.
KATEX_FILES = {
    "katex.min.js": ["katex.min.js", "katex.js"],
    "katex.min.css": ["katex.min.css", "katex.css"],
    "auto-render.js": ["contrib/auto-render.min.js", "contrib/auto-render.js"],
}
AFTER_CHAPTERS = ["glossary.md", "performance.md", "adding_a_chapter.md"]
LIVE_DIR = os.environ.get("LIVE_DIR", "")
# The live chapter's picture in the page: small enough for the text column; the panel below it.
LIVE_QUERY = "size=640x360"
LIVE_BLOCK = """<div class="live-chapter" markdown="0">
<iframe src="../live/ch{nn}.html?{query}" title="chapter {nn}, running" width="100%"
 height="420" loading="lazy"></iframe>
<p><a href="../live/ch{nn}.html" target="_blank">Open chapter {nn} full-window</a>: the
picture, with every parameter of the chapter beside it.</p>
</div>
"""
LIVE_MISSING = ("*This chapter does not run in the browser of this build (scripts/build-web.sh"
                " builds the browser's chapters): run it from the command line.*\n")

_CHAPTER = re.compile(r"^(\d\d)_\w+\.md$")
# [text](target) or [text](target "title"), not an image: ![alt](...) keeps its target.
_LINK = re.compile(r"(?<!!)\[((?:[^\[\]]|\[[^\]]*\])*)\]\(\s*<?([^)\s>]+)>?(\s+\"[^\"]*\")?\s*\)")
_FENCE = re.compile(r"^(\s*)(```|~~~)")
_ITEM = re.compile(r"^( *)([-*+]|\d+[.)])( +)\S")


def _nest_lists(lines):
    """Re-indents nested lists and their text to 4 spaces a level (lines outside code)."""
    out, stack, blank = [], [], False  # stack: each open item's text column in the page
    for line in lines:
        if not line.strip():
            out.append(line)
            blank = True
            continue
        n = len(line) - len(line.lstrip(" "))
        item = _ITEM.match(line)
        if item or blank:
            while stack and n < stack[-1]:
                stack.pop()
        if item:
            out.append(" " * (4 * len(stack)) + line[n:])
            stack.append(n + len(item.group(2)) + len(item.group(3)))
        elif stack and n >= stack[-1]:
            out.append(" " * (4 * len(stack) + n - stack[-1]) + line[n:])
        else:
            out.append(line)  # after the list, or a lazy continuation line of its last item
        blank = False
    return out


def _title(path, fallback):
    """A page's first heading, up to a colon: "07 — Animated water" for the menu."""
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("# "):
                return line[2:].strip().split(":")[0].strip()
    return fallback


def on_config(config, **kwargs):
    if config.get("nav"):
        return config
    docs = config["docs_dir"]
    pages = sorted(p for p in os.listdir(docs) if p.endswith(".md"))
    nav = []
    if "README.md" in pages:
        nav.append({"Chapters": "README.md"})
    chapters = [p for p in pages if _CHAPTER.match(p)]
    rest = [p for p in AFTER_CHAPTERS if p in pages]
    rest += [p for p in pages if p not in chapters and p not in rest and p != "README.md"]
    for p in chapters + rest:
        nav.append({_title(os.path.join(docs, p), p[:-3]): p})
    config["nav"] = nav
    return config


def _outside(target, page_dir, docs_dir):
    """The repository path of a relative link's file when it lies outside docs/, else None."""
    if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith(("#", "/")):
        return None
    path = target.split("#")[0].split("?")[0]
    if not path:
        return None
    full = os.path.normpath(os.path.join(page_dir, path))
    if full == docs_dir or full.startswith(docs_dir + os.sep):
        return None
    repo = os.path.dirname(docs_dir)
    return os.path.relpath(full, repo).replace(os.sep, "/")


def on_page_markdown(markdown, page, config, **kwargs):
    docs_dir = os.path.normpath(config["docs_dir"])
    page_dir = os.path.dirname(os.path.join(docs_dir, page.file.src_path))

    def rewrite(m):
        text, target = m.group(1), m.group(2)
        repo_path = _outside(target, page_dir, docs_dir)
        if repo_path is None:
            return m.group(0)
        plain = text.strip("`")
        if plain == repo_path or plain.rstrip("/") == repo_path.rstrip("/"):
            return "`%s`" % repo_path
        return "%s (`%s`)" % (text, repo_path)

    out, text, fenced = [], [], None
    for line in markdown.split("\n"):
        fence = _FENCE.match(line)
        if fence or fenced:
            if fence and fenced is None:
                fenced = fence.group(2)
            elif fence and fence.group(2) == fenced:
                fenced = None
            out += _nest_lists(text)
            text = []
            out.append(line)
            continue
        text.append(_LINK.sub(rewrite, line))
    out += _nest_lists(text)
    chapter = _CHAPTER.match(os.path.basename(page.file.src_path))
    if chapter:
        out = _with_live_chapter(out, chapter.group(1))
    return "\n".join(out)


def _with_live_chapter(lines, nn):
    """The page's lines with its live chapter (or the note that it has none) after the title."""
    live = LIVE_DIR and os.path.isfile(os.path.join(LIVE_DIR, "ch%s.html" % nn))
    block = LIVE_BLOCK.format(nn=nn, query=LIVE_QUERY) if live else LIVE_MISSING
    for i, line in enumerate(lines):
        if line.startswith("# "):
            return lines[:i + 1] + ["", block] + lines[i + 1:]
    return [block, ""] + lines


def on_post_build(config, **kwargs):
    dest = os.path.join(config["site_dir"], "assets", "katex")
    if os.path.isdir(dest):
        shutil.rmtree(dest)
    os.makedirs(dest)
    for name, sources in KATEX_FILES.items():
        found = [os.path.join(KATEX_DIR, s) for s in sources
                 if os.path.isfile(os.path.join(KATEX_DIR, s))]
        if not found:
            raise PluginError("no %s in %s: install libjs-katex (or set KATEX_DIR)"
                              % (" or ".join(sources), KATEX_DIR))
        shutil.copyfile(found[0], os.path.join(dest, name))
    shutil.copytree(os.path.join(KATEX_DIR, "fonts"), os.path.join(dest, "fonts"))
    shutil.copyfile(os.path.join(HERE, "katex-init.js"), os.path.join(dest, "katex-init.js"))
    live = os.path.join(config["site_dir"], "live")
    if os.path.isdir(live):
        shutil.rmtree(live)
    if LIVE_DIR and os.path.isdir(LIVE_DIR):
        shutil.copytree(LIVE_DIR, live)
