#!/usr/bin/env bash
# Mutation testing: plants each single-line bug of tests/mutation/mutants.tsv in turn, rebuilds
# (in build-mutation/), runs the tests of its scope, restores the file and says whether the tests
# killed it. Too slow for every CI run (about a minute a mutant on 2 cores): run it before
# resolving an issue that touches these files, and give the score in the note.
# usage: tests/mutation/run.sh [ID...]    (no ID: every mutant)
set -uo pipefail
cd "$(dirname "$0")/../.."
table=tests/mutation/mutants.tsv
build=build-mutation
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSUBTASK_BUILD_BENCH=OFF >/dev/null || exit 1
cmake --build "$build" -j"$(nproc)" >/dev/null || { echo "the unmutated tree does not build"; exit 1; }

backup=$(mktemp)
current=""
restore() { [ -n "$current" ] && cp "$backup" "$current"; current=""; }
trap 'restore; rm -f "$backup"' EXIT
trap 'exit 130' INT TERM

killed=0 survived=0 invalid=0
while IFS=$'\t' read -r id file from to scope; do
  [[ -z "$id" || "$id" == \#* ]] && continue
  if [ $# -gt 0 ] && [[ " $* " != *" $id "* ]]; then continue; fi
  count=$(/usr/bin/python3 -c 'import sys; print(open(sys.argv[1]).read().count(sys.argv[2]))' "$file" "$from")
  if [ "$count" != 1 ]; then
    echo "INVALID   $id: the text occurs $count times in $file (update the table)"
    invalid=$((invalid + 1))
    continue
  fi
  cp "$file" "$backup"
  current=$file
  /usr/bin/python3 -c 'import sys; p, a, b = sys.argv[1:]; s = open(p).read(); open(p, "w").write(s.replace(a, b))' \
    "$file" "$from" "$to"
  if ! cmake --build "$build" -j"$(nproc)" >/dev/null 2>&1; then
    echo "INVALID   $id: does not compile"
    invalid=$((invalid + 1))
  else
    filter=(-E 'dds_|recording_')
    [ "$scope" = recording ] && filter=(-R 'recording_|config_|RunConfig|cli_')
    [ "$scope" = dds ] && filter=(-R 'dds_watchdog')
    if ctest --test-dir "$build" "${filter[@]}" -j"$(nproc)" --timeout 300 --stop-on-failure >"$build/mutant_$id.log" 2>&1; then
      echo "SURVIVED  $id ($file)"
      survived=$((survived + 1))
    else
      first=$(grep -m1 -oE '[0-9]+ - [^ ]+ \(Failed|Timeout\)' "$build/mutant_$id.log" | head -1)
      [ -z "$first" ] && first=$(grep -m1 -E '\*\*\*Failed|\*\*\*Timeout' "$build/mutant_$id.log" | sed 's/ \+/ /g')
      echo "killed    $id by ${first:-a failing test}"
      killed=$((killed + 1))
    fi
  fi
  restore
done <"$table"
cmake --build "$build" -j"$(nproc)" >/dev/null 2>&1  # leave the build unmutated
total=$((killed + survived))
echo "mutation score: $killed of $total killed, $survived survived, $invalid invalid"
[ "$survived" -eq 0 ] && [ "$invalid" -eq 0 ]
