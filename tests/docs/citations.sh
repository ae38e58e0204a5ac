#!/usr/bin/env bash
# Every citation in the project resolves inside it: `models.md §N` and `§N.M` name a section of
# docs/models.md ("## N." or "### N.M"), a file named X.md exists in docs/ or at the top, and nothing
# points outside the repository (../shared, product.md, platform.md).
# usage: citations.sh SOURCE_DIR
set -euo pipefail
cd "$1"
files=$(git ls-files 2>/dev/null | grep -E '\.(cc|h|md|toml|txt|sh|cmake|in)$|CMakeLists\.txt$' ||
        find engine render tests scenes docs cmake .ci README.md CMakeLists.txt -type f)
status=0
while IFS= read -r hit; do
  file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}; section=${rest#*:}
  number=${section##*§}
  if [[ "$number" == *.* ]]; then pattern="^### ${number} "; else pattern="^## ${number}\. "; fi
  if ! grep -Eq "$pattern" docs/models.md; then
    echo "$file:$line: models.md §$number: no such section in docs/models.md"
    status=1
  fi
done < <(grep -InoE 'models\.md`?\]?(\([a-z/.]*\))? §[0-9]+(\.[0-9]+)?' $files | sed -E 's/^([^:]*):([0-9]*):.*§/\1:\2:§/')
while IFS= read -r hit; do
  file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}; name=${rest#*:}
  if [ ! -e "docs/$name" ] && [ ! -e "$name" ]; then
    echo "$file:$line: $name: no such file in docs/ or at the top of the repository"
    status=1
  fi
done < <(grep -InoE '\b[a-z_]+\.md\b' $files | grep -v '^tests/docs/citations.sh:' | sort -u)
if grep -InE '\.\./shared|\b(product|platform)\.md\b' $files | grep -v '^tests/docs/citations.sh:'; then
  echo "the lines above point outside the repository"
  status=1
fi
[ "$status" -eq 0 ] && echo "every citation resolves ($(grep -IoE 'models\.md`?\]?(\([a-z/.]*\))? §[0-9.]+' $files | wc -l) section citations)"
exit "$status"
