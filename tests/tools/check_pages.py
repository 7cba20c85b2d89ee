#!/usr/bin/env python3
"""Checks the chapter pages in docs/ against the chapters there are.

    check_pages.py REPO BIN

For every chapter folder chapters/NN_name/ (found by glob), its page docs/NN_name.md must:
  - from the second chapter on, open with its comparison images (before the first "## "
    heading): images/compare_PP_NN_above.png and images/compare_PP_NN_below.png, PP the chapter
    before it, and both files must exist in docs/images/ (scripts/render-docs.sh makes them);
  - end with a section "## Exercises" of three to five numbered exercises, each with a hint and
    a way to check the answer ("Hint:" and "Check:" in its text);
  - in its exercises, name only parameters that the chapter has (backquoted words of the form
    `name.param`, also inside `--set name.param=value`, against BIN/chNN_name --list-params) and
    files that exist (backquoted paths under a top-level folder of the repository, build/bin/
    programs in BIN, and bare file names such as `water.frag` somewhere in the repository);
  - run to at most MAX_PAGE_WORDS words (the median of the pages at most MEDIAN_PAGE_WORDS),
    counted as `wc -w` does;
  - link to the glossary (docs/glossary.md).
Every page in docs/ and the README must:
  - name nothing outside the repository: no specification a student has not got, no issue
    numbers;
  - use "seed" only for the noise's random seed (noise.seed, "random seed", "seed 42"): the
    course's sources are "the course paper" and "the textbook" (docs/README.md defines both);
  - link only to files that exist (relative links and images) and to headings there are
    (#anchors, as GitHub makes them from the headings).
Every picture in docs/images must be shown by one of them.
Prints every fault and exits 1 if there is one.
"""
import os
import re
import statistics
import subprocess
import sys

TOP_FOLDERS = ("common/", "chapters/", "shaders/", "docs/", "tests/", "scripts/", "tools/",
               "bench/", ".ci/")
FILE_EXTENSIONS = (".cpp", ".hpp", ".h", ".glsl", ".vert", ".frag", ".md", ".sh", ".py",
                   ".png", ".cmake", ".txt", ".json")
PARAMETER = re.compile(r"^[a-z][A-Za-z0-9]*\.[a-z][A-Za-z0-9]*$")
PATH = re.compile(r"^[A-Za-z0-9_.-]+(/[A-Za-z0-9_.*-]+)+/?$")
BARE_FILE = re.compile(r"^[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*\.[a-z]+$")

MAX_PAGE_WORDS = 6000
MEDIAN_PAGE_WORDS = 4500
OUTSIDE = re.compile(r"\bSPEC\b|\bissues? #?\d+|#\d+\b(?![\w-])(?<!&#\d)")
SEED = re.compile(r"\bseeds?\b", re.I)
# "seed" where it is the noise's random seed.
SEED_ALLOWED = re.compile(r"noise\.seed|random seeds?|seeds? (=|of )?\d+|seed=\d+|--seed|"
                          r"seeds? of the (noise|generator|random)|the noise's seed|"
                          r"the seed's|a seed,|with its seed|`seed`", re.I)
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^(```|~~~)")


def github_anchor(heading):
    """The #anchor GitHub gives a heading: lower case, punctuation dropped, spaces to '-'."""
    text = re.sub(r"`|\*\*|__", "", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link in a heading: its text
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors_of(text):
    seen, anchors = {}, set()
    in_code = False
    for line in text.splitlines():
        if FENCE.match(line):
            in_code = not in_code
            continue
        match = None if in_code else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if match:
            base = github_anchor(match.group(1))
            count = seen.get(base, 0)
            seen[base] = count + 1
            anchors.add(base if count == 0 else f"{base}-{count}")
    return anchors


def prose_lines(text):
    """(line number, line) outside fenced code blocks."""
    in_code = False
    for number, line in enumerate(text.splitlines(), start=1):
        if FENCE.match(line):
            in_code = not in_code
            continue
        if not in_code:
            yield number, line


def check_words_and_links(repo, page_path, text):
    """Faults in one Markdown file: words naming what is outside, "seed", broken links."""
    faults = []
    page = os.path.relpath(page_path, repo)
    folder = os.path.dirname(page_path)
    for number, line in prose_lines(text):
        match = OUTSIDE.search(line)
        if match:
            faults.append(f"{page}:{number}: names '{match.group(0)}', which a reader of the "
                          "repository does not have")
        for seed in SEED.finditer(line):
            window = line[max(0, seed.start() - 24):seed.end() + 24]
            if not SEED_ALLOWED.search(window):
                faults.append(f"{page}:{number}: 'seed' that is not the noise's random seed "
                              "(the sources are 'the course paper' and 'the textbook')")
        for target in LINK.findall(line):
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(folder, path)) if path else page_path
            if path and not os.path.exists(resolved):
                faults.append(f"{page}:{number}: links to {target}, which does not exist")
                continue
            if anchor and resolved.endswith(".md"):
                with open(resolved, encoding="utf-8") as f:
                    if anchor not in anchors_of(f.read()):
                        faults.append(f"{page}:{number}: links to {target}: no such heading")
    return faults


def chapter_parameters(exe):
    listing = subprocess.run([exe, "--headless", "--list-params"], capture_output=True, text=True, check=True)
    return {line.split()[0] for line in listing.stdout.splitlines()[1:] if line.strip()}


def repository_files(repo):
    names = set()
    for root, dirs, files in os.walk(repo):
        dirs[:] = [d for d in dirs if not d.startswith(".") and not d.startswith("build")]
        names.update(files)
    return names


