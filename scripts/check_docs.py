#!/usr/bin/env python3
"""Checks the user documentation against the files committed beside it.

Run from anywhere: python3 scripts/check_docs.py [--root DIR] [--self-test]

It reads README.md, docs/*.md, agents/*/README.md and assets/models/README.md and fails
(exit 1, one line per problem: FILE:LINE: message) on:

1. A repository path that does not exist. A path is any word such as
   `docs/results/table3/report.md` or `scenes/examples/default.json`, in prose, in code or
   as a link target:
   - words whose first folder is one of the repository's top folders (TOP_DIRS below) are
     looked up from the repository root;
   - link targets, and words whose first folder exists beside the page, are looked up from
     the page's folder;
   - upper-case placeholders (NAME, TARGET, K-of-N) and `*` match anything, and `{a,b}`
     expands, so `scenes/experiments/NAME.json` passes when any such file exists;
   - generated places (build/, out/, runs/) and absolute paths are not checked;
   - a path that leaves the repository (`../shared/DESIGN.md` from the root) is an error;
   - a link to a heading (`glossary.md#the-papers-quirks`) must match a heading of that page.

2. A results table whose figures disagree with the committed file they come from. A table
   is checked when the line before it (blank lines allowed) is a comment such as

     <!-- check-table {"file": "docs/results/{key}/summary.json", "key": "result",
                       "columns": {"AEL": "overall.ael", "AER / paper": ["overall.aer", "paper.aer"]}} -->

   - "key" names the column whose cell identifies the row (default: the first column);
   - "file" is a path template, or a list of them (the first that matches is used): {key}
     is the key cell's text (markup removed), {slug} the same with every run of other
     characters than letters and digits made "_" (`pbvs:kcf` -> `pbvs_kcf`), {row} the row's
     number from 00; `*` may appear and must match exactly one file;
   - each entry of "columns" maps a header to a dotted path into the JSON file (list
     indices are numbers), or to a list of paths when the cell holds several numbers
     ("1000.0 / 428.1", "0.68 (0.30)"), or to {"file": TEMPLATE, "values": ...} for a
     column read from another file; in a path, {key}, {slug} and {row} are as above, and
     {target} is "overall" in a row whose key is "overall" and "per_target.KEY" otherwise;
   - a cell agrees when each number, as printed, is the file's value rounded to the
     printed digits ("8.2 M" is 8.2 million, "1,155" is 1155, "−" is a minus); a cell of
     "–" is skipped;
   - a row whose file is a Markdown report (a run whose summaries were not committed) is
     checked against the row of the report's table whose "match" columns equal this row's
     ("match": {"agent": "row"} pairs our header with the report's), for the columns named in
     "report_columns" ({our header: the report's header}); another file is checked for its
     existence only.

--self-test runs the check on temporary copies of the documentation and shows that it
fails, naming the edit, when a referenced file is removed and when a committed summary changes.
It never writes into the repository.
"""

import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TOP_DIRS = {"engine", "agents", "app", "python", "tests", "docs", "scripts", "scenes",
            "assets", "examples", ".ci", "cmake"}
SKIPPED_DIRS = {"build", "out", "runs", "build-sanitize"}

URL = re.compile(r"[a-z]+://\S+")
PATH = re.compile(r"(?<![\w./\-*{}~$])((?:\.\.?/)*(?:[\w.\-*]|\{[\w.,\-]*\})+"
                  r"(?:/(?:[\w.\-*]|\{[\w.,\-]*\})*)+)")
LINK = re.compile(r"\]\(([^)\s]+)\)")
PLACEHOLDER = re.compile(r"(?<![a-z])[A-Z][A-Z0-9_]*(?![a-z])")
NUMBER = re.compile(r"[-−]?\d+(?:,\d{3})*(?:\.\d+)?(?:\s?[Mk](?![A-Za-z]))?")
CHECK = re.compile(r"<!--\s*check-table\s+(.*?)-->", re.S)


def doc_files(root):
    names = ["README.md"]
    names += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    names += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "agents", "*", "README.md")))
    names.append(os.path.join("assets", "models", "README.md"))
    return [n for n in names if os.path.isfile(os.path.join(root, n))]


