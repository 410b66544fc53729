#!/usr/bin/env bash
# The `subtask` program end to end: outputs, exit codes and error messages.
# usage: cli_test.sh SUBTASK_BINARY SOURCE_DIR
set -uo pipefail
subtask=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passed=0

check() {  # check NAME EXPECTED_EXIT PATTERN -- COMMAND...
  local name=$1 want=$2 pattern=$3
  shift 4
  "$@" >"$tmp/out" 2>&1
  local got=$?
  if [ "$got" -ne "$want" ] || ! grep -qE -- "$pattern" "$tmp/out"; then
    echo "FAIL: $name (exit $got, wanted $want; output must match /$pattern/):"
    sed 's/^/    /' "$tmp/out" | head -20
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}

check "model prints the paper's start pose" 0 '"ee_position"' -- \
  "$subtask" model "$src/robots/lwa4d.urdf" --q 0,-25,0,-35,0,0,0 --deg
/usr/bin/python3 - "$tmp/out" <<'PY' || failures=$((failures + 1))
import json, sys
d = json.load(open(sys.argv[1]))
p = d["ee_position"]
assert abs(p[0] + 0.4897) < 1e-4 and abs(p[1]) < 1e-4 and abs(p[2] - 0.7400) < 1e-4, p
assert d["joints"][0] == "arm_1_joint" and len(d["ee_rotation"]) == 9 and d["manipulability"] > 0
PY
check "model refuses a missing URDF" 2 'nowhere.urdf: cannot open the URDF file' -- \
  "$subtask" model "$tmp/nowhere.urdf"
echo '<robot name="x"><link' >"$tmp/bad.urdf"
check "model refuses malformed XML" 2 'bad.urdf: not valid XML' -- "$subtask" model "$tmp/bad.urdf"
check "model refuses a wrong joint count" 2 '--q has 2 values; the chain has 7 joints' -- \
  "$subtask" model "$src/robots/lwa4d.urdf" --q 1,2
check "unknown command" 2 "unknown command 'fly'" -- "$subtask" fly
for command in clean-shm export info model plot record recover run set-subtask sim; do
  check "help lists $command" 0 "^  $command  " -- "$subtask" --help
done

echo '{"controller": {"gain": 3}}' >"$tmp/unknown.json"
check "sim refuses an unknown key" 2 'controller.gain: unknown key' -- "$subtask" sim "$tmp/unknown.json"
echo '{"plant": {"dt": -1}}' >"$tmp/range.json"
check "sim refuses an out-of-range value" 2 'plant.dt: -1 is outside the allowed range \[1e-06, 0.1\]' -- \
  "$subtask" sim "$tmp/range.json"
check "sim refuses a missing config" 2 'cannot open the config file' -- "$subtask" sim "$tmp/none.json"
check "sim runs and writes its files" 0 '"state_sha256"' -- \
  "$subtask" sim "$src/configs/paper_sim3.json" --set duration=0.2 --out "$tmp/run"
[ -s "$tmp/run/summary.json" ] && [ "$(wc -l <"$tmp/run/timeseries.csv")" -eq 201 ] \
  || { echo "FAIL: sim output files"; failures=$((failures + 1)); }

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
