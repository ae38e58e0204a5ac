#!/usr/bin/env python3
"""No function in engine/, render/ or python/ runs over 80 lines (docs/development.md, "Short functions").

The extents are universal-ctags' (its `end` field), which reads a definition from its first line
(a signature wrapped over several lines included) to its closing brace, or for Python to its last
statement; lambdas count in the function that holds them. usage: function_length.py SOURCE_DIR [LIMIT]
"""
import json
import pathlib
import shutil
import subprocess
import sys

root = pathlib.Path(sys.argv[1])
limit = int(sys.argv[2]) if len(sys.argv) > 2 else 80
ctags = shutil.which("ctags")
if not ctags or "Universal Ctags" not in subprocess.run([ctags, "--version"], capture_output=True, text=True).stdout:
    sys.exit("function_length.py needs universal-ctags (Debian: apt-get install universal-ctags)")
folders = [str(root / f) for f in ("engine", "render", "python")]
out = subprocess.run(
    [ctags, "--output-format=json", "--fields=+ne", "--languages=C++,Python", "--langmap=C++:+.h",
     "--kinds-C++=f", "--kinds-Python=fm", "-R", "-f", "-", *folders],
    capture_output=True, text=True, check=True).stdout
functions = 0
too_long = []
for line in out.splitlines():
    tag = json.loads(line)
    if tag.get("_type") != "tag" or "end" not in tag:
        continue
    functions += 1
    length = tag["end"] - tag["line"] + 1
    if length > limit:
        where = pathlib.Path(tag["path"]).resolve().relative_to(root.resolve())
        scope = tag.get("scope", "")
        too_long.append(f"{where}:{tag['line']}: {length} lines: {scope + '::' if scope else ''}{tag['name']}")
if functions < 500:  # the check itself broken (ctags reads nothing): fail rather than pass
    sys.exit(f"function_length.py: ctags found only {functions} functions under {', '.join(folders)}")
if too_long:
    print(f"functions over {limit} lines:")
    print("\n".join(sorted(too_long)))
    sys.exit(1)
print(f"none of {functions} functions in engine/, render/ and python/ is over {limit} lines")
