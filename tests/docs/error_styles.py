#!/usr/bin/env python3
"""One way to say that something failed (docs/development.md, "Errors"): a Result or a Status.

Fails on the older styles anywhere in engine/, render/ and python/src: a `bool f(..., std::string&
error)` or any non-const `std::string&` named for an error, a `std::string*` out-parameter, and a
function that returns its error as a string ("the error, or empty"). A record of how something
ended (RunResult, StepRecord, a solver's MinTimeSolution, run::Report) keeps its reason beside its
status: that is data, not a way to fail. usage: error_styles.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
name = r"(error|err|why|reason|problem)\w*"
styles = [
    (re.compile(r"(?<!const )std::string\s*&\s*" + name + r"\s*[,)]"), "a std::string& out-parameter for an error"),
    (re.compile(r"std::string\s*\*\s*\w+\s*[,)=]"), "a std::string* out-parameter"),
]
# a comment that documents a string return as the error ("the error, or empty", "what went wrong")
returned = re.compile(r"//.*\b(returns? (the|an|its) (error|message)|the error, or empty|or what went wrong)\b", re.I)
found = []
files = 0
for folder in ("engine", "render", "python/src"):
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".cc", ".h"):
            continue
        files += 1
        for n, line in enumerate(path.read_text(encoding="utf-8").split("\n"), 1):
            code = line.split("//")[0]
            for pattern, what in styles:
                if pattern.search(code):
                    found.append(f"{path.relative_to(root)}:{n}: {what}: {line.strip()}")
            if returned.search(line):
                found.append(f"{path.relative_to(root)}:{n}: an error returned as a string: {line.strip()}")
if files < 100:
    sys.exit(f"error_styles.py: only {files} source files under {root}")
if found:
    print("\n".join(found))
    sys.exit(1)
print(f"{files} files: failures are Results and Statuses")