def expand_braces(word):
    m = re.search(r"\{([^{}]*)\}", word)
    if not m:
        return [word]
    out = []
    for alt in m.group(1).split(","):
        out += expand_braces(word[:m.start()] + alt + word[m.end():])
    return out


def exists(base, path):
    """Whether path (relative to base) exists, placeholders and globs matching anything."""
    for candidate in expand_braces(path):
        parts = [PLACEHOLDER.sub("*", part) for part in candidate.split("/")]
        pattern = os.path.join(base, *[p for p in parts if p])
        if any(ch in pattern for ch in "*?["):
            if not glob.glob(pattern):
                return False
        elif not os.path.exists(pattern):
            return False
    return True


def clean_word(word):
    word = word.split("#")[0]
    word = re.sub(r":\d+$", "", word)
    while word and word[-1] in ".,;:":
        word = word[:-1]
    return word


def anchors(path):
    """GitHub's anchors for the headings of a Markdown file."""
    out = set()
    with open(path, encoding="utf-8") as f:
        in_code = False
        for line in f:
            if line.startswith("```"):
                in_code = not in_code
            elif not in_code and line.startswith("#"):
                title = line.lstrip("#").strip().lower()
                out.add(re.sub(r"[^\w\- ]", "", title).replace(" ", "-"))
    return out


def check_anchor(root, doc, link, problems, lineno):
    target, _, anchor = link.partition("#")
    path = os.path.join(root, doc) if not target else os.path.normpath(
        os.path.join(os.path.dirname(os.path.join(root, doc)), target))
    if anchor and path.endswith(".md") and os.path.isfile(path) and anchor not in anchors(path):
        problems.append(f"{doc}:{lineno}: {link}: no heading with that anchor")


def check_path(root, doc, word, is_link, problems, lineno):
    word = clean_word(word)
    if not word or "/" not in word and not is_link:
        return
    doc_dir = os.path.dirname(os.path.join(root, doc))
    if word.startswith("../") or word.startswith("./") or is_link:
        target = os.path.normpath(os.path.join(doc_dir, word))
        if os.path.relpath(target, root).startswith(".."):
            problems.append(f"{doc}:{lineno}: {word} points outside the repository")
            return
        rel = os.path.relpath(target, root)
        if rel.split("/")[0] in SKIPPED_DIRS:
            return
        if not exists(root, rel):
            problems.append(f"{doc}:{lineno}: {word} does not exist")
        return
    first = word.split("/")[0]
    if first in SKIPPED_DIRS:
        return
    if first in TOP_DIRS:
        if not exists(root, word):
            problems.append(f"{doc}:{lineno}: {word} does not exist")
    elif first and os.path.isdir(os.path.join(doc_dir, first)) and doc_dir != root:
        if not exists(doc_dir, word):
            problems.append(f"{doc}:{lineno}: {word} does not exist")


def check_paths(root, doc, text, problems):
    for lineno, line in enumerate(text.splitlines(), 1):
        if "check-table" in line:
            continue  # templates, checked with their table
        links = LINK.findall(line)
        for link in links:
            if URL.match(link) or link.startswith("mailto:"):
                continue
            if link.startswith("#"):
                check_anchor(root, doc, link, problems, lineno)
                continue
            check_path(root, doc, link, True, problems, lineno)
            check_anchor(root, doc, link, problems, lineno)
        stripped = URL.sub(" ", LINK.sub("] ", line))
        for word in PATH.findall(stripped):
            check_path(root, doc, word, False, problems, lineno)


def cell_text(cell):
    return cell.replace("**", "").replace("`", "").strip()


def split_row(line):
    line = line.strip()
    if line.startswith("|"):
        line = line[1:]
    if line.endswith("|") and not line.endswith("\\|"):
        line = line[:-1]
    return [c.replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)]


def numbers(cell):
    out = []
    for m in NUMBER.finditer(cell):
        text = m.group(0).replace("−", "-").replace(",", "")
        scale = 1.0
        if text.endswith("M"):
            scale, text = 1e6, text[:-1].strip()
        elif text.endswith("k"):
            scale, text = 1e3, text[:-1].strip()
        digits = len(text.split(".")[1]) if "." in text else 0
        out.append((float(text) * scale, 0.5 * 10 ** -digits * scale))
    return out


