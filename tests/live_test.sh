#!/usr/bin/env bash
# The live view (`subtask view`, docs/live.md) as Foxglove meets it, in network and mount
# namespaces of the test's own (loopback, a private /dev/shm):
#   usage: live_test.sh BIN_DIR SOURCE_DIR DOMAIN BUILD_DIR
# During a recorded lockstep run, Foxglove's WebSocket protocol client subscribes to every
# channel and decodes every message: the joint states equal the run's recording, at least 99 %
# of them arrive, with the link frames, the URDF and the simulated time. A client that stalls
# and one that sends what the server must refuse change nothing: the run's state_sha256 is the
# in-process one, the server names each refusal, and the first client gets its frames. Then
# `subtask run --live` serves a run from the launcher's own readers, and a view told no session
# serves the two runs it finds.
set -uo pipefail
bin=$1
src=$2
domain=$3
build=$4
. "$(dirname "$0")/common.sh"
js=$build/foxglove
namespaced || foxglove_packages "$build" "$src"  # first: the namespaces have no network
in_own_namespaces "$0" "$@"
tmp=$(mktemp -d)
children=()
trap 'for p in "${children[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$tmp"' EXIT
case_topics "$bin" live "$domain"
cfg=$src/configs/paper_sim3.json
run=(--set duration=6 --session live "${dds[@]}")


"$bin/subtask" view --config "$cfg" "${run[@]}" --listen 127.0.0.1:8765 --until-end \
  --as-recorder --client-buffer 65536 2>"$tmp/view.err" &
view=$!
children+=($view)
wait_until 60 "$view" grep -q "ws://127.0.0.1:8765" "$tmp/view.err" || fail "the view did not start: $(cat "$tmp/view.err")"
for mode in normal stall hostile; do
  node "$js/live_client.mjs" ws://127.0.0.1:8765 "$tmp/$mode.json" "${mode/stall/normal}" 2>"$tmp/$mode.err" &
  children+=($!)
  eval "client_$mode=$!"
done
for mode in normal stall hostile; do
  pid=client_$mode
  wait_until 60 "${!pid}" test -e "$tmp/$mode.json.ready" || fail "client $mode did not subscribe: $(cat "$tmp/$mode.err")"
done
kill -STOP "$client_stall"  # subscribed, and reads nothing more: the server's buffer for it fills

timeout 300 "$bin/subtask" run "$cfg" "${run[@]}" --set dds.recorders=2 --out "$tmp/run" >/dev/null 2>"$tmp/run.err" || fail "run: $(cat "$tmp/run.err")"
wait_until 60 "$view" exited "$view" || fail "the view did not end with the run: $(cat "$tmp/view.err")"
wait "$view" || fail "the view exited $?: $(cat "$tmp/view.err")"
# shellcheck disable=SC2154  # client_* are set by eval above
for c in "$client_normal" "$client_hostile"; do
  wait_until 60 "$c" exited "$c" || fail "a client did not end with the server"
done
kill -9 "$client_stall" 2>/dev/null
"$bin/subtask" export "$tmp/run/run.mcap" --csv "$tmp/csv" >/dev/null || fail "export"
"$bin/subtask" sim "$cfg" --set duration=6 --quiet >"$tmp/sim.json" || fail "sim"

/usr/bin/python3 - "$tmp" "$src/robots/lwa4d.urdf" "$topic_prefix" <<'PY' || fail "what the client got: $(cat "$tmp/view.err")"
import csv, glob, json, sys
tmp, urdf, prefix = sys.argv[1:]
summary = json.load(open(f"{tmp}/run/summary.json"))
assert summary["state_sha256"] == json.load(open(f"{tmp}/sim.json"))["state_sha256"], "the clients changed the run"
recorded = {int(r["k"]): [float(r[f"q_{i}"]) for i in range(7)]
            for r in csv.DictReader(open(glob.glob(f"{tmp}/csv/*_joint_state.csv")[0]))}
got = json.load(open(f"{tmp}/normal.json"))
assert "time" in got["serverInfo"]["capabilities"], got["serverInfo"]
topics = set(got["topics"])
for t in ("joint_state", "joint_torque", "task_setpoint", "controller_status", "plant_status", "controller_command",
          "applied_command", "announce", "run_start", "frame_transforms", "robot_description"):
    assert f"{prefix}live/{t}" in topics, (t, topics)
states = got["states"]
assert len(states) >= 0.99 * len(recorded), f"{len(states)} of {len(recorded)} states arrived"
for s in states:
    assert s["q"] == recorded[s["k"]], (s["k"], s["q"], recorded[s["k"]])
    assert int(s["time_ns"]) == round(s["t"] * 1e9), s
assert got["frames"] >= 0.99 * len(recorded), got["frames"]
assert got["lastFrames"][0] == ["arm_base_link", "arm_1_link"], got["lastFrames"]
assert got["robot"] == open(urdf).read(), "the robot description is not the URDF"
assert got["times"] >= 0.99 * len(recorded), got["times"]
hostile = json.load(open(f"{tmp}/hostile.json"))
said = [s["message"] for s in hostile["statuses"]]
for expected in ("refused a message that is not a JSON object", "refused op 'setParameters'",
                 "subscribe: channel 424242 is not advertised", "refused a message nested deeper than 8",
                 "refused a binary message"):
    assert any(m.startswith(expected) for m in said), (expected, said)
