#!/usr/bin/env bash
# Programs are a page and files one idea: no main (apps/*.cpp) over 120
# lines, no other source file (*.h, *.cc, *.cpp, tests and benches too)
# over 450. Usage: file_lengths.sh SOURCE_DIR. Exit 1 and one line per file.
set -u
cd "${1:?usage: file_lengths.sh SOURCE_DIR}" || exit 2
mapfile -t files < <(git ls-files '*.h' '*.cc' '*.cpp' 2>/dev/null || find . -path ./build -prune -o \( -name '*.h' -o -name '*.cc' -o -name '*.cpp' \) -print)
long=0
for f in "${files[@]}"; do
  f=${f#./}
  n=$(wc -l <"$f")
  limit=450
  case "$f" in apps/*.cpp) limit=120;; esac
  if [ "$n" -gt "$limit" ]; then
    echo "$f: $n lines (at most $limit)"
    long=$((long + 1))
  fi
done
echo "file_lengths: ${#files[@]} files, $long too long"
[ $long -eq 0 ]