def fill(template, key, row):
    return (template.replace("{key}", key).replace("{slug}", re.sub(r"[^A-Za-z0-9]+", "_", key))
            .replace("{row}", f"{row:02d}"))


def lookup(data, path):
    for part in path.split("."):
        if isinstance(data, list):
            data = data[int(part)]
        else:
            data = data[part]
    return data


def report_rows(path):
    """The rows of a Markdown report's tables, each as {header: cell}."""
    rows, header = [], None
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.lstrip().startswith("|"):
                header = None
                continue
            cells = [cell_text(c) for c in split_row(line)]
            if header is None:
                header = cells
            elif not all(re.fullmatch(r":?-+:?", c) for c in cells) and len(cells) == len(header):
                rows.append(dict(zip(header, cells)))
    return rows


def check_report_cell(root, doc, lineno, spec, header, cells, name, cell, path, problems):
    """A cell whose row comes from a report's table: the row whose "match" columns equal ours."""
    ours = dict(zip(header, cells))
    wanted = {theirs: ours[mine] for mine, theirs in spec.get("match", {}).items()}
    found = [r for r in report_rows(path) if all(r.get(k) == v for k, v in wanted.items())]
    where = os.path.relpath(path, root)
    if len(found) != 1:
        problems.append(f"{doc}:{lineno}: {len(found)} rows of {where} match {wanted}")
        return
    theirs = found[0].get(spec["report_columns"][name])
    if theirs is None:
        problems.append(f"{doc}:{lineno}: {where} has no column \"{spec['report_columns'][name]}\"")
        return
    shown, expected = numbers(cell), numbers(theirs)
    if not shown or not expected:
        if shown or expected:
            problems.append(f"{doc}:{lineno}: column \"{name}\" shows {cell!r}, {where} {theirs!r}")
        return
    (value, tolerance), (other, other_tolerance) = shown[0], expected[0]
    if abs(value - other) > tolerance + other_tolerance + 1e-9 * max(1.0, abs(other)):
        problems.append(f"{doc}:{lineno}: column \"{name}\" shows {value:g}, but {where} has {other:g}")


def check_table(root, doc, spec_text, lines, start, problems):
    lineno = start + 1
    try:
        spec = json.loads(spec_text)
    except json.JSONDecodeError as e:
        problems.append(f"{doc}:{lineno}: check-table comment is not JSON ({e})")
        return
    i = start
    while i < len(lines) and not lines[i].lstrip().startswith("|"):
        if lines[i].strip() and i > start:
            break
        i += 1
    if i >= len(lines) or not lines[i].lstrip().startswith("|"):
        problems.append(f"{doc}:{lineno}: check-table comment is not followed by a table")
        return
    header = [cell_text(c) for c in split_row(lines[i])]
    columns = spec.get("columns", {})
    key_col = header.index(spec["key"]) if "key" in spec and spec["key"] in header else 0
    if "key" in spec and spec["key"] not in header:
        problems.append(f"{doc}:{i + 1}: the table has no column \"{spec['key']}\"")
        return
    for name in columns:
        if name not in header:
            problems.append(f"{doc}:{i + 1}: the table has no column \"{name}\"")
            return
    cache = {}
    row = -1
    for j in range(i + 2, len(lines)):
        line = lines[j]
        if not line.lstrip().startswith("|"):
            break
        cells = [cell_text(c) for c in split_row(line)]
        if len(cells) != len(header):
            problems.append(f"{doc}:{j + 1}: row has {len(cells)} cells, the header {len(header)}")
            continue
        key = cells[key_col]
        row += 1
        target = "overall" if key.lower() == "overall" else "per_target." + key
        for name, col in columns.items():
            cell = cells[header.index(name)]
            if cell in ("–", "-", ""):
                continue
            templates = col.get("file", spec.get("file")) if isinstance(col, dict) else spec.get("file")
            values = col.get("values") if isinstance(col, dict) else col
            if templates is None:
                problems.append(f"{doc}:{j + 1}: no file for column \"{name}\"")
                continue
            matches, pattern = [], ""
            for template in templates if isinstance(templates, list) else [templates]:
                pattern = os.path.join(root, fill(template, key, row))
                matches = sorted(glob.glob(pattern))
                if matches:
                    break
            if len(matches) != 1:
                what = "no file matches" if not matches else f"{len(matches)} files match"
                problems.append(f"{doc}:{j + 1}: {what} {os.path.relpath(pattern, root)} (column \"{name}\")")
                continue
            path = matches[0]
            if path.endswith(".md"):
                if "report_columns" in spec and name in spec["report_columns"]:
                    check_report_cell(root, doc, j + 1, spec, header, cells, name, cell, path, problems)
                continue
            if not path.endswith(".json"):
                continue
            if path not in cache:
                with open(path, encoding="utf-8") as f:
                    cache[path] = json.load(f)
            paths = values if isinstance(values, list) else [values]
            shown = numbers(cell)
            if len(shown) < len(paths):
                problems.append(f"{doc}:{j + 1}: column \"{name}\" shows {len(shown)} numbers, "
                                f"expected {len(paths)} ({cell})")
                continue
            for (value, tolerance), value_path in zip(shown, paths):
                value_path = fill(value_path.replace("{target}", target), key, row)
                try:
                    expected = float(lookup(cache[path], value_path))
                except (KeyError, IndexError, ValueError, TypeError):
                    problems.append(f"{doc}:{j + 1}: {os.path.relpath(path, root)} has no {value_path}")
                    continue
                if abs(value - expected) > tolerance + 1e-9 * max(1.0, abs(expected)):
                    problems.append(f"{doc}:{j + 1}: column \"{name}\" shows {value:g}, but "
                                    f"{os.path.relpath(path, root)} {value_path} is {expected:g}")


