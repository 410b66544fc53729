#!/usr/bin/env bash
# Recordings end to end.  usage: recording_test.sh CASE BIN_DIR SOURCE_DIR DOMAIN BUILD_DIR
set -uo pipefail
case_name=$1
bin=$2
src=$3
domain=$4
build=$5
tmp=$(mktemp -d)
children=()
trap 'for p in "${children[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$tmp"' EXIT
. "$(dirname "$0")/common.sh"
case_topics "$bin" "$case_name" "$domain"
cfg=$src/configs/paper_sim3.json

# every_step_once FILE STEPS: whether the recording FILE of a run of STEPS steps holds each
# step's samples once (joint_state one more: the final state), and no controller_command.
every_step_once() {
  "$bin/subtask" info "$1" >"$tmp/info.json" || return 1
  /usr/bin/python3 - "$tmp/info.json" "$2" <<'PY'
import json, sys
steps = int(sys.argv[2])
info = json.load(open(sys.argv[1]))
counts = {t["topic"].split("/")[-1]: t for t in info["topics"]}
assert counts["joint_state"]["count"] == steps + 1, counts["joint_state"]
for topic in ("joint_torque", "task_setpoint", "controller_status", "plant_status"):
    assert counts[topic]["count"] == steps, counts[topic]
    assert counts[topic]["step_counter"] == {"first": 0, "last": steps - 1, "missing": 0, "repeated": 0}, counts[topic]
assert counts["controller_command"]["count"] == 0
print("recorded", info["messages"], "messages in", info["chunks"], "chunks")
PY
}

# Each case is a function case_NAME; the one named on the command line runs (the end).
case_counts_match_steps() {
  # Every message published in lockstep is in the file: counts equal the published steps.
  timeout 300 "$bin/subtask" run "$cfg" --set duration=3 --out "$tmp/run" "${dds[@]}" >/dev/null 2>"$tmp/err" \
    || fail "run: $(cat "$tmp/err")"
  every_step_once "$tmp/run/run.mcap" 3000 || fail "counts"
  pass
}

case_disk_full() {
  # A recording that fills its disk (a 3 MiB tmpfs, in mount and network namespaces of the
  # test's own) stops with exit 1 and a message saying so, and the file keeps every chunk
  # written before, with its summary: `subtask info` reads it whole.
  mkdir "$tmp/disk" "$tmp/simdisk"
  unshare -rnm bash -c '
    ip link set lo up && mount -t tmpfs -o size=3m tmpfs "$1/disk" || exit 77
    "$2" run "$3" --set duration=3 --out "$1/disk/run" "${@:4}" >/dev/null 2>"$1/err"
    echo $? >"$1/code"
    "$2" info "$1/disk/run/run.mcap" >"$1/info.json" 2>>"$1/err"
    mount -t tmpfs -o size=1m tmpfs "$1/simdisk" || exit 77
    "$2" sim "$3" --set duration=3 --out "$1/simdisk/sim" >/dev/null 2>"$1/sim.err"  # fills it mid-run
    echo $? >"$1/sim.code"' _ "$tmp" "$bin/subtask" "$cfg" "${dds[@]}"
  [ $? -eq 77 ] && { echo "no mount namespace here"; exit 77; }
  code=$(cat "$tmp/code")
  [ "$code" -eq 1 ] || fail "exit $code: $(cat "$tmp/err")"
  grep -q "run.mcap: .*No space left on device) (.* messages not recorded; the file keeps every chunk written before)" \
    "$tmp/err" || fail "message: $(cat "$tmp/err")"
  messages=$(field "$tmp/info.json" "['messages']") || fail "info: $(cat "$tmp/err")"
  [ "$messages" -gt 1000 ] || fail "only $messages messages kept"
  # sim on a disk that fills mid-run names every file it could not write, not only the last.
  [ "$(cat "$tmp/sim.code")" -eq 1 ] || fail "sim on a full disk exited $(cat "$tmp/sim.code")"
  for f in timeseries.csv summary.json run.mcap; do
    grep -q "sim/$f" "$tmp/sim.err" || fail "sim on a full disk does not name $f: $(cat "$tmp/sim.err")"
  done
  echo "kept $messages messages in $(field "$tmp/info.json" "['chunks']") chunks"
  pass
}

