#!/usr/bin/env python3
"""Check that every code block of the tutorials equals the region of the file it names.

A fenced block that shows code names its source in the info string:

    ```cpp file=docs/examples/coverage_bonus.cpp region=rule
    ```yaml file=docs/examples/coverage-study.yaml lines=3-12

`region=NAME` is the text strictly between two lines that contain `[tutorial:NAME]` (a
comment in the file's own language: `// [tutorial:NAME]`, `# [tutorial:NAME]`); `lines=A-B`
is lines A to B inclusive, counted from 1; neither means the whole file. Paths are relative to
the repository root. Blocks in cpp, cmake, yaml and python must name a file; shell commands
and program output may be written inline. Exit status 1 lists every block that differs.

Usage: check_snippets.py REPOSITORY_ROOT TUTORIAL.md...
"""
import os
import re
import sys

FENCE = re.compile(r"^```(?!`)(\S*)(.*)$")
MUST_NAME_A_FILE = {"cpp", "c++", "cmake", "yaml", "python", "py"}


def source_region(root, attributes, where):
    path = os.path.join(root, attributes["file"])
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as error:
        raise ValueError("%s: cannot read %s (%s)" % (where, attributes["file"], error))
    if "region" in attributes:
        marker = "[tutorial:%s]" % attributes["region"]
        found = [i for i, line in enumerate(lines) if marker in line]
        if len(found) != 2:
            raise ValueError("%s: %s has %d lines with %s; expected 2" %
                             (where, attributes["file"], len(found), marker))
        return lines[found[0] + 1:found[1]]
    if "lines" in attributes:
        match = re.fullmatch(r"(\d+)-(\d+)", attributes["lines"])
        if not match:
            raise ValueError("%s: lines=%s is invalid; expected A-B" % (where, attributes["lines"]))
        first, last = int(match.group(1)), int(match.group(2))
        if not 1 <= first <= last <= len(lines):
            raise ValueError("%s: lines=%s is outside %s (%d lines)" %
                             (where, attributes["lines"], attributes["file"], len(lines)))
        return lines[first - 1:last]
    return lines


def check(root, markdown):
    problems = []
    checked = 0
    with open(markdown) as f:
        text = f.read().splitlines()
    i = 0
    while i < len(text):
        match = FENCE.match(text[i])
        if not match:
            i += 1
            continue
        language, rest = match.group(1), match.group(2)
        start = i
        i += 1
        body = []
        while i < len(text) and text[i] != "```":
            body.append(text[i])
            i += 1
        i += 1
        where = "%s:%d" % (markdown, start + 1)
        attributes = dict(re.findall(r"(\w+)=(\S+)", rest))
        if "file" not in attributes:
            if language in MUST_NAME_A_FILE:
                problems.append("%s: a %s block must name its source (file=...)" %
                                (where, language))
            continue
        try:
            expected = source_region(root, attributes, where)
        except ValueError as error:
            problems.append(str(error))
            continue
        checked += 1
        if body != expected:
            problems.append("%s: the block differs from %s%s; it should read:\n%s" %
                            (where, attributes["file"],
                             "".join(" %s=%s" % (k, attributes[k])
                                     for k in ("region", "lines") if k in attributes),
                             "\n".join(expected)))
    return checked, problems


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    root = argv[0]
    failures = []
    for markdown in argv[1:]:
        checked, problems = check(root, markdown)
        print("%s: %d blocks checked" % (markdown, checked))
        failures += problems
    for problem in failures:
        print(problem, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