def check(root):
    problems = []
    tables = 0
    for doc in doc_files(root):
        with open(os.path.join(root, doc), encoding="utf-8") as f:
            text = f.read()
        check_paths(root, doc, text, problems)
        lines = text.splitlines()
        for m in CHECK.finditer(text):
            end_line = text.count("\n", 0, m.end())
            check_table(root, doc, m.group(1), lines, end_line + 1, problems)
            tables += 1
    return problems, tables


def self_test(root):
    """Runs the check on temporary copies: it passes, then fails after each of two edits."""
    def run(tree):
        return subprocess.run([sys.executable, os.path.abspath(__file__), "--root", tree],
                              capture_output=True, text=True)

    with tempfile.TemporaryDirectory(prefix="check_docs_") as tmp:
        tree = os.path.join(tmp, "repo")
        os.mkdir(tree)
        for entry in os.listdir(root):
            if entry in SKIPPED_DIRS or entry == ".git":
                continue
            src = os.path.join(root, entry)
            if entry in ("docs", "README.md"):
                (shutil.copytree if os.path.isdir(src) else shutil.copy2)(src, os.path.join(tree, entry))
            else:
                os.symlink(src, os.path.join(tree, entry))
        # The unchanged copy may have problems of its own (the plain check reports them); each
        # edit below must add one that names what was edited.
        first = run(tree)
        # A referenced result file removed.
        victim = os.path.join(tree, "docs", "results", "bench", "fresh_machine_demo.txt")
        os.rename(victim, victim + ".gone")
        removed = run(tree)
        os.rename(victim + ".gone", victim)
        # A committed summary changed.
        summary = os.path.join(tree, "docs", "results", "table2_dqn_rgbd_ensemble", "summary.json")
        with open(summary, encoding="utf-8") as f:
            data = json.load(f)
        data["overall"]["aer"] += 1.0
        with open(summary, "w", encoding="utf-8") as f:
            json.dump(data, f)
        changed = run(tree)
        ok = True
        for name, result, needle in (("removing docs/results/bench/fresh_machine_demo.txt", removed, "fresh_machine_demo.txt"),
                                     ("changing a summary's AER", changed, "overall.aer")):
            if result.returncode != 1 or needle not in result.stdout or needle in first.stdout:
                print(f"self-test: {name} did not make the check fail:\n{result.stdout}{result.stderr}")
                ok = False
            else:
                line = next(l for l in result.stdout.splitlines() if needle in l)
                print(f"self-test: {name} fails as it should: {line}")
        return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    if args.self_test:
        return self_test(root)
    problems, tables = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) in the documentation")
        return 1
    print(f"documentation: every path exists, {tables} results tables match their files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
