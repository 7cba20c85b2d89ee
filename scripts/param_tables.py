#!/usr/bin/env python3
"""The parameter table of each chapter page, generated from the chapter's --list-params.

    param_tables.py REPO BIN_DIR            rewrite the tables in REPO/docs/NN_name.md
    param_tables.py REPO BIN_DIR --check    only compare; exit 1 (and say what differs) if a
                                            page's table is not the executable's parameters

A page docs/NN_name.md belongs to the chapter in chapters/NN_name/, whose executable is
BIN_DIR/chNN_name. Its table is what lies between the lines that start <!-- params begin
and <!-- params end; everything else on the page is left as it is. Pages of chapters that do
not exist yet are skipped; a chapter that exists must have its executable built and its page
the two markers.

A chapter that builds on another (BUILDS_ON MM in chapters/NN_name/CMakeLists.txt) lists only
what it adds or changes: a parameter the chapter before it does not have, or has with another
default, range, meaning or use; a line after the table counts the others and links to that
chapter's table.
"""
import pathlib
import re
import subprocess
import sys

# The markers' lines start so; the rest of the line is a note to whoever edits the page.
BEGIN = "<!-- params begin"
END = "<!-- params end"
BEGIN_LINE = "<!-- params begin: written by scripts/param-tables.sh from --list-params -->"
COLUMNS = ["name", "value", "range", "glsl", "meaning"]


class Problem(Exception):
    pass


def list_params(executable):
    """The rows of `executable --list-params`, as dicts with the COLUMNS as keys."""
    result = subprocess.run([str(executable), "--list-params"], capture_output=True, text=True)
    if result.returncode != 0:
        raise Problem(f"{executable} --list-params failed: {result.stderr.strip()}")
    lines = result.stdout.splitlines()
    header = lines[0] if lines else ""
    # Each column starts where its heading does (common/core/params.cpp, Params::listing).
    starts = [m.start() for m in re.finditer(r"\S+", header)]
    if header.split() != COLUMNS:
        raise Problem(f"{executable} --list-params: unexpected heading '{header}'")
    ends = starts[1:] + [None]
    return [{column: line[start:end].strip() for column, start, end in zip(COLUMNS, starts, ends)}
            for line in lines[1:] if line.strip()]


def cell(text):
    """Table cell text: a | inside a cell would end it."""
    return text.replace("|", "\\|")


def glsl(row):
    """uniform or CPU; a choice reaches the shader as its index (on|off is a bool)."""
    choices = row["range"].split("|")
    if row["glsl"] == "uniform" and len(choices) > 1 and row["range"] != "on|off":
        return f"uniform, index 0..{len(choices) - 1}"
    return row["glsl"]


def table(rows):
    """The Markdown table of a chapter's parameters."""
    out = ["| name | default | range | meaning | GLSL |", "|---|---|---|---|---|"]
    previous_range = None
    for row in rows:
        # A long list of choices repeated on the next row (three material slots, ...) once.
        same = row["range"] == previous_range and len(row["range"]) > 24
        previous_range = row["range"]
        out.append("| `{}` | {} | {} | {} | {} |".format(
            row["name"], cell(row["value"]), "(as above)" if same else cell(row["range"]),
            cell(row["meaning"]), glsl(row)))
    return "\n".join(out) + "\n"


def builds_on(repo, chapter):
    """The folder name of the chapter this one builds on (BUILDS_ON MM), or None."""
    cmake = (repo / "chapters" / chapter / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"BUILDS_ON\s+(\d\d)", cmake)
    if not match:
        return None
    folders = sorted((repo / "chapters").glob(match.group(1) + "_*"))
    if len(folders) != 1:
        raise Problem(f"chapters/{chapter}: builds on chapter {match.group(1)}, which is not one folder")
    return folders[0].name


