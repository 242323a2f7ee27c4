#!/usr/bin/env bash
# Every repository path that a doc or a comment cites exists: README.md,
# docs/*.md, bench/results/*.md and the sources, scripts and build files.
# A candidate is a token with a slash whose first part is a top-level entry
# of the repository, or one it had before ($former).
# It exists if the path does, or, for a stem such as dds/dds_bus, if a
# file stem.h/.cc/.cpp/.sh/.md/.txtpb does; "x.{h,cc}" and "x.h/.cc" check
# both. Build outputs (build/...), run folders (runs/...), absolute paths,
# URLs, templates (<id>) and globs are skipped. Markdown links and their
# #anchors (GitHub's heading slugs) are checked too.
# Usage: cited_paths.sh SOURCE_DIR. Exit 1 and one line per miss.
set -u
cd "${1:?usage: cited_paths.sh SOURCE_DIR}" || exit 2
mapfile -t files < <(git ls-files 2>/dev/null | grep -E '(\.(md|h|cc|cpp|sh|proto|idl|txt|txtpb|yaml|xml)|Dockerfile)$' |
                     grep -v '^docs/results/data/' || true)
[ ${#files[@]} -gt 0 ] || mapfile -t files < <(find . -path ./build -prune -o -type f \( -name '*.md' -o -name '*.h' -o -name '*.cc' -o -name '*.cpp' -o -name '*.sh' \) -print | sed 's|^\./||')
former="common"
tops=" $(ls -A | tr "\n" " ") $former "
exists() {
  local p=$1 e
  [ -e "$p" ] && return 0
  for e in h cc cpp sh md txtpb; do [ -e "$p.$e" ] && return 0; done
  return 1
}
missing=0 paths=0 links=0
for f in "${files[@]}"; do
  while IFS=: read -r line tok; do
    tok=${tok%.}; tok=${tok%,}; tok=${tok%:}; tok=${tok%)}
    case "$tok" in
      build*/*|runs/*|/*|*//*|../*|http*|*'<'*|*'>'*|*'*'*) continue;;
    esac
    tok=${tok#./}
    [ -n "$tok" ] || continue
    first=${tok%%/*}
    p=${tok%/}
    case "$tops" in
      *" $first "*) ;;
      *) continue;;
    esac
    paths=$((paths + 1))
    case "$p" in
      *.{*,*})  # x.{h,cc}
        stem=${p%%.\{*}; exts=${p#*\{}; exts=${exts%\}}; ok=1
        for ext in ${exts//,/ }; do [ -e "$stem.$ext" ] || ok=0; done
        [ $ok = 1 ] && continue;;
      */*.*/.*)  # x.h/.cc
        base=${p%/.*}; stem=${base%.*}; ok=1
        for ext in ${base##*.} ${p##*/.}; do [ -e "$stem.$ext" ] || ok=0; done
        [ $ok = 1 ] && continue;;
      *) exists "$p" && continue;;
    esac
    echo "$f:$line cites $tok, which is not in the repository"
    missing=$((missing + 1))
  done < <(grep -noE '[A-Za-z0-9_.-]+(/[A-Za-z0-9_.<>*{},-]*)+' "$f")
  # A document named without a folder (README.md) is one of the tree's.
  while IFS=: read -r line tok; do
    name=${tok##*[^A-Za-z0-9_.-]}
    paths=$((paths + 1))
    printf '%s\n' "${files[@]}" | grep -qE "(^|/)${name//./\\.}\$" && continue
    echo "$f:$line cites $name, which is not in the repository"
    missing=$((missing + 1))
  done < <(grep -noE '(^|[^A-Za-z0-9_./-])[A-Za-z0-9_-]+\.md\b' "$f")
  case "$f" in *.md) ;; *) continue;; esac
  d=$(dirname "$f")
  while IFS=: read -r line link; do
    target=${link%%#*}; anchor=""; [ "$target" != "$link" ] && anchor=${link#*#}
    case "$target" in http*|mailto:*) continue;; esac
    links=$((links + 1))
    t="$d/$target"; [ -z "$target" ] && t=$f
    if [ ! -e "$t" ]; then
      echo "$f:$line links to $link, which is not in the repository"; missing=$((missing + 1)); continue
    fi
    if [ -n "$anchor" ] && [ -f "$t" ] &&
       ! grep -E '^#+ ' "$t" | sed -E 's/^#+ //' | tr 'A-Z' 'a-z' | sed -E 's/[^a-z0-9 _-]//g; s/ /-/g' |
         grep -qx -- "$anchor"; then
      echo "$f:$line links to $link: $t has no such heading"; missing=$((missing + 1))
    fi
  done < <(grep -noE '\]\([^)]+\)' "$f" | sed -E 's/:\]\(/:/; s/\)$//')
done
echo "cited_paths: ${#files[@]} files, $paths cited paths, $links links, $missing missing"
[ $missing -eq 0 ]