case_sim_matches_run() {
  # `subtask sim --out` records what `subtask run --out` records: the same channels and, value
  # for value, the same samples at the same log times, the simulated time (all but the
  # update's wall time and the publish time, the wall clock's in a run); info, export and plot
  # read its folder like a run's.
  "$bin/subtask" sim "$cfg" --set duration=1 --out "$tmp/sim" --quiet >/dev/null 2>"$tmp/err" || fail "sim: $(cat "$tmp/err")"
  timeout 300 "$bin/subtask" run "$cfg" --set duration=1 --out "$tmp/run" --quiet "${dds[@]}" >/dev/null 2>"$tmp/err" \
    || fail "run: $(cat "$tmp/err")"
  "$bin/subtask" info "$tmp/sim/run.mcap" >"$tmp/info.json" || fail "info on the sim's recording"
  for r in sim run; do "$bin/subtask" export "$tmp/$r/run.mcap" --csv "$tmp/csv_$r" >/dev/null || fail "export $r"; done
  /usr/bin/python3 - "$tmp" <<'PY' || fail "the sim's recording differs from the run's"
import csv, glob, json, os, sys
tmp = sys.argv[1]
info = json.load(open(f"{tmp}/info.json"))
counters = [t["step_counter"] for t in info["topics"] if "step_counter" in t]  # not frame_transforms
assert len(counters) == 5 and all(c["missing"] == 0 and c["repeated"] == 0 for c in counters), info
step_topics = ("joint_state", "joint_torque", "task_setpoint", "controller_status", "plant_status")
topics = step_topics + ("frame_transforms",)  # the arm's link frames, one row per frame
def tables(folder):  # topic (without prefix and session) -> rows
    files = glob.glob(f"{tmp}/{folder}/*.csv")
    return {t: list(csv.DictReader(open(f))) for f in files for t in topics if f.endswith(f"_{t}.csv")}
sim, run = tables("csv_sim"), tables("csv_run")
assert len(glob.glob(f"{tmp}/csv_sim/*.csv")) == len(sim) == len(topics), sorted(sim)
for topic in topics:
    assert len(sim[topic]) == len(run[topic]) >= 1000, (topic, len(sim[topic]), len(run[topic]))
    for i, (a, b) in enumerate(zip(sim[topic], run[topic])):
        assert a.keys() == b.keys(), topic
        for key in a.keys() - {"publish_time_ns", "compute_us"}:
            assert a[key] == b[key], (topic, i, key, a[key], b[key])
        if topic in step_topics:
            assert int(a["log_time_ns"]) == round(float(a["t"]) * 1e9), (topic, a)
assert len(sim["frame_transforms"]) == 8 * len(sim["joint_state"])  # 7 joints and the flange
print("equal:", {t: len(sim[t]) for t in topics})
PY
  "$bin/subtask" plot "$tmp/sim" --out "$tmp/figures" >/dev/null 2>"$tmp/err" || fail "plot on the sim: $(cat "$tmp/err")"
  [ -s "$tmp/figures/report.md" ] || fail "plot wrote no report"
  pass
}

case_paused_recorder() {
  # A recorder that stops taking samples for 1.5 s (SIGSTOP, shorter than the 3 s lease) makes
  # the plant wait instead of losing samples: once it goes on, every step is in the file once.
  # The recorder talks UDP, as in the realtime case below.
  "$bin/subtask" record --config "$cfg" --session pause "${dds[@]}" --set dds.profile=udp_loopback \
    --out "$tmp/p.mcap" 2>"$tmp/rec.err" &
  recorder=$!
  children+=("$recorder")
  timeout 300 "$bin/subtask" run "$cfg" --set duration=8 --no-record --set dds.recorders=2 --session pause \
    "${dds[@]}" >/dev/null 2>"$tmp/err" &
  run=$!
  children+=("$run")
  wait_until 120 "$run" larger_than "$tmp/p.mcap" 300000 || fail "the run ended early or did not start: $(cat "$tmp/err")"
  kill -STOP "$recorder"
  sleep 1.5  # the pause under test: 1024 samples fill in a third of a second at full speed
  kill -CONT "$recorder"
  wait "$run" || fail "run: $(cat "$tmp/err")"
  wait "$recorder" || fail "recorder: $(cat "$tmp/rec.err")"
  every_step_once "$tmp/p.mcap" 8000 || fail "samples were lost while the recorder was paused"
  pass
}

