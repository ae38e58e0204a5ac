#!/usr/bin/env python3
"""The family seam holds (docs/development.md, "Adding a controller"):

1. The toy family of tests/family/drift/ is named outside its folder only on the registration lines
   that docs/development.md lists (in its "Adding a controller" section, as `file: line`).
2. The core names no controller family in its code (comments aside): engine/ and render/ outside the
   families' own folders, and python/.

Usage: family_seam.py REPO_ROOT. Exit 1 with each offending line.
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
TOY = "tests/family/drift/"
TOY_NAMES = re.compile(r"\"drift\"|family/drift|aeroform::drift|drift::|aeroform_test_drift|family_drift_test")
FAMILY_FOLDERS = ("engine/avoidance/", "engine/lqr/", "engine/thrust/", "render/lqr/", "render/thrust/")
FAMILY_WORDS = re.compile(r"\b(lqr|Lqr\w*|thrust\w*|Thrust\w*|avoid_\w+|avoidance|Avoid\w*|kLqr\w*|kThrust\w*|kAvoid\w*)\b")
SKIP_DIRS = {".git", "build", "__pycache__"}


def files(under):
    for d, dirs, names in os.walk(os.path.join(root, under)):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        for n in names:
            path = os.path.relpath(os.path.join(d, n), root)
            yield path


def registration_lines():
    """`file: line` pairs of the development guide's "Adding a controller" section."""
    text = open(os.path.join(root, "docs/development.md"), encoding="utf-8").read()
    section = text.split("## Adding a controller", 1)[1].split("\n## ", 1)[0]
    return set(re.findall(r"^\s*([\w./-]+): (.+?)\s*$", section, flags=re.M))


def code_only(line, path):
    """The line without its comment (// in C++ and CMake's #, # in Python)."""
    if path.endswith((".h", ".cc")):
        return line.split("//", 1)[0]
    if path.endswith((".py", ".txt", ".cmake", ".pyi")):
        return line.split("#", 1)[0]
    return line


problems = []
allowed = registration_lines()
for path in sorted(files(".")):
    if path.startswith((TOY, "docs/", "tests/docs/")) or not path.endswith((".h", ".cc", ".py", ".txt", ".cmake")):
        continue
    for number, line in enumerate(open(os.path.join(root, path), encoding="utf-8", errors="replace"), 1):
        if TOY_NAMES.search(code_only(line, path)) and (path, line.strip()) not in allowed:
            problems.append(f"{path}:{number}: names the toy family outside its folder: {line.strip()}")

for under in ("engine", "render", "python"):
    for path in sorted(files(under)):
        if path.startswith(FAMILY_FOLDERS) or not path.endswith((".h", ".cc", ".py", ".pyi")):
            continue
        for number, line in enumerate(open(os.path.join(root, path), encoding="utf-8"), 1):
            m = FAMILY_WORDS.search(code_only(line, path))
            if m:
                problems.append(f"{path}:{number}: the core names a family ({m.group(0)}): {line.strip()}")

for p in problems:
    print(p)
if not problems:
    print(f"the family seam holds: the toy family is named only on its {len(allowed)} registration lines, "
          "and the core names no family")
sys.exit(1 if problems else 0)