def exercises_of(text):
    """The numbered items of the last section, if it is "## Exercises"; None if it is not."""
    sections = re.split(r"^## ", text, flags=re.M)
    last = sections[-1]
    if not last.startswith("Exercises"):
        return None
    items = re.split(r"^(?=\d+\. )", last, flags=re.M)[1:]
    return [item.strip() for item in items]


# Flags whose value is a file the command makes: it need not exist yet.
OUTPUT_FLAGS = ("--screenshot", "--export-noise", "-o")


def words_of(exercise):
    for span in re.findall(r"`([^`]+)`", exercise):
        previous = ""
        for word in span.split():
            if previous not in OUTPUT_FLAGS:
                yield word.rstrip(",;:")
            previous = word


def check_word(word, parameters, repo, bin_dir, files):
    """A fault message for one backquoted word, or None."""
    if word.startswith("-"):
        return None  # a flag: its value comes as the next word
    if word.startswith("build/bin/"):
        program = word[len("build/bin/"):]
        return None if os.path.exists(os.path.join(bin_dir, program)) else \
            f"names {word}, which the build does not make"
    if word.startswith(TOP_FOLDERS) and PATH.match(word):
        return None if os.path.exists(os.path.join(repo, word.rstrip("/"))) else \
            f"names {word}, which does not exist"
    name = word.split("=", 1)[0]
    if name.endswith(FILE_EXTENSIONS) and BARE_FILE.match(name):
        return None if name in files else f"names the file {name}, which is nowhere in the repository"
    if PARAMETER.match(name):
        return None if name in parameters else f"names the parameter {name}, which the chapter does not have"
    return None


def main():
    repo, bin_dir = sys.argv[1], sys.argv[2]
    faults = []
    folders = sorted(d for d in os.listdir(os.path.join(repo, "chapters"))
                     if re.match(r"^\d\d_", d) and os.path.isdir(os.path.join(repo, "chapters", d)))
    files = repository_files(repo)
    markdown = sorted(os.path.join(repo, "docs", name) for name in os.listdir(os.path.join(repo, "docs"))
                      if name.endswith(".md")) + [os.path.join(repo, "README.md")]
    texts = {}
    for path in markdown:
        with open(path, encoding="utf-8") as f:
            texts[path] = f.read()
        faults += check_words_and_links(repo, path, texts[path])
    # Every picture in docs/images is shown by a page: one that none shows is a leftover that
    # scripts/render-docs.sh keeps making and nobody looks at.
    images = os.path.join(repo, "docs", "images")
    everything = "\n".join(texts.values())
    for name in sorted(os.listdir(images)) if os.path.isdir(images) else []:
        if name not in everything:
            faults.append(f"docs/images/{name}: no page shows it (drop it from "
                          "scripts/render-docs.sh, or show it)")
    word_counts = {}
    previous = None
    for folder in folders:
        page = os.path.join("docs", folder + ".md")
        path = os.path.join(repo, page)
        if not os.path.exists(path):
            faults.append(f"{page}: chapter {folder} has no page")
            previous = folder
            continue
        with open(path, encoding="utf-8") as f:
            text = f.read()

        words = len(text.split())
        word_counts[page] = words
        if words > MAX_PAGE_WORDS:
            faults.append(f"{page}: {words} words, more than {MAX_PAGE_WORDS}")
        if "(glossary.md" not in text:
            faults.append(f"{page}: does not link to the glossary (glossary.md)")

        if previous is not None:
            opening = text.split("\n## ", 1)[0]
            for view in ("above", "below"):
                image = f"compare_{previous[:2]}_{folder[:2]}_{view}.png"
                if not re.search(r"!\[[^\]]*\]\(images/" + re.escape(image) + r"\)", opening):
                    faults.append(f"{page}: does not open with images/{image}")
                if not os.path.exists(os.path.join(repo, "docs", "images", image)):
                    faults.append(f"{page}: docs/images/{image} does not exist "
                                  "(scripts/render-docs.sh makes it)")

        exercises = exercises_of(text)
        if exercises is None:
            faults.append(f"{page}: the last section is not '## Exercises'")
        else:
            if not 3 <= len(exercises) <= 5:
                faults.append(f"{page}: {len(exercises)} exercises, expected three to five")
            exe = os.path.join(bin_dir, "ch" + folder)
            parameters = chapter_parameters(exe)
            for number, exercise in enumerate(exercises, start=1):
                for part in ("Hint:", "Check:"):
                    if part not in exercise:
                        faults.append(f"{page}: exercise {number} has no '{part}'")
                for word in words_of(exercise):
                    fault = check_word(word, parameters, repo, bin_dir, files)
                    if fault:
                        faults.append(f"{page}: exercise {number} {fault}")
            print(f"{page}: {len(exercises)} exercises, parameters checked against "
                  f"{os.path.basename(exe)} --list-params")
        previous = folder

    if word_counts:
        median = statistics.median(word_counts.values())
        print("words: " + ", ".join(f"{os.path.basename(p)[:2]} {n}" for p, n in word_counts.items())
              + f"; median {median:g}")
        if median > MEDIAN_PAGE_WORDS:
            faults.append(f"the chapter pages' median is {median:g} words, more than {MEDIAN_PAGE_WORDS}")

    for fault in faults:
        print(fault, file=sys.stderr)
    if faults:
        print(f"check_pages: {len(faults)} fault(s)", file=sys.stderr)
        return 1
    print("check_pages: every page opens with its comparison and its exercises name what exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
