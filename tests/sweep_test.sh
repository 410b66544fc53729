#!/usr/bin/env bash
# `subtask sweep` end to end: the grid, points equal to `subtask sim` bit for bit although run in
# parallel threads, resuming where a sweep stopped, as the tasks of a job array, and its refusals.
# usage: sweep_test.sh SUBTASK_BINARY SOURCE_DIR
set -uo pipefail
subtask=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/common.sh"
cfg=$src/configs/paper_sim3.json
# 3 x 2 points; a per-joint K_N holds commas of its own. k = 5000 leaves a speed limit at once.
sets=(--set duration=0.5 --set controller.k=0,50,5000 --set 'controller.K_N=100,[100,100,100,100,100,100,50]')
"$subtask" sweep "$cfg" "${sets[@]}" --out "$tmp/s" --jobs 2 >"$tmp/out" 2>"$tmp/err" \
  || fail "the sweep exited $?: $(cat "$tmp/err")"
grep -q '6 points: 0 done before, 6 to run on 2 workers' "$tmp/err" || fail "progress: $(cat "$tmp/err")"
/usr/bin/python3 - "$subtask" "$cfg" "$tmp/s" <<'PY' || fail "the sweep's table"
import csv, json, os, subprocess, sys
subtask, cfg, out = sys.argv[1:]
rows = list(csv.DictReader(open(f"{out}/sweep.csv")))
assert [(r["controller.k"], r["controller.K_N"]) for r in rows] == [
    (k, kn) for k in ("0", "50", "5000") for kn in ("100", "[100,100,100,100,100,100,50]")], rows
for r in rows:
    name = f"controller.k={r['controller.k']},controller.K_N={r['controller.K_N']}"
    summary = json.load(open(f"{out}/{name}/summary.json"))
    assert summary["state_sha256"] == r["state_sha256"] and os.path.getsize(f"{out}/{name}/timeseries.csv") > 0
    sim = subprocess.run([subtask, "sim", cfg, "--quiet", "--set", "duration=0.5", "--set", f"controller.k={r['controller.k']}",
                          "--set", f"controller.K_N={r['controller.K_N']}"], capture_output=True, text=True)
    assert json.loads(sim.stdout)["state_sha256"] == r["state_sha256"], (name, "differs from subtask sim")
    assert r["safe"] == ("no" if r["controller.k"] == "5000" else "yes"), r
    assert sim.returncode == (3 if r["controller.k"] == "5000" else 0)
    assert float(r["max_error_mm"]) == max(summary["max_abs_error_mm"])
# k = 0 is min_motion (g = 0): the same bits as the min_motion subtask.
sim = subprocess.run([subtask, "sim", cfg, "--quiet", "--set", "duration=0.5", "--set", "controller.subtask=min_motion"],
                     capture_output=True, text=True)
assert json.loads(sim.stdout)["state_sha256"] == rows[0]["state_sha256"]
md = open(f"{out}/sweep.md").read()
assert "Every point with `duration=0.5`." in md and md.count("\n| ") == 7, md
for metric in list(rows[0])[2:-2]:
    assert os.path.getsize(f"{out}/sweep_{metric}.png") > 10000, metric
PY
cp "$tmp/s/sweep.csv" "$tmp/before.csv"

# Resumed: a point without its summary, one with half of it and one with a JSON file that is no
# summary run again; the others do not.
rm "$tmp/s/controller.k=0,controller.K_N=100/summary.json"
head -c 100 "$tmp/s/controller.k=50,controller.K_N=100/summary.json" >"$tmp/half"
mv "$tmp/half" "$tmp/s/controller.k=50,controller.K_N=100/summary.json"
echo '{"state_sha256": "0"}' >"$tmp/s/controller.k=0,controller.K_N=[100,100,100,100,100,100,50]/summary.json"
touch -d '2000-01-01' "$tmp/s/controller.k=5000,controller.K_N=100/summary.json"
"$subtask" sweep "$cfg" "${sets[@]}" --out "$tmp/s" >"$tmp/out" 2>"$tmp/err" || fail "the resumed sweep exited $?: $(cat "$tmp/err")"
grep -q '6 points: 3 done before, 3 to run' "$tmp/err" || fail "resuming: $(cat "$tmp/err")"
[ "$(stat -c %Y "$tmp/s/controller.k=5000,controller.K_N=100/summary.json")" = "$(date -d 2000-01-01 +%s)" ] \
  || fail "a finished point ran again"
cmp -s "$tmp/before.csv" "$tmp/s/sweep.csv" || fail "the resumed sweep's table differs: $(diff "$tmp/before.csv" "$tmp/s/sweep.csv")"

# A job array: every point a task of its own (--point I, numbered by --list), all started at
# once into a new folder; a run without --point then only tabulates. The same table.
"$subtask" sweep "$cfg" "${sets[@]}" --list >"$tmp/list" || fail "--list exited $?"
[ "$(wc -l <"$tmp/list")" = 6 ] && [ "$(head -1 "$tmp/list")" = "0 controller.k=0,controller.K_N=100" ] \
  || fail "--list: $(cat "$tmp/list")"
pids=()
for i in 0 1 2 3 4 5; do
  "$subtask" sweep "$cfg" "${sets[@]}" --out "$tmp/array" --point $i --quiet >"$tmp/point$i" 2>&1 & pids+=($!)
done
for i in 0 1 2 3 4 5; do wait "${pids[$i]}" || fail "--point $i exited: $(cat "$tmp/point$i")"; done
[ ! -e "$tmp/array/sweep.csv" ] || fail "a --point task wrote the tables"
"$subtask" sweep "$cfg" "${sets[@]}" --out "$tmp/array" >"$tmp/out" 2>"$tmp/err" || fail "joining the array: $(cat "$tmp/err")"
grep -q '6 points: 6 done before, 0 to run' "$tmp/err" || fail "joining the array: $(cat "$tmp/err")"
cmp -s "$tmp/before.csv" "$tmp/array/sweep.csv" || fail "the job array's table differs: $(diff "$tmp/before.csv" "$tmp/array/sweep.csv")"
"$subtask" sweep "$cfg" "${sets[@]}" --out "$tmp/array" --point 6 >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q -- '--point 6: the sweep has 6 points, 0 to 5' "$tmp/out" || fail "--point 6: $(cat "$tmp/out")"

# Refusals, before anything runs.
"$subtask" sweep "$cfg" --set duration=0.5 --set controller.k=1,2 --out "$tmp/s" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'sweep.json holds another sweep' "$tmp/out" || fail "another sweep in the folder: $(cat "$tmp/out")"
"$subtask" sweep "$cfg" --set controller.k=1,-5 --out "$tmp/bad" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'point controller.k=-5: .*controller.k' "$tmp/out" && [ ! -e "$tmp/bad" ] \
  || fail "a bad value: $(cat "$tmp/out")"
"$subtask" sweep "$cfg" --set controller.k=5 --out "$tmp/one" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'nothing to sweep' "$tmp/out" || fail "no axis: $(cat "$tmp/out")"
"$subtask" sweep "$cfg" --set controller.k=1, --out "$tmp/empty" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'an empty value' "$tmp/out" || fail "an empty value: $(cat "$tmp/out")"
echo "sweep: 6 points equal to subtask sim, resumed, as a job array, refusals"
