#!/usr/bin/env python3
"""The documents describe the product as it is; its history belongs in commit messages.

Fails on a date of the project's time (20xx-MM-DD from 2020 on, outside code: a scene's epoch is
data), a commit hash (7 to 40 hex digits with a letter and a digit, not a number like 1e13), an
issue number ("issue 23", "#23", "issues 46 and 47"), a story of what was tried and not landed,
and docs/performance.md over 250 lines. usage: no_history.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
documents = [root / "README.md", *sorted((root / "docs").glob("*.md"))]
date = re.compile(r"\b20[2-9]\d-[01]\d-[0-3]\d\b")
hex_word = re.compile(r"(?<![\w.+-])[0-9a-f]{7,40}(?![\w])")
number = re.compile(r"^\d+e\d+$")
issue = re.compile(r"\bissues? (\d+|#)|(?<![\w&/])#\d+\b", re.IGNORECASE)
story = re.compile(r"\bnot landed\b|\btried and (not|dropped)\b", re.IGNORECASE)
problems = []
for path in documents:
    fenced = False
    for n, line in enumerate(path.read_text(encoding="utf-8").split("\n"), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        code = fenced or line.startswith("    ")
        prose = re.sub(r"`[^`]*`", "", line) if not code else ""
        where = f"{path.relative_to(root)}:{n}"
        for m in date.finditer(prose):
            problems.append(f"{where}: a date, {m.group(0)}")
        for m in hex_word.finditer(line):
            w = m.group(0)
            if re.search(r"[a-f]", w) and re.search(r"\d", w) and not number.match(w):
                problems.append(f"{where}: a commit hash, {w}")
        for m in re.finditer(r"`([0-9]{7,12})`", line):  # a hash of digits alone, quoted as code
            problems.append(f"{where}: a commit hash, {m.group(1)}")
        for m in issue.finditer(line):
            problems.append(f"{where}: an issue number, {m.group(0)}")
        for m in story.finditer(prose):
            problems.append(f"{where}: a story of the project's history, '{m.group(0)}'")
performance = root / "docs" / "performance.md"
lines = len(performance.read_text(encoding="utf-8").split("\n"))
if lines > 250:
    problems.append(f"docs/performance.md: {lines} lines, more than 250")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(documents)} documents: no dates, hashes, issue numbers or stories; docs/performance.md {lines} lines")