case_paused_recorder_realtime() {
  # Realtime: the run's own recorder (the launcher) stopped for 2 s (SIGSTOP). The plant never
  # waits for it: the run goes on, every step is taken, and the summary names exactly the steps
  # whose plant samples the recording lacks (realtime.gap_steps). A starved machine (the
  # sanitized suite beside other builds: 2,225 of 4,949 torques stale once) can hold torques
  # long enough to push a joint past its limit; the plant then trips at that step and names the
  # limit, as dds_realtime allows. A trip for a missing torque would mean the loop had waited.
  # Over UDP: a listener stopped longer than Fast DDS's 1 s shared-memory health check may lose
  # its port and hear nothing more (docs/safety.md), as one loaded CI run's launcher did.
  "$bin/subtask" run "$cfg" --set mode=realtime --set duration=8 --set trajectory.duration=15 \
    --set plant.command_timeout=1 --set dds.profile=udp_loopback "${dds[@]}" --out "$tmp/rt" \
    >"$tmp/rt.json" 2>"$tmp/err" &
  run=$!
  children+=("$run")
  wait_until 120 "$run" larger_than "$tmp/rt/run.mcap" 300000 || fail "the run ended early or did not start: $(cat "$tmp/err")"
  kill -STOP "$run"
  sleep 2  # the pause under test: twice the plant's 1024-sample history at 1 kHz
  kill -CONT "$run"
  wait "$run"
  code=$?
  [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || fail "run: exit $code: $(cat "$tmp/err")"
  "$bin/subtask" export "$tmp/rt/run.mcap" --csv "$tmp/csv" >/dev/null || fail "export of the paused recording"
  /usr/bin/python3 - "$tmp/rt.json" "$tmp/csv" <<'PY' || fail "paused in realtime: $(cat "$tmp/err")"
import csv, glob, json, sys
s = json.load(open(sys.argv[1]))
rt = s["realtime"]
ticks = s["steps"] + rt["gaps"]  # the steps the plant took: those recorded and those the file lacks
print("paused recorder, realtime:", rt["gaps"], "of", ticks, "steps missing:", rt["gap_steps"][:4], s["safety"])
if s["safety"]["ok"]:
    assert ticks == 8000, (s["steps"], rt)
else:
    safety = s["safety"]
    named_limit = "beyond its limit" in safety["reason"] or "outside its range" in safety["reason"]
    assert safety["safe_state"] == "hold" and named_limit, safety
    assert safety["tripped_at_step"] < ticks <= 8000, (safety, s["steps"], rt)
named = {k for a, b in rt["gap_steps"] for k in range(a, b + 1)}
assert len(named) == rt["gaps"], rt
def steps(topic):
    return {int(r["k"]) for r in csv.DictReader(open(glob.glob(f"{sys.argv[2]}/*{topic}.csv")[0]))}
# A step is in the file with the plant's samples of it (joint_state k, plant_status k): the
# named steps are exactly the others.
recorded = steps("joint_state") & steps("plant_status") & set(range(ticks))
assert set(range(ticks)) - recorded == named, sorted((set(range(ticks)) - recorded) ^ named)[:10]
PY
  pass
}

case_killed_recorder() {
  # A recorder killed with SIGKILL mid-run leaves its completed chunks: info says the file is
  # cut short, recover rescues them, and the rescued step counters have no gaps. The recorder
  # talks UDP only: over shared memory, a process killed while it writes into a peer's port can
  # leave that port locked (Fast DDS 2.9), the peer then hears nothing more and the plant's
  # watchdog ends the run in its safe state (1 run in 4 here with other tests beside it).
  "$bin/subtask" record --config "$cfg" --session cut "${dds[@]}" --set dds.profile=udp_loopback --out "$tmp/cut.mcap" 2>/dev/null &
  recorder=$!
  children+=("$recorder")
  "$bin/subtask" run "$cfg" --set duration=20 --no-record --set dds.recorders=2 --session cut "${dds[@]}" \
    >/dev/null 2>"$tmp/err" &
  run=$!
  children+=("$run")
  # Mid-run: once a few chunks (about 1 MB) are on disk.
  wait_until 120 "$run" larger_than "$tmp/cut.mcap" 1000000 || fail "the recorder wrote no chunks"
  kill -9 "$recorder"
  wait "$run" || fail "the run did not survive its recorder: $(cat "$tmp/err")"
  "$bin/subtask" clean-shm --domain "$domain" >/dev/null  # what the killed recorder left
  "$bin/subtask" info "$tmp/cut.mcap" >/dev/null 2>"$tmp/info.err"
  [ $? -eq 2 ] || fail "info on a cut file should exit 2"
  grep -q "complete chunks); .subtask recover. keeps them" "$tmp/info.err" || fail "message: $(cat "$tmp/info.err")"
  "$bin/subtask" recover "$tmp/cut.mcap" "$tmp/fixed.mcap" 2>"$tmp/recover.err" || fail "recover: $(cat "$tmp/recover.err")"
  cat "$tmp/recover.err"
  "$bin/subtask" info "$tmp/fixed.mcap" >"$tmp/info.json" || fail "info on the recovered file"
  /usr/bin/python3 - "$tmp/info.json" <<'PY' || fail "recovered contents"
import json, sys
info = json.load(open(sys.argv[1]))
state = [t for t in info["topics"] if t["topic"].endswith("joint_state")][0]
assert state["count"] > 500, state
assert state["step_counter"]["first"] == 0 and state["step_counter"]["missing"] == 0, state
PY
  pass
}

case_bad_input() {
  # Not MCAP, empty, cut short, or damaged: a clear message and exit code 2, never a crash.
  timeout 300 "$bin/subtask" run "$cfg" --set duration=0.5 --out "$tmp/run" "${dds[@]}" >/dev/null 2>&1 || fail "run"
  good=$tmp/run/run.mcap
  echo "not a recording" >"$tmp/text.mcap"
  : >"$tmp/empty.mcap"
  head -c $(( $(stat -c %s "$good") / 2 )) "$good" >"$tmp/half.mcap"
  cp "$good" "$tmp/flipped.mcap"
  printf '\xff' | dd of="$tmp/flipped.mcap" bs=1 seek=200 conv=notrunc status=none
  declare -A expected=([text]="not an MCAP file" [empty]="not an MCAP file" [half]="cut short"
                        [flipped]="data section fails its CRC" [missing]="cannot open")
  for f in text empty half flipped missing; do
    for cmd in info "export --csv $tmp/csv_$f" plot; do
      set -- $cmd
      if [ "$1" = export ]; then
        "$bin/subtask" export "$tmp/$f.mcap" --csv "$tmp/csv_$f" >/dev/null 2>"$tmp/err"
      elif [ "$1" = plot ]; then
        # A run folder whose summary is fine, so that plot gets as far as the recording.
        mkdir -p "$tmp/plot_$f" && cp "$tmp/run/summary.json" "$tmp/plot_$f/"
        cp "$tmp/$f.mcap" "$tmp/plot_$f/run.mcap" 2>/dev/null
        "$bin/subtask" plot "$tmp/plot_$f" --out "$tmp/fig_$f" >/dev/null 2>"$tmp/err"
      else
        "$bin/subtask" info "$tmp/$f.mcap" >/dev/null 2>"$tmp/err"
      fi
      code=$?
      [ "$code" -eq 2 ] || fail "$1 on $f.mcap exited $code: $(cat "$tmp/err")"
      grep -qF "${expected[$f]}" "$tmp/err" || fail "$1 on $f.mcap: expected '${expected[$f]}': $(cat "$tmp/err")"
    done
  done
  # A recorder that finds no run ends at dds.peer_timeout, exit 4, without a file.
  "$bin/subtask" record --out "$tmp/no_run.mcap" --session nobody_here --set dds.peer_timeout=1 "${dds[@]}" \
    2>"$tmp/err"
  code=$?
  [ $code -eq 4 ] && grep -q "no run in session 'nobody_here' within dds.peer_timeout (1 s)" "$tmp/err" \
    || fail "a recorder without a run (exit $code): $(cat "$tmp/err")"
  [ ! -e "$tmp/no_run.mcap" ] || fail "a recorder without a run left a file"
  pass
}

case_damaged_files() {
  # One planted defect at a time (tests/mcap_damage.py): info and export refuse the file naming
  # the defect (exit 2); recover keeps every intact chunk and says what it skipped.
  timeout 300 "$bin/subtask" run "$cfg" --set duration=3 --out "$tmp/run" "${dds[@]}" >/dev/null 2>&1 || fail "run"
  good=$tmp/run/run.mcap
  total=$("$bin/subtask" info "$good" | field /dev/stdin "['messages']") || fail "info on the good file"
  declare -A expected=([chunk_byte]="fails its CRC" [chunk_length]="cut short" [chunk_size]="is malformed"
                        [message_length]="malformed record" [summary_byte]="the summary fails its CRC"
                        [summary_schema]="differs from its first record" [summary_offset]="the footer puts the summary at byte")
  for kind in chunk_byte chunk_length chunk_size message_length summary_byte summary_schema summary_offset; do
    bad=$tmp/$kind.bin
    /usr/bin/python3 "$src/tests/mcap_damage.py" "$good" "$bad" "$kind" >/dev/null || fail "damage $kind"
    for cmd in info export; do
      if [ $cmd = info ]; then "$bin/subtask" info "$bad" >/dev/null 2>"$tmp/err"; else
        "$bin/subtask" export "$bad" --csv "$tmp/csv_$kind" >/dev/null 2>"$tmp/err"; fi
      code=$?
      [ $code -eq 2 ] || fail "$cmd on $kind exited $code"
      grep -qF "${expected[$kind]}" "$tmp/err" || fail "$cmd on $kind: expected '${expected[$kind]}': $(cat "$tmp/err")"
    done
    "$bin/subtask" recover "$bad" "$tmp/fixed_$kind.mcap" 2>"$tmp/err" || fail "recover $kind: $(cat "$tmp/err")"
    grep -qF "${expected[$kind]}" "$tmp/err" || fail "recover $kind does not say what it skipped: $(cat "$tmp/err")"
    "$bin/subtask" info "$tmp/fixed_$kind.mcap" >"$tmp/info.json" || fail "info on the file recovered from $kind"
    "$bin/subtask" export "$tmp/fixed_$kind.mcap" --csv "$tmp/fixed_csv_$kind" || fail "export of the file recovered from $kind"
    /usr/bin/python3 - "$tmp/info.json" "$kind" "$total" <<'PY' || fail "recovered contents of $kind"
import json, sys
info, kind, total = json.load(open(sys.argv[1])), sys.argv[2], int(sys.argv[3])
state = [t for t in info["topics"] if t["topic"].endswith("joint_state")][0]
if kind.startswith("summary"):
    assert info["messages"] == total, (info["messages"], total)   # the data is intact: nothing lost
else:
    assert 0 < info["messages"] < total, (info["messages"], total)  # the damaged chunk only
    assert state["step_counter"]["first"] == 0, state
    if kind != "chunk_length":  # past a skipped chunk the steps go on, with a gap
        assert state["step_counter"]["missing"] > 0 and state["step_counter"]["last"] == 3000, state
PY
  done
  # Nothing to keep (the file cut before its first chunk): an error, and no file a reader refuses.
  head -c 200 "$good" >"$tmp/no_chunk.mcap"
  "$bin/subtask" recover "$tmp/no_chunk.mcap" "$tmp/fixed_none.mcap" 2>"$tmp/err"
  code=$?
  [ $code -eq 2 ] || fail "recover of a file without a chunk exited $code"
  grep -qF "no message can be recovered" "$tmp/err" || fail "recover without a chunk: $(cat "$tmp/err")"
  [ ! -e "$tmp/fixed_none.mcap" ] && [ ! -e "$tmp/fixed_none.mcap.part" ] || fail "a failed recovery left a file"
  pass
}

case_foxglove_reader() {
  # The reference MCAP library and Foxglove's OMG IDL deserializer (from the npm registry)
  # read the recording: every decoded value equals the CSV export, and the robot description
  # it carries is the URDF byte for byte.
  timeout 300 "$bin/subtask" run "$cfg" --set duration=1 --out "$tmp/run" "${dds[@]}" >/dev/null 2>&1 || fail "run"
  "$bin/subtask" export "$tmp/run/run.mcap" --csv "$tmp/csv" || fail "export"
  foxglove_packages "$build" "$src"
  node "$js/check_recording.mjs" "$tmp/run/run.mcap" "$tmp/csv" "$src/robots/lwa4d.urdf" || fail "the Foxglove reader disagrees"
  pass
}

case_plot_report() {
  # `subtask plot` on three short recorded runs: every figure a valid PNG, and a report whose
  # table matches each run's summary.json; the CSVs it reads stay only with --keep-csv.
  for n in 1 2 3; do
    timeout 300 "$bin/subtask" run "$src/configs/paper_sim$n.json" --set duration=1 --out "$tmp/sim$n" "${dds[@]}" \
      >/dev/null 2>&1 || fail "run $n"
  done
  "$bin/subtask" plot "$tmp/sim1" "$tmp/sim2" "$tmp/sim3" --out "$tmp/figures" >/dev/null 2>"$tmp/err" \
    || fail "plot: $(cat "$tmp/err")"
  /usr/bin/python3 - "$tmp" <<'PY' || fail "figures or report"
import json, os, struct, sys, zlib
tmp = sys.argv[1]
figures = ["fig2_trajectory", "fig3_errors", "fig4_joint_velocities", "fig5_torques", "fig6_qd_norm",
           "fig7_manipulability", "fig8_eN_min_motion", "fig9_eN_manipulability", "fig10_arm"]
for name in figures:
    data = open(f"{tmp}/figures/{name}.png", "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", name
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and zlib.crc32(data[12:16 + length]) == struct.unpack(">I", data[16 + length:20 + length])[0], name
    width, height = struct.unpack(">II", data[16:24])
    assert width > 300 and height > 200 and len(data) > 10000, (name, width, height, len(data))
report = open(f"{tmp}/figures/report.md").read()
for name in figures:
    assert f"({name}.png)" in report, name
rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[1:-1]]
        for line in report.splitlines() if line.startswith("| sim")}
for n in (1, 2, 3):
    s = json.load(open(f"{tmp}/sim{n}/summary.json"))
    row = rows[f"sim{n}"]
    assert row[1] == s["subtask"] and int(row[3]) == s["steps"], row
    assert row[4] == " / ".join(f"{v:.4f}" for v in s["max_abs_error_mm"]), (row[4], s["max_abs_error_mm"])
    assert float(row[6]) == round(s["mean_qd_norm"], 4) and row[11] == f"`{s['state_sha256'][:12]}`", row
print("9 figures and the report check out")
PY
  [ ! -e "$tmp/figures/csv" ] || fail "plot kept its CSVs unasked"
  "$bin/subtask" plot "$tmp/sim1" --out "$tmp/kept" --keep-csv >/dev/null 2>"$tmp/err" || fail "plot --keep-csv: $(cat "$tmp/err")"
  ls "$tmp/kept/csv/sim1/"*joint_state.csv >/dev/null || fail "plot --keep-csv kept no CSV"
  # The arm figure's poses come from the recording's own URDF and the core's FK: its end
  # effector is where the controller measured it (x = x_d - e) at the same steps.
  /usr/bin/python3 - "$tmp/kept/csv/sim1" <<'PY' || fail "the arm figure's poses"
import csv, glob, sys
folder = sys.argv[1]
arm = list(csv.DictReader(open(f"{folder}/arm_frames.csv")))
table = lambda topic: {int(r["k"]): r for r in csv.DictReader(open(glob.glob(f"{folder}/*_{topic}.csv")[0]))}
setpoints, status = table("task_setpoint"), table("controller_status")
ends = [r for r in arm if int(r["point"]) == 8]  # base, 7 joint origins, then E
assert len(ends) == 6 and {int(r["point"]) for r in arm} == set(range(9)), len(arm)
checked = 0
for r in ends:
    k = int(r["k"])
    if k not in status:
        continue  # the final state: no controller update
    for i, axis in enumerate("xyz"):
        measured = float(setpoints[k][f"x_{i}"]) - float(status[k][f"e_{i}"])
        assert abs(float(r[axis]) - measured) < 1e-9, (k, axis, r[axis], measured)
    checked += 1
assert checked == 5, checked
print("arm poses: the end effector equals the controller's x at", checked, "steps")
PY
  # A pose-task run adds its orientation error's figure; a position run does not.
  "$bin/subtask" sim "$src/configs/pose_sim3.json" --set duration=1 --out "$tmp/pose" >/dev/null 2>&1 || fail "sim pose"
  "$bin/subtask" plot "$tmp/pose" "$tmp/sim1" --out "$tmp/pose_figures" >/dev/null 2>"$tmp/err" \
    || fail "plot of a pose run: $(cat "$tmp/err")"
  grep -q "(fig_orientation_error.png)" "$tmp/pose_figures/report.md" && [ -s "$tmp/pose_figures/fig_orientation_error.png" ] \
    || fail "no orientation error figure for the pose run"
  ! grep -q "fig_orientation_error" "$tmp/figures/report.md" || fail "an orientation error figure without a pose run"
  pass
}

declare -F "case_$case_name" >/dev/null || fail "unknown case $case_name"
"case_$case_name"
