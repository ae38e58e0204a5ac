#!/usr/bin/env python3
"""No function in engine/ or render/ runs over about 80 lines (docs/development.md, "Layout").

A function here is a definition that starts at column 0 with a line holding "(" and ending in "{",
and ends at the next "}" at column 0 (the project's clang-format layout); the limit counts both
lines. usage: function_length.py SOURCE_DIR [LIMIT]
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
limit = int(sys.argv[2]) if len(sys.argv) > 2 else 90
too_long = []
for folder in ("engine", "render"):
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".cc", ".h"):
            continue
        lines = path.read_text(encoding="utf-8").split("\n")
        i = 0
        while i < len(lines):
            line = lines[i]
            if (line and not line[0].isspace() and line.rstrip().endswith("{") and "(" in line
                    and not re.match(r"(namespace|struct|class|enum|union|extern)\b", line)):
                j = i + 1
                while j < len(lines) and not lines[j].startswith("}"):
                    j += 1
                if j - i + 1 > limit:
                    too_long.append(f"{path.relative_to(root)}:{i + 1}: {j - i + 1} lines: {line.strip()[:80]}")
                i = j
            i += 1
if too_long:
    print(f"functions over {limit} lines:")
    print("\n".join(too_long))
    sys.exit(1)
print(f"no function in engine/ or render/ over {limit} lines")
