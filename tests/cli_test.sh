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
# The start pose docs/topics.md gives a trajectory node in another language, to the bit.
"$subtask" sim "$src/configs/paper_sim1.json" --set duration=0.002 --out "$tmp/p0" >/dev/null 2>&1 ||
  { echo "FAIL: sim for p0"; failures=$((failures + 1)); }
/usr/bin/python3 - "$tmp/out" "$src/docs/topics.md" "$tmp/p0/timeseries.csv" <<'PY' || failures=$((failures + 1))
import csv, json, re, sys
d = json.load(open(sys.argv[1]))
doc = open(sys.argv[2]).read()
p0 = [float(v) for v in re.search(r"p0 = \((.*)\) m", doc).group(1).split(",")]
R0 = [float(v) for v in re.search(r"R0 = \((.*)\)   \(w, x, y, z\)", doc).group(1).split(",")]
assert d["ee_position"] == p0, (d["ee_position"], p0)
assert d["ee_quaternion_wxyz"] == R0, (d["ee_quaternion_wxyz"], R0)
row = next(csv.DictReader(open(sys.argv[3])))
assert [float(row[f"x_d_{i}"]) for i in range(3)] == p0, row   # the trajectory's set point 0
PY
check "model refuses a missing URDF" 2 'nowhere.urdf: cannot open the URDF file' -- \
  "$subtask" model "$tmp/nowhere.urdf"
echo '<robot name="x"><link' >"$tmp/bad.urdf"
check "model refuses malformed XML" 2 'bad.urdf: not valid XML' -- "$subtask" model "$tmp/bad.urdf"
check "model refuses a wrong joint count" 2 '--q has 2 values; the chain has 7 joints' -- \
  "$subtask" model "$src/robots/lwa4d.urdf" --q 1,2
check "unknown command" 2 "unknown command 'fly'" -- "$subtask" fly
for command in clean-shm export info model plot record recover run security set-subtask sim; do
  check "help lists $command" 0 "^  $command  " -- "$subtask" --help
done

# streams NAME EXPECTED_EXIT STDOUT_PATTERN STDERR_PATTERN -- COMMAND...: as check, with each
# stream matched on its own ('^$': must be empty).
streams() {
  local name=$1 want=$2 out_pattern=$3 err_pattern=$4
  shift 5
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ] || ! grep -qE -- "$out_pattern" <(cat "$tmp/out"; [ -s "$tmp/out" ] || echo) ||
     ! grep -qE -- "$err_pattern" <(cat "$tmp/err"; [ -s "$tmp/err" ] || echo) ||
     { [ "$out_pattern" = '^$' ] && [ -s "$tmp/out" ]; } || { [ "$err_pattern" = '^$' ] && [ -s "$tmp/err" ]; }; then
    echo "FAIL: $name (exit $got, wanted $want; stdout /$out_pattern/, stderr /$err_pattern/):"
    sed 's/^/    out: /' "$tmp/out" | head -10
    sed 's/^/    err: /' "$tmp/err" | head -10
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}
# One parser for every command and node: --help on stdout with exit 0; a usage error on stderr
# with exit 2 and a one-line hint.
bin=$(dirname "$subtask")
for command in clean-shm export info model plot record recover run "security init" set-subtask sim; do
  streams "$command --help" 0 "^Usage: subtask $command" '^$' -- "$subtask" $command --help
  streams "help $command" 0 "^Usage: subtask $command" '^$' -- "$subtask" help $command
  streams "$command with a wrong option" 2 '^$' "^Run 'subtask $command --help' for its usage[.]$" -- \
    "$subtask" $command --no-such-option
done
for node in plant_node controller_node trajectory_node; do
  streams "$node --help" 0 "^Usage: $node" '^$' -- "$bin/$node" --help
  streams "$node --version" 0 "^$node [0-9]+[.][0-9]+[.][0-9]+" '^$' -- "$bin/$node" --version
  streams "$node without a config" 2 '^$' "^$node: --config is required" -- "$bin/$node"
done
streams "--version" 0 '^subtask [0-9]+[.][0-9]+[.][0-9]+( [(]git [0-9a-f]+.*[)])?$' '^$' -- "$subtask" --version
streams "no command" 2 '^$' "A subcommand is required" -- "$subtask"
streams "help for a command that is none" 2 '^$' "'subtask' has no command 'fly'" -- "$subtask" help fly
streams "a number that is none" 2 '^$' "--kp = abc" -- "$subtask" set-subtask none --kp abc
streams "an unknown subtask" 2 '^$' "NAME: fly not in" -- "$subtask" set-subtask fly
streams "record refuses an unknown topic before it makes a file" 2 '^$' "--topics: joint_stat not in" -- \
  "$subtask" record --topics joint_stat --out "$tmp/never.mcap"
[ ! -e "$tmp/never.mcap" ] || { echo "FAIL: record left a file behind"; failures=$((failures + 1)); }

echo '{"controller": {"gain": 3}}' >"$tmp/unknown.json"
check "sim refuses an unknown key" 2 'controller.gain: unknown key' -- "$subtask" sim "$tmp/unknown.json"
echo '{"plant": {"dt": -1}}' >"$tmp/range.json"
check "sim refuses an out-of-range value" 2 'plant.dt: -1 is outside the allowed range \[1e-06, 0.1\]' -- \
  "$subtask" sim "$tmp/range.json"
check "security init refuses an unknown role" 2 "--owner pilot=root: expected ROLE=USER" -- \
  "$subtask" security init "$tmp/sec" --owner pilot=root
check "security init refuses an unknown user" 2 "no user 'no-such-user' on this host" -- \
  "$subtask" security init "$tmp/sec" --owner plant=no-such-user
# Nesting 100,000 deep (under the 1 MiB cap) is refused by every program that reads a config,
# before anything walks it (it crashed the serializer once).
/usr/bin/python3 -c 'print("{\"x\": " + "[" * 100000 + "]" * 100000 + "}")' >"$tmp/deep.json"
bin=$(dirname "$subtask")
for program in "$subtask sim" "$subtask run" "$subtask set-subtask none --config" "$subtask record --out $tmp/deep.mcap --config" \
               "$bin/plant_node --config" "$bin/controller_node --config" "$bin/trajectory_node --config"; do
  check "${program##*/} refuses a config nested too deep" 2 'deep.json: nested deeper than 32 levels' -- $program "$tmp/deep.json"
done
check "sim refuses a missing config" 2 'cannot open the config file' -- "$subtask" sim "$tmp/none.json"
check "sim runs and writes its files" 0 '"state_sha256"' -- \
  "$subtask" sim "$src/configs/paper_sim3.json" --set duration=0.2 --out "$tmp/run"
[ -s "$tmp/run/summary.json" ] && [ "$(wc -l <"$tmp/run/timeseries.csv")" -eq 201 ] \
  || { echo "FAIL: sim output files"; failures=$((failures + 1)); }

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