# The 1 MiB message, too big: the server closes with 1009, or the client sees the reset of a
# socket closed with that message still unread (1006).
assert hostile["close"]["code"] in (1009, 1006), hostile["close"]
print(f"{len(states)} of {len(recorded)} states, {got['frames']} link frames, {got['times']} time frames")
PY
grep -q "frames sent, [1-9][0-9]* dropped" "$tmp/view.err" || fail "the stalled client lost nothing: $(cat "$tmp/view.err")"

# `subtask run --live`: the launcher's own readers feed the server. A client that joins once it
# listens gets the run from then on, to the final state, each state as recorded. (In the
# Release suite: under the sanitizers, the views below run the same feed.)
if [ -z "${SUBTASK_TEST_SANITIZED:-}" ]; then
  timeout 300 "$bin/subtask" run "$cfg" --set duration=2 "${dds[@]}" --live 127.0.0.1:8766 --out "$tmp/run2" \
    >/dev/null 2>"$tmp/run2.err" &
  launcher=$!
  children+=($launcher)
  wait_until 60 "$launcher" grep -q "live at ws://127.0.0.1:8766" "$tmp/run2.err" || fail "run --live: $(cat "$tmp/run2.err")"
  node "$js/live_client.mjs" ws://127.0.0.1:8766 "$tmp/live2.json" normal 2>"$tmp/live2.err" &
  client=$!
  children+=($client)
  wait "$launcher" || fail "run --live exited $?: $(cat "$tmp/run2.err")"
  wait_until 60 "$client" exited "$client" || fail "the client did not end with the run"
  "$bin/subtask" export "$tmp/run2/run.mcap" --csv "$tmp/csv2" >/dev/null || fail "export"
  /usr/bin/python3 - "$tmp" <<'PY' || fail "what run --live sent: $(cat "$tmp/live2.err")"
import csv, glob, json, sys
tmp = sys.argv[1]
recorded = {int(r["k"]): [float(r[f"q_{i}"]) for i in range(7)]
            for r in csv.DictReader(open(glob.glob(f"{tmp}/csv2/*_joint_state.csv")[0]))}
states = json.load(open(f"{tmp}/live2.json"))["states"]
assert states and states[-1]["k"] == max(recorded), (len(states), states[-1:])
assert all(s["q"] == recorded[s["k"]] for s in states)
print(f"run --live: {len(states)} of {len(recorded)} states, from step {states[0]['k']}")
PY
fi

# `subtask view` told no session joins every session it finds: two runs at once, each waiting
# for it (one more recorder), each on channels of its own, each state as its run recorded it.
"$bin/subtask" view --config "$cfg" "${dds[@]}" --listen 127.0.0.1:8767 --until-end --as-recorder 2>"$tmp/view3.err" &
view=$!
children+=($view)
wait_until 60 "$view" grep -q "ws://127.0.0.1:8767" "$tmp/view3.err" || fail "the view did not start: $(cat "$tmp/view3.err")"
node "$js/live_client.mjs" ws://127.0.0.1:8767 "$tmp/both.json" normal 2>"$tmp/both.err" &
client=$!
children+=($client)
wait_until 60 "$client" test -e "$tmp/both.json.ready" || fail "the client did not connect: $(cat "$tmp/both.err")"
runs=()
for s in one two; do
  timeout 300 "$bin/subtask" run "$cfg" --set duration=2 --session "$s" "${dds[@]}" --set dds.recorders=2 \
    --out "$tmp/run_$s" >/dev/null 2>"$tmp/run_$s.err" &
  runs+=($!)
  children+=($!)
done
for r in "${runs[@]}"; do wait "$r" || fail "a run beside the view exited $?: $(cat "$tmp"/run_*.err)"; done
wait_until 60 "$view" exited "$view" || fail "the view did not end with both runs: $(cat "$tmp/view3.err")"
wait "$view" || fail "the view exited $?: $(cat "$tmp/view3.err")"
wait_until 60 "$client" exited "$client" || fail "the client did not end with the view"
grep -q "joined session 'one'" "$tmp/view3.err" && grep -q "joined session 'two'" "$tmp/view3.err" \
  || fail "the view did not say which sessions it joined: $(cat "$tmp/view3.err")"
for s in one two; do "$bin/subtask" export "$tmp/run_$s/run.mcap" --csv "$tmp/csv_$s" >/dev/null || fail "export"; done
/usr/bin/python3 - "$tmp" "$topic_prefix" <<'PY' || fail "what the view of both sessions sent: $(cat "$tmp/both.err")"
import csv, glob, json, sys
tmp, prefix = sys.argv[1:]
got = json.load(open(f"{tmp}/both.json"))
for s in ("one", "two"):
    recorded = {int(r["k"]): [float(r[f"q_{i}"]) for i in range(7)]
                for r in csv.DictReader(open(glob.glob(f"{tmp}/csv_{s}/*_joint_state.csv")[0]))}
    states = [x for x in got["states"] if x["topic"] == f"{prefix}{s}/joint_state"]
    assert states and states[-1]["k"] == max(recorded), (s, len(states), states[-1:])
    assert all(x["q"] == recorded[x["k"]] for x in states), s
    assert f"{prefix}{s}/robot_description" in got["topics"], (s, list(got["topics"]))
    print(f"session {s}: {len(states)} of {len(recorded)} states, from step {states[0]['k']}")
PY
pass