def chapter_table(rows, earlier_rows, earlier):
    """The table of what a chapter adds or changes over `earlier` (a folder name), and a line
    on the rest; the whole table when there is no earlier chapter."""
    if earlier is None:
        return table(rows)
    before = {row["name"]: row for row in earlier_rows}
    own = [row for row in rows if before.get(row["name"]) != row]
    kept = len(rows) - len(own)
    out = table(own) if own else ""
    if kept:
        out += ("\n" if own else "") + (
            f"And {kept} parameter{'s' if kept != 1 else ''} of chapter {earlier[:2]}, unchanged: "
            f"[its table]({earlier}.md#parameters); `--list-params` lists every one.\n")
    return out


def split_page(text, page):
    """(before, table, after) around the marker lines; before ends with the begin line."""
    lines = text.splitlines(keepends=True)
    begins = [i for i, line in enumerate(lines) if line.startswith(BEGIN)]
    ends = [i for i, line in enumerate(lines) if line.startswith(END)]
    if len(begins) != 1 or len(ends) != 1 or begins[0] > ends[0]:
        raise Problem(f"{page}: needs one line {BEGIN_LINE} and, after it, one line "
                      f"{END} --> around its parameter table")
    b, e = begins[0], ends[0]
    return "".join(lines[:b + 1]), "".join(lines[b + 1:e]), "".join(lines[e:])


def table_rows(markdown):
    """(name, default, range, meaning, glsl) of each row of a table on a page, to say what
    differs."""
    rows = {}
    for line in markdown.splitlines()[2:]:
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if cells:
            rows[cells[0].strip("`")] = cells[1:]
    return rows


def differences(page_table, wanted_table):
    have, want = table_rows(page_table), table_rows(wanted_table)
    out = [f"  missing: {name}" for name in want if name not in have]
    out += [f"  not a parameter of the chapter: {name}" for name in have if name not in want]
    headings = ["default", "range", "meaning", "GLSL"]
    for name in want:
        if name in have and have[name] != want[name]:
            for heading, a, b in zip(headings, have[name], want[name]):
                if a != b:
                    out.append(f"  {name}: {heading} is '{a}' on the page, '{b}' in the code")
            if len(have[name]) != len(want[name]):
                out.append(f"  {name}: the row has other columns than name, {', '.join(headings)}")
    if not out and page_table != wanted_table:
        out.append("  the same parameters, written otherwise (order or layout)")
    return out


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--check"):
        print(__doc__, file=sys.stderr)
        return 2
    repo, bin_dir, check = pathlib.Path(argv[1]), pathlib.Path(argv[2]), len(argv) == 4
    problems, pages = [], 0
    for page in sorted((repo / "docs").glob("[0-9][0-9]_*.md")):
        chapter = page.stem
        if not (repo / "chapters" / chapter).is_dir():
            print(f"{page.name}: chapter {chapter} does not exist yet, skipped")
            continue
        executable = bin_dir / f"ch{chapter}"
        try:
            if not executable.is_file():
                raise Problem(f"{page.name}: {executable} is not built")
            text = page.read_text(encoding="utf-8")
            head, body, tail = split_page(text, page.name)
            earlier = builds_on(repo, chapter)
            earlier_rows = []
            if earlier is not None:
                earlier_exe = bin_dir / f"ch{earlier}"
                if not earlier_exe.is_file():
                    raise Problem(f"{page.name}: {earlier_exe} is not built")
                earlier_rows = list_params(earlier_exe)
            wanted = chapter_table(list_params(executable), earlier_rows, earlier)
        except Problem as problem:
            problems.append(str(problem))
            continue
        pages += 1
        if body == wanted:
            print(f"{page.name}: the table is {executable.name}'s parameters")
        elif check:
            problems.append(f"{page.name}: the table differs from {executable.name} --list-params "
                            "(scripts/param-tables.sh rewrites it):\n"
                            + "\n".join(differences(body, wanted)))
        else:
            page.write_text(head + wanted + tail, encoding="utf-8")
            print(f"{page.name}: table rewritten from {executable.name} --list-params")
    for problem in problems:
        print(f"param-tables: {problem}", file=sys.stderr)
    if pages == 0 and not problems:
        problems.append("no chapter page found")
        print(f"param-tables: no docs/NN_name.md of an existing chapter in {repo}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
