#!/usr/bin/env bash
# The DDS system end to end: three processes, the launcher, failures, run-time commands and a
# run across two network namespaces.  usage: dds_test.sh CASE BIN_DIR SOURCE_DIR DOMAIN
# Each case runs in its own DDS domain so that cases may run in parallel.
set -uo pipefail
case_name=$1
bin=$2
src=$3
domain=$4
# The cases that look for leftovers in /dev/shm get a /dev/shm of their own (a tmpfs in a
# private mount namespace): what another suite or run on this host has there is not theirs.
case $case_name in
  watchdog_lockstep | watchdog_realtime | nodes_by_hand | udp_arm)
    if [ -z "${SUBTASK_TEST_OWN_SHM:-}" ] && unshare -m true 2>/dev/null; then
      exec unshare -m --propagation private bash -c \
        'mount -t tmpfs -o size=512m,mode=1777 tmpfs /dev/shm && SUBTASK_TEST_OWN_SHM=1 exec bash "$@"' _ "$0" "$@"
    fi ;;
esac
tmp=$(mktemp -d)
children=()
cleanup() {
  for p in "${children[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/common.sh"
case_topics "$bin" "$case_name" "$domain"

# Fast DDS shared-memory segments now in /dev/shm.
shm_segments() { ls /dev/shm | grep -E '^fastrtps_[0-9a-f]+$' | sort; }
# What this case's participants left: port files of its domain (RTPS ports 7400 + 250 domain
# + 0..249) and segments not there in $segments_before.
shm_left() {
  local first=$((7400 + 250 * domain))
  local ports segments
  ports=$(ls /dev/shm | grep -oE 'fastrtps_port[0-9]+' | grep -oE '[0-9]+' |
          awk -v a="$first" -v b="$((first + 250))" '$1 >= a && $1 < b' | sort -u | tr '\n' ' ')
  segments=$(comm -13 <(echo "$segments_before") <(shm_segments) | tr '\n' ' ')
  [ -n "$ports$segments" ] && echo "ports $ports segments $segments"
  return 0
}

# sim_hash CONFIG [--set ...]: the in-process run's state_sha256.
sim_hash() { "$bin/subtask" sim "$@" --quiet >"$tmp/sim.json" && field "$tmp/sim.json" "['state_sha256']"; }
run_hash() {  # the same over DDS
  timeout 300 "$bin/subtask" run "$@" "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" \
    || fail "subtask run $*: $(cat "$tmp/run.err")"
  field "$tmp/run.json" "['state_sha256']"
}

# Each case is a function case_NAME; the one named on the command line runs (the end).
case_lockstep_matches_in_process() {
  # Bit-identical state streams: three processes over DDS versus one process, every paper run
  # and the pose task's (under the sanitizers their first 3 s: that pass looks for memory
  # errors, and runs three times slower; the Release suite runs the paper's full length).
  length=() steps=12000
  [ -n "${SUBTASK_TEST_SANITIZED:-}" ] && length=(--set duration=3) steps=3000
  for name in paper_sim1 paper_sim2 paper_sim3 pose_sim3; do
    cfg=$src/configs/$name.json
    a=$(sim_hash "$cfg" "${length[@]}") || fail "sim $name"
    b=$(run_hash "$cfg" "${length[@]}")
    [ "$a" = "$b" ] || fail "$name: in-process $a, DDS $b"
    [ "$(field "$tmp/run.json" "['steps']")" = "$steps" ] || fail "$name: steps"
  done
  pass
}

case_plant_model() {
  # A plant whose arm is not the controller's model (plant.robot: a payload, lighter links), on
  # MuJoCo: over DDS the in-process run bit for bit; the plant says its arm differs and how,
  # and so does the summary. (Simulation 2: simulation 1's free self-motion leaves a velocity
  # limit within 2 s under any such error, docs/model-error.md.)
  cfg=$src/configs/paper_sim2.json
  other=(--set duration=2 --set plant.engine=mujoco --set plant.robot.payload.mass=0.01 --set plant.robot.mass_scale=0.98)
  want=$(sim_hash "$cfg" "${other[@]}") || fail "sim"
  got=$(run_hash "$cfg" "${other[@]}")
  [ "$got" = "$want" ] || fail "in-process $want, DDS $got"
  grep -q "plant_node: note: its arm differs from the controller's model: link masses and inertias scaled by \[0.98, .*\]; a payload of 0.01 kg at arm_flange_link (plant [0-9a-f]\{12\}, controller [0-9a-f]\{12\})" "$tmp/run.err" \
    || fail "no note of the plant's model: $(cat "$tmp/run.err")"
  [ "$(field "$tmp/run.json" "['plant_model']")" != "the controller's" ] || fail "the summary calls the plant's model the controller's"
  pass
}

case_lingering_node() {
  # A node that does not exit once the run is over (here a plant driver that stays on, asleep):
  # the launcher stops it after dds.peer_timeout + 5 s, names it, and fails; nothing is left.
  printf '#!/bin/sh\necho $$ >"%s/plant.pid"\n"%s/plant_node" "$@"\nexec sleep 600\n' "$tmp" "$bin" >"$tmp/lingering_plant"
  chmod +x "$tmp/lingering_plant"
  timeout 120 "$bin/subtask" run "$src/configs/paper_sim1.json" --set duration=0.2 --set dds.peer_timeout=2 \
    --plant "$tmp/lingering_plant" "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err"
  code=$?
  [ "$code" -eq 1 ] || fail "exit $code, expected 1: $(cat "$tmp/run.err")"
  grep -q "subtask run: plant_node did not exit within 7 s of the run's end" "$tmp/run.err" \
    || fail "the lingering node is not named: $(cat "$tmp/run.err")"
  exited "$(cat "$tmp/plant.pid")" || fail "the lingering plant is left behind"
  pass
}

case_transports_agree() {
  # The same lockstep run over shared memory and over UDP on loopback.
  cfg=$src/configs/paper_sim3.json
  ref=$(sim_hash "$cfg" --set duration=3)
  shm=$(run_hash "$cfg" --set duration=3 --set dds.profile=shm)
  udp=$(run_hash "$cfg" --set duration=3 --set dds.profile=udp_loopback)
  [ "$ref" = "$shm" ] && [ "$ref" = "$udp" ] || fail "in-process $ref, shm $shm, udp $udp"
  pass
}

case_realtime() {
  # 1 kHz on the wall clock: tracks within 1 mm and reports jitter and stale commands. A busy
  # machine can keep the controller off its cores for longer than the default
  # plant.command_timeout: the watchdog has a case of its own. The circle takes 15 s, as in the README: at the paper's 10 s joint 4 peaks
  # at 95 % of its velocity limit at t = 3.5 s, and a stall there can trip the plant.
  timeout 120 "$bin/subtask" run "$src/configs/paper_sim2.json" --set mode=realtime --set duration=5 \
    --set trajectory.duration=15 --set plant.command_timeout=1 "${dds[@]}" >"$tmp/rt.json" 2>"$tmp/rt.err"
  code=$?
  [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || fail "realtime run: exit $code: $(cat "$tmp/rt.err")"
  /usr/bin/python3 - "$tmp/rt.json" "$tmp/rt.err" <<'PY' || fail "realtime figures: $(cat "$tmp/rt.err")"
import json, sys
s = json.load(open(sys.argv[1]))
rt = s["realtime"]
print("realtime:", json.dumps(rt), "max error mm:", s["max_abs_error_mm"])
assert s["mode"] == "realtime"
# The median tick is one period or more: the plant never bursts to catch up.
assert rt["period_p50_us"] > 900, rt
if s["safety"]["ok"]:
    assert s["steps"] == 5000 and rt["ticks"] == 5000, rt
    # A controller that answers most states tracks within 1 mm. On a machine busy elsewhere (a
    # sanitized build beside other work: 4,643 of 5,000 stale once) most torques are held
    # for ticks, and tracking is not the controller's any more; what must hold then is below.
    if rt["stale_commands"] < 0.2 * rt["ticks"]:
        assert max(s["max_abs_error_mm"]) < 1.0, s["max_abs_error_mm"]
else:
    # Held torques on a starved machine can push a joint past its limit: the plant must then
    # have tripped at that step, named it, and held the arm (exit 3), with every step recorded.
    safety = s["safety"]
    assert safety["safe_state"] == "hold" and safety["reason"], safety
    assert s["steps"] == rt["ticks"] > 0, (s["steps"], rt)
PY
  pass
}

case_watchdog() {
  # SIGKILL and SIGSTOP for 1 s of each node mid-run, over UDP and over shared memory. Lockstep: a paused node only pauses the run (the same state_sha256 as
  # in-process); a killed controller or trajectory leaves the plant holding the arm (exit 3,
  # the summary says why); a killed plant ends the run at once.
  # Realtime: a silent controller makes the plant hold the arm within plant.command_timeout, a
  # silent trajectory makes the controller hold it; the arm stays inside its velocity limits.
  # Nothing is left behind, in the process table or in /dev/shm.
  mode=${case_name#watchdog_}
  cfg=$src/configs/paper_sim1.json
  segments_before=$(shm_segments)
  [ "$mode" = lockstep ] && ref=$(sim_hash "$cfg" --set duration=3)
  for victim in controller_node trajectory_node plant_node; do
    for how in KILL@udp KILL STOP STOP@udp; do
      sig=${how%@udp}
      [ "$victim/$sig/$mode" = "plant_node/STOP/realtime" ] && continue  # the plant's own clock
      # Lockstep: a pause only pauses the run, and a kill ends it, on either profile.
      [ "$how/$mode" = STOP@udp/lockstep ] || [ "$how/$mode" = KILL/lockstep ] && continue
      [ "$victim/$how" = plant_node/KILL ] && continue  # the launcher's readers: see below
      # Under the sanitizers, which look for memory errors in the nodes' ends rather than for
      # the transports' timing, a realtime controller or trajectory is killed over shared memory
      # and paused over UDP only.
      [ -n "${SUBTASK_TEST_SANITIZED:-}" ] && [ "$mode" = realtime ] && [ "$victim" != plant_node ] \
        && { [ "$how" = KILL@udp ] || [ "$how" = STOP ]; } && continue
      out=$tmp/$victim-$how
      duration=3
      [ "$sig/$mode" = KILL/lockstep ] && duration=600  # killed long before its end
      # Realtime: 200 ms, four times the default, which a busy machine can miss by itself; the
      # pause is five times that, so a loop held by the paused peer cannot pass for a timely trip.
      # The controller's hold is what a lost trajectory must cause: there the plant's watchdog
      # gets a timeout a busy machine cannot reach.
      timeout=0.2
      [ "$victim/$mode" = trajectory_node/realtime ] && timeout=1
      # The plant is killed over UDP only: a node killed while it holds the launcher's
      # shared-memory port lock can leave the launcher blind for the rest of the run (docs/
      # safety.md). In realtime the controller and the trajectory are killed and paused over
      # both profiles: on the default one a dead or paused peer's port lock must not hold the
      # plant's loop, whose watchdog then trips on time, and the launcher removes what a killed
      # node left in /dev/shm.
      transport=()
      [ "${how#*@}" = udp ] && transport=(--set dds.profile=udp_loopback)
      for attempt in 1 2 3; do
        "$bin/subtask" run "$cfg" --set mode="$mode" --set duration=$duration --set plant.command_timeout=$timeout \
          "${transport[@]}" "${dds[@]}" --out "$out" >"$out.json" 2>"$out.err" &
        launcher=$!
        children+=("$launcher")
        # Mid-run: once the recording has a few hundred steps (it is flushed every 250 ms).
        if wait_until 120 "$launcher" larger_than "$out/run.mcap" 300000; then
          pids=$(pgrep -P "$launcher" | tr '\n' ' ')
          target=$(pgrep -P "$launcher" -f "$victim") && break
        elif ! exited "$launcher"; then
          fail "$victim/$how: no recording after 120 s: $(cat "$out.err")"
        fi
        # The run ended before the hit. In realtime a starved machine can hold the arm by
        # itself (a torque later than the timeout): the safe state working, so the run is
        # tried again; anything else is a failure.
        timeout 60 tail --pid="$launcher" -f /dev/null || fail "$victim/$how: the launcher did not end within 60 s"
        wait "$launcher"
        code=$?
        reason=$(field "$out.json" "['safety']['reason']" 2>/dev/null)
        [ "$mode/$code" = realtime/3 ] && [ -n "$reason" ] \
          || fail "$victim is not running: the run ended first, exit $code: $(cat "$out.err")"
        echo "$mode $victim SIG$how: attempt $attempt held the arm before the hit: $reason"
        [ "$attempt" -lt 3 ] || fail "$victim/$how: three runs held the arm before the hit"
        rm -rf "$out"
      done
      kill -"$sig" "$target"
      if [ "$sig" = STOP ]; then sleep 1; kill -CONT "$target"; fi
      timeout 60 tail --pid="$launcher" -f /dev/null || fail "$victim/$how: the launcher did not end within 60 s"
      wait "$launcher"
      code=$?
      echo "$mode $victim SIG$how: exit $code: $(tail -1 "$out.err")"
      expect_code=3
      case $victim/$sig/$mode in
        */STOP/lockstep) expect_code=0 ;;
        plant_node/KILL/*) expect_code=1 ;;
      esac
      [ "$code" -eq "$expect_code" ] || fail "$victim/$how: exit $code, expected $expect_code: $(cat "$out.err")"
      for p in $pids; do kill -0 "$p" 2>/dev/null && fail "$victim/$how: process $p is left behind"; done
      case $expect_code in
        0) [ "$(field "$out.json" "['state_sha256']")" = "$ref" ] || fail "$victim/$how: the paused run differs" ;;
        1) grep -q "plant_node was killed by signal 9" "$out.err" || fail "$victim/$how: $(cat "$out.err")" ;;
        3) /usr/bin/python3 - "$out.json" "$victim" "$mode" <<'PY' || fail "$victim/$how: summary: $(cat "$out.err")"
import json, sys
s, victim, mode = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
safety = s["safety"]
assert not safety["ok"], safety
# The supervisor trips right after the step that leaves a limit: a little past it at most.
assert s["max_joint_speed_ratio"] < 1.05, s["max_joint_speed_ratio"]
if mode == "realtime" and victim == "trajectory_node":
    assert safety["setpoint_held_from_step"] > 0, safety
    if safety["safe_state"]:
        # A starved machine (a sanitized build beside other work: 931 of 1,236 torques stale
        # once) can push the held arm past a limit: then the plant holds it and names the limit.
        assert safety["safe_state"] == "hold" and "beyond its limit" in safety["reason"], safety
    else:
        assert max(s["max_abs_error_mm"]) < 1.0, s["max_abs_error_mm"]
else:
    assert safety["safe_state"] == "hold" and "controller_node" in safety["reason"], safety
if mode == "realtime" and victim == "controller_node":
    # The watchdog's wall time at the trip, far below the 1 s pause: the loop was not held.
    import re
    silence = float(re.search(r"no new joint_torque for ([0-9.]+) ms", safety["reason"]).group(1))
    assert silence < 800, safety["reason"]
PY
        ;;
      esac
    done
  done
  left=$(shm_left) && [ -z "$left" ] || fail "left in /dev/shm: $left"
  pass
}

case_udp_arm() {
  # The example driver (examples/udp_arm): the arm in a process of its own, on its own clock,
  # over UDP, as the run's plant under `subtask run --plant`. With 1 % of the datagrams lost
  # either way, the run completes and the losses are counted; when the device process is
  # killed mid-run, the driver puts the run in its safe state and exits 3 naming the device. The
  # C driver on the C ABI's kit runs the same arm. Nothing is left in /dev/shm.
  cfg=$src/configs/paper_sim2.json
  segments_before=$(shm_segments)
  port=$(/usr/bin/python3 -c "import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
  export SUBTASK_UDP_ARM_PORT=$port
  rt=(--set mode=realtime --set trajectory.duration=15 --set plant.command_timeout=1 "${dds[@]}")
  # arm_run OUT DRIVER DURATION [DEVICE ARGS...]: a run through DRIVER against a fresh device;
  # the launcher's exit code in $code, its output in OUT.json and OUT.err, the device's in OUT.dev.
  arm_run() {
    local out=$1 driver=$2 duration=$3 device
    shift 3
    "$bin/udp_arm_device" --config "$cfg" --port "$port" --lifetime 300 "$@" 2>"$out.dev" &
    device=$!
    children+=("$device")
    timeout 120 "$bin/subtask" run "$cfg" --set duration="$duration" "${rt[@]}" --plant "$driver" >"$out.json" 2>"$out.err"
    code=$?
    kill -TERM "$device"
    wait "$device"
  }
  arm_run "$tmp/lossy" "$bin/udp_arm_node" 5 --loss 0.01 --seed 7
  echo "lossy: exit $code; $(grep -h 'udp_arm' "$tmp/lossy.err" "$tmp/lossy.dev" | tr '\n' ' ')"
  [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || fail "lossy run: exit $code: $(cat "$tmp/lossy.err")"
  grep -qE "udp_arm_node: [0-9]+ states received, [1-9][0-9]* never came" "$tmp/lossy.err" \
    || fail "the driver did not count the lost states: $(cat "$tmp/lossy.err")"
  grep -qE "lost on purpose: [1-9][0-9]* states, [1-9][0-9]* commands" "$tmp/lossy.dev" || fail "device: $(cat "$tmp/lossy.dev")"
  /usr/bin/python3 - "$tmp/lossy.json" <<'PY' || fail "lossy run: $(cat "$tmp/lossy.err")"
import json, sys
s = json.load(open(sys.argv[1]))
print("udp arm:", s["realtime"]["stale_commands"], "stale of", s["realtime"]["ticks"], "max error mm:", s["max_abs_error_mm"])
if s["safety"]["ok"]:
    assert s["steps"] == 5000, s["steps"]
    # The tracking bound only where the machine left the controller its cycles (a busy one
    # made 17 % of the commands stale and 1.8 mm): the bench measures tracking (docs/drivers.md).
    if s["realtime"]["stale_commands"] < 0.05 * s["realtime"]["ticks"]:
        assert max(s["max_abs_error_mm"]) < 1.5, s["max_abs_error_mm"]
else:  # a starved machine: the limit left is named, the arm held
    assert s["safety"]["safe_state"] == "hold" and s["safety"]["reason"], s["safety"]
PY
  # The same arm through the C driver (examples/udp_arm/udp_arm_driver.c, the C ABI's kit).
  arm_run "$tmp/c" "$bin/udp_arm_driver" 2
  echo "C driver: exit $code"
  [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || fail "C driver: exit $code: $(cat "$tmp/c.err")"
  [ "$(field "$tmp/c.json" "['steps']")" -gt 0 ] || fail "C driver: no steps: $(cat "$tmp/c.err")"
  "$bin/udp_arm_device" --config "$cfg" --port "$port" --lifetime 300 2>"$tmp/dev2.err" &
  device=$!
  children+=("$device")
  "$bin/subtask" run "$cfg" --set duration=600 "${rt[@]}" --plant "$bin/udp_arm_node" --out "$tmp/killed" \
    >"$tmp/killed.json" 2>"$tmp/killed.err" &
  launcher=$!
  children+=("$launcher")
  wait_until 120 "$launcher" larger_than "$tmp/killed/run.mcap" 300000 || fail "the run did not start: $(cat "$tmp/killed.err")"
  kill -9 "$device"
  timeout 60 tail --pid="$launcher" -f /dev/null || fail "the launcher did not end within 60 s"
  wait "$launcher"
  code=$?
  echo "device killed: exit $code: $(grep 'safe state' "$tmp/killed.err" | head -1)"
  [ "$code" -eq 3 ] || fail "device killed: exit $code, expected 3: $(cat "$tmp/killed.err")"
  /usr/bin/python3 - "$tmp/killed.json" "$port" <<'PY' || fail "device killed: $(cat "$tmp/killed.err")"
import json, sys
safety = json.load(open(sys.argv[1]))["safety"]
assert safety["safe_state"] == "hold", safety
assert f"the udp arm at 127.0.0.1:{sys.argv[2]} began no cycle" in safety["reason"], safety
PY
  left=$(shm_left) && [ -z "$left" ] || fail "left in /dev/shm: $left"
  pass
}

case_watchdog_by_hand() {
  # Nodes started by hand, realtime: SIGKILL the controller mid-run. The plant holds the arm,
  # says why and exits 3 (it used to run on the last torque to 474x the velocity limit and exit 0).
  cfg=$src/configs/paper_sim1.json
  args=(--config "$cfg" --set mode=realtime --set duration=600 --set dds.recorders=1 "${dds[@]}")
  "$bin/plant_node" "${args[@]}" 2>"$tmp/p.err" & p=$!
  "$bin/controller_node" "${args[@]}" 2>"$tmp/c.err" & c=$!
  "$bin/trajectory_node" "${args[@]}" 2>"$tmp/t.err" & t=$!
  # A recorder, whose file shows the run under way (it is flushed every 250 ms).
  "$bin/subtask" record "${args[@]}" --out "$tmp/run.mcap" 2>"$tmp/r.err" & r=$!
  children+=("$p" "$c" "$t" "$r")
  wait_until 120 "$p" larger_than "$tmp/run.mcap" 300000 || fail "the plant ended early or did not start: $(cat "$tmp/p.err")"
  kill -9 "$c"
  timeout 60 tail --pid="$p" -f /dev/null || fail "the plant did not end within 60 s"
  wait "$p"
  code=$?
  [ "$code" -eq 3 ] || fail "plant exit $code: $(cat "$tmp/p.err")"
  grep -q "ended in its safe state (hold): step [0-9]*: controller_node sent no new joint_torque" "$tmp/p.err" \
    || fail "plant: $(cat "$tmp/p.err")"
  timeout 60 tail --pid="$t" -f /dev/null || fail "the trajectory did not end"
  kill -INT "$r"
  wait "$r"
  pass
}

case_secure() {
  # DDS Security (subtask security init): a secure lockstep run gives the in-process
  # state_sha256. Into its session, once it is stepping: a recorder without an identity receives
  # nothing; a controller with no identity never matches and is reported by the run's nodes;
  # and the run is unchanged. The intruders wait for the run's "stepping": started beside its
  # own participants they spoiled 6 of 31 runs under the sanitizers on a loaded machine, started
  # then 0 of 33 (a race in Fast DDS 2.9.1, docs/security.md, which still stalls about 1 secure
  # start-up in 25 there). Then, one after the other: a controller with the trajectory's
  # identity, and one with a recorder's (which may read everything but publish no joint_torque),
  # are refused by name, and Fast DDS's errors about them go to stderr, not to stdout. They come
  # after the run, since a participant with an identity that leaves a secure one can have its
  # permissions freed twice there (another race in Fast DDS 2.9.1, docs/security.md). The run
  # waits up to 60 s for its peers: a generous bound on a secure start-up under the sanitizers.
  # A live view counted as one of the run's recorders (subtask view --as-recorder) takes the
  # recorder's identity and reads the run.
  cfg=$src/configs/paper_sim1.json
  "$bin/subtask" security init "$tmp/sec" 2>"$tmp/init.err" || fail "security init: $(cat "$tmp/init.err")"
  for f in ca.pem governance.p7s plant.cert.pem plant.key.pem plant.permissions.p7s recorder.permissions.p7s; do
    [ -s "$tmp/sec/$f" ] || fail "security init made no $f"
  done
  [ "$(stat -c %a "$tmp/sec/plant.key.pem")" = 600 ] || fail "plant.key.pem is readable by others"
  [ "$(stat -c %a "$tmp/sec/plant.cert.pem")" = 644 ] || fail "plant.cert.pem is not readable by every role's user"
  # The CA's key signs, and stays out of the runtime folder.
  [ ! -e "$tmp/sec/ca.key.pem" ] && [ -s "$tmp/sec-ca/ca.key.pem" ] || fail "the CA's key is in the runtime folder"
  [ "$(stat -c %a "$tmp/sec-ca/ca.key.pem")" = 600 ] || fail "ca.key.pem is readable by others"
  # A role is protected by its key's owner: a process of another user can neither read the key
  # nor start as that role, and says which role it cannot take. (Needs root to set up.)
  if [ "$(id -u)" = 0 ] && command -v setpriv >/dev/null && getent passwd daemon >/dev/null; then
    chmod 755 "$tmp"
    "$bin/subtask" security init "$tmp/owned" --owner controller=daemon 2>"$tmp/owned.err" \
      || fail "security init --owner: $(cat "$tmp/owned.err")"
    [ "$(stat -c %U "$tmp/owned/controller.key.pem")" = daemon ] || fail "--owner did not give the key away"
    as_daemon=(setpriv --reuid=daemon --regid=daemon --clear-groups)
    "${as_daemon[@]}" cat "$tmp/owned/controller.key.pem" >/dev/null || fail "daemon cannot read its own key"
    ! "${as_daemon[@]}" cat "$tmp/owned/plant.key.pem" >/dev/null 2>&1 || fail "daemon can read the plant's key"
    if "${as_daemon[@]}" test -x "$bin/plant_node" -a -r "$cfg"; then  # not where a folder above is private
      "${as_daemon[@]}" "$bin/plant_node" --config "$cfg" --set dds.security="$tmp/owned" "${dds[@]}" 2>"$tmp/unowned.err"
      code=$?
      [ $code -eq 1 ] && grep -q "plant.key.pem: not readable by this user, so it cannot take the role 'plant'" \
        "$tmp/unowned.err" || fail "a plant_node of another user (exit $code): $(cat "$tmp/unowned.err")"
    fi
  fi
  ref=$(sim_hash "$cfg" --set duration=4)
  secure=(--set dds.security="$tmp/sec" --session secure)
  "$bin/subtask" view --config "$cfg" "${secure[@]}" "${dds[@]}" --listen 127.0.0.1:0 --until-end --as-recorder \
    2>"$tmp/view.err" &
  viewer=$!
  "$bin/subtask" run "$cfg" --set duration=4 --set dds.peer_timeout=60 --set dds.recorders=2 "${secure[@]}" "${dds[@]}" \
    >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=("$viewer" "$launcher")
  wait_until 180 "$launcher" grep -q "^subtask run: stepping" "$tmp/run.err" \
    || fail "the secure run did not start: $(cat "$tmp/run.err")"
  "$bin/subtask" record --follow --session secure "${dds[@]}" --out "$tmp/eavesdrop.mcap" 2>"$tmp/eavesdrop.err" &
  eavesdropper=$!
  forged=(--config "$cfg" --set dds.peer_timeout=5 "${dds[@]}")
  "$bin/controller_node" "${forged[@]}" --session secure 2>"$tmp/anonymous.err" &
  anonymous=$!
  children+=("$eavesdropper" "$anonymous")
  wait "$launcher" || fail "secure run: $(cat "$tmp/run.err")"
  [ "$(field "$tmp/run.json" "['state_sha256']")" = "$ref" ] || fail "the secure run differs from the in-process one"
  wait_until 120 "$viewer" exited "$viewer" || fail "the secure view did not end with the run: $(cat "$tmp/view.err")"
  wait "$viewer" || fail "the secure view exited $?: $(cat "$tmp/view.err")"
  # Best-effort readers: of the run's 20,009 samples, at least half (every one, here).
  read=$(grep -oE "[0-9]+ messages read" "$tmp/view.err" | grep -oE "^[0-9]+")
  [ "${read:-0}" -ge 10000 ] || fail "the secure view read ${read:-nothing}: $(cat "$tmp/view.err")"
  echo "the secure view read $read messages"
  grep -q "plant_node: refused participant .*: not authenticated (DDS Security)" "$tmp/run.err" \
    || fail "the participants without an identity were not reported: $(cat "$tmp/run.err")"
  timeout 120 "$bin/controller_node" "${forged[@]}" "${secure[@]}" --set dds.identity=trajectory \
    >"$tmp/as_trajectory.out" 2>"$tmp/as_trajectory.err"
  [ $? -eq 1 ] && grep -q "could not create a reader on '.*task_setpoint' (DDS Security: not permitted to identity 'trajectory')" \
    "$tmp/as_trajectory.err" || fail "as the trajectory: $(cat "$tmp/as_trajectory.err")"
  timeout 120 "$bin/controller_node" "${forged[@]}" "${secure[@]}" --set dds.identity=recorder \
    >"$tmp/as_recorder.out" 2>"$tmp/as_recorder.err"
  [ $? -eq 1 ] && grep -q "could not create a writer on '.*joint_torque' (DDS Security: not permitted to identity 'recorder')" \
    "$tmp/as_recorder.err" || fail "as a recorder: $(cat "$tmp/as_recorder.err")"
  for who in as_trajectory as_recorder; do
    grep -q "topic not found in allow rule" "$tmp/$who.err" && [ ! -s "$tmp/$who.out" ] \
      || fail "$who: Fast DDS's errors are not on stderr alone: $(cat "$tmp/$who.out")"
  done
  wait "$anonymous"
  [ $? -eq 4 ] && grep -q "timed out .* waiting for a plant_node" "$tmp/anonymous.err" \
    || fail "without an identity: $(cat "$tmp/anonymous.err")"
  kill -INT "$eavesdropper"
  wait "$eavesdropper"
  "$bin/subtask" info "$tmp/eavesdrop.mcap" >"$tmp/eavesdrop.json" || fail "eavesdropper's file"
  [ "$(field "$tmp/eavesdrop.json" "['messages']")" = 0 ] || fail "a recorder without an identity received: $(cat "$tmp/eavesdrop.json")"
  pass
}

case_ros2_wire() {
  # dds.ros2: every topic under ROS 2's names ("rt/...", "subtask::msg::dds_::T_"), the lockstep
  # run still bit-identical to the in-process one, and a subscriber built from ROS 2's message
  # definitions alone gets every joint state on rt/<namespace>/joint_states: the URDF's joint
  # names, the simulated time as stamp, exactly the recorded q and qd. The trajectory starts
  # once that subscriber has matched, and it asks for transient local durability, so a state
  # written before the plant's side of the match is not lost to it.
  cfg=$src/configs/paper_sim1.json
  ros2=(--set dds.ros2=true --set duration=2)
  ref=$(sim_hash "$cfg" --set duration=2) || fail "sim"
  timeout 300 "$bin/subtask" run "$cfg" "${ros2[@]}" --local plant_node,controller_node --session ros2 --out "$tmp/run" \
    "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  "$bin/ros2_subscriber" "$src/configs/dds_profiles.xml" loopback "$domain" "rt/${topic_prefix}ros2/joint_states" 2001 \
    "$tmp/states.csv" 120 >"$tmp/sub.out" 2>"$tmp/sub.err" &
  subscriber=$!
  children+=("$subscriber")
  wait_until 120 "$subscriber" grep -q matched "$tmp/sub.out" || fail "the ROS 2 subscriber never matched: $(cat "$tmp/sub.err" "$tmp/run.err")"
  timeout 300 "$bin/trajectory_node" --config "$cfg" "${ros2[@]}" --session ros2 --set dds.recorders=1 "${dds[@]}" \
    2>"$tmp/t.err" || fail "trajectory_node: $(cat "$tmp/t.err")"
  wait "$launcher" || fail "run: $(cat "$tmp/run.err")"
  wait "$subscriber" || fail "the ROS 2 subscriber: $(cat "$tmp/sub.err")"
  [ "$(field "$tmp/run.json" "['state_sha256']")" = "$ref" ] || fail "with dds.ros2 the run differs from the in-process one"
  "$bin/subtask" export "$tmp/run/run.mcap" --csv "$tmp/csv" >/dev/null || fail "export"
  "$bin/subtask" info "$tmp/run/run.mcap" >"$tmp/info.json" || fail "info"
  /usr/bin/python3 - "$tmp" "$topic_prefix" "$src/robots/lwa4d.urdf" <<'PY' || fail "the ROS 2 joint states"
import csv, glob, json, sys
import xml.etree.ElementTree as ET
tmp, prefix, urdf = sys.argv[1:]
names = [j.get("name") for j in ET.parse(urdf).getroot().iter("joint") if j.get("type") == "revolute"]
topics = [t["topic"] for t in json.load(open(f"{tmp}/info.json"))["topics"]]
assert all(t.startswith(f"rt/{prefix}ros2/") for t in topics), topics
states = list(csv.DictReader(open(glob.glob(f"{tmp}/csv/*_joint_state.csv")[0])))
got = list(csv.reader(open(f"{tmp}/states.csv")))
assert len(got) == len(states) == 2001, (len(got), len(states))
for row, state in zip(got, states):
    sec, nanosec, frame = int(row[0]), int(row[1]), row[2]
    assert frame == "arm_base_link" and row[3:10] == names, row[:10]
    assert sec * 1_000_000_000 + nanosec == round(float(state["t"]) * 1e9), (row[:2], state["t"])
    values = [float(v) for v in row[10:]]
    q = [float(state[f"q_{i}"]) for i in range(7)]
    qd = [float(state[f"qd_{i}"]) for i in range(7)]
    assert values[:7] == q and values[7:14] == qd and len(values) == 21, (state["k"], values, q)
print("2001 joint states, every one with its names, stamp, q and qd")
PY
  pass
}

case_nodes_by_hand() {
  # Nodes started by hand in any order wait for their peers and finish the run; SIGINT stops
  # each cleanly (exit 130) with nothing of its own left in /dev/shm. A trajectory of one's own
  # in C on the trajectory node kit (examples/c/line_trajectory.c) takes the role and is tracked;
  # a controller in C on the controller node kit (examples/c/controller_node.c) gives the C++
  # controller's state stream, for either task.
  for n in paper_sim2 pose_sim3; do
    c_cfg=$src/configs/$n.json
    timeout 300 "$bin/subtask" run "$c_cfg" --local plant_node,trajectory_node --session "c$n" --set duration=4 \
      "${dds[@]}" >"$tmp/c_law.json" 2>"$tmp/c_law.err" & launcher=$!
    children+=("$launcher")
    timeout 300 "$bin/c_controller_node" --config "$c_cfg" --session "c$n" --set duration=4 --set dds.recorders=1 \
      "${dds[@]}" 2>"$tmp/c_law_node.err" || fail "$n: the C controller: $(cat "$tmp/c_law_node.err")"
    wait "$launcher" || fail "$n: the run with the C controller: $(cat "$tmp/c_law.err")"
    [ "$(field "$tmp/c_law.json" "['state_sha256']")" = "$(sim_hash "$c_cfg" --set duration=4)" ] \
      || fail "$n: the C controller's state stream differs from the in-process run's"
  done
  cfg=$src/configs/paper_sim1.json
  segments_before=$(shm_segments)
  timeout 300 "$bin/subtask" run "$cfg" --local plant_node,controller_node --session line --set duration=4 \
    "${dds[@]}" >"$tmp/line.json" 2>"$tmp/line.err" & launcher=$!
  children+=("$launcher")
  timeout 300 "$bin/c_line_trajectory" --config "$cfg" --session line --set duration=4 --set dds.recorders=1 \
    "${dds[@]}" 2>"$tmp/line_node.err" || fail "the C trajectory: $(cat "$tmp/line_node.err")"
  wait "$launcher" || fail "the run with the C trajectory: $(cat "$tmp/line.err")"
  [ "$(field "$tmp/line.json" "['steps']")" = 4000 ] || fail "$(cat "$tmp/line.json")"
  /usr/bin/python3 -c "import json, sys; e = json.load(open(sys.argv[1]))['max_abs_error_mm']; sys.exit(max(e) > 0.5)" \
    "$tmp/line.json" || fail "the C trajectory was not tracked within 0.5 mm: $(cat "$tmp/line.json")"
  "$bin/trajectory_node" --config "$cfg" --set duration=1 "${dds[@]}" 2>"$tmp/t.err" & t=$!
  sleep 1
  "$bin/controller_node" --config "$cfg" --set duration=1 "${dds[@]}" 2>"$tmp/c.err" & c=$!
  sleep 1
  "$bin/plant_node" --config "$cfg" --set duration=1 "${dds[@]}" 2>"$tmp/p.err" & p=$!
  children+=("$t" "$c" "$p")
  for pid in "$p" "$c" "$t"; do wait "$pid" || fail "a node failed: $(cat "$tmp"/*.err)"; done
  grep -q "lockstep 1000 steps" "$tmp/p.err" || fail "plant: $(cat "$tmp/p.err")"
  for node in plant_node controller_node trajectory_node; do
    "$bin/$node" --config "$cfg" --set duration=600 "${dds[@]}" 2>"$tmp/$node.err" &
    children+=($!)
  done
  sleep 2
  for pid in "${children[@]: -3}"; do kill -INT "$pid"; done
  for pid in "${children[@]: -3}"; do
    wait "$pid"
    code=$?
    [ "$code" -eq 130 ] || fail "a node exited $code after SIGINT: $(cat "$tmp"/*_node.err)"
  done
  left=$(shm_left) && [ -z "$left" ] || fail "left in /dev/shm after SIGINT: $left"
  pass
}

case_subtask_switch() {
  # Switch none -> min_motion at step 4000 of a running simulation 1: the controller's status
  # shows it, and the self-motion that simulation 1 leaves running dies out.
  "$bin/subtask" run "$src/configs/paper_sim1.json" --set duration=8 --session switch "${dds[@]}" \
    >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  timeout 60 "$bin/subtask" set-subtask min_motion --at-step 4000 --config "$src/configs/paper_sim1.json" \
    --session switch "${dds[@]}" >"$tmp/set.out" 2>&1 || fail "set-subtask: $(cat "$tmp/set.out")"
  grep -q "controller_node runs subtask min_motion since step 4000" "$tmp/set.out" || fail "$(cat "$tmp/set.out")"
  wait "$launcher" || fail "run: $(cat "$tmp/run.err")"
  switched=$(field "$tmp/run.json" "['final_eN_norm']")
  "$bin/subtask" sim "$src/configs/paper_sim1.json" --set duration=8 --quiet >"$tmp/plain.json"
  plain=$(field "$tmp/plain.json" "['final_eN_norm']")
  echo "final |eN_dot|: switched $switched, unswitched $plain"
  /usr/bin/python3 -c "import sys; a, b = map(float, sys.argv[1:]); sys.exit(not (a < 1e-3 and b > 0.1))" \
    "$switched" "$plain" || fail "behaviour did not change"
  pass
}

case_two_hosts() {
  # Plant in one network namespace, controller, trajectory and the recorder in another, over a
  # veth pair with private addresses and the subnet profile; same state_sha256 as in-process.
  if ! ip netns add "st_probe_$$" 2>/dev/null; then
    # CI runs as root and must run this case; elsewhere it is a skip ctest reports as one.
    [ "${CI:-}" = "true" ] && fail "CI needs network namespaces (ip netns add failed)"
    echo "SKIP: this machine does not allow network namespaces (ip netns add failed)"
    exit 77
  fi
  ip netns del "st_probe_$$"
  a="st_a_$$" b="st_b_$$"
  trap 'ip netns del "$a" 2>/dev/null; ip netns del "$b" 2>/dev/null; cleanup' EXIT
  ip netns add "$a" && ip netns add "$b" || fail "netns"
  ip link add "veth_a$$" netns "$a" type veth peer name "veth_b$$" netns "$b" || fail "veth"
  ip -n "$a" addr add 10.77.0.1/24 dev "veth_a$$"
  ip -n "$b" addr add 10.77.0.2/24 dev "veth_b$$"
  for ns in "$a" "$b"; do
    ip -n "$ns" link set lo up
  done
  ip -n "$a" link set "veth_a$$" up
  ip -n "$b" link set "veth_b$$" up
  ip -n "$a" route add 224.0.0.0/4 dev "veth_a$$"
  ip -n "$b" route add 224.0.0.0/4 dev "veth_b$$"
  cfg=$src/configs/paper_sim2.json
  net=(--set dds.profile=subnet --set duration=2)
  ref=$(sim_hash "$cfg" --set duration=2)
  ip netns exec "$a" "$bin/plant_node" --config "$cfg" --session hosts "${net[@]}" "${dds[@]}" --set dds.recorders=1 \
    >"$tmp/plant.out" 2>&1 &
  children+=($!)
  ip netns exec "$b" timeout 120 "$bin/subtask" run "$cfg" --local controller_node,trajectory_node --session hosts \
    "${net[@]}" "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" || fail "run: $(cat "$tmp/run.err" "$tmp/plant.out")"
  got=$(field "$tmp/run.json" "['state_sha256']")
  [ "$got" = "$ref" ] || fail "two hosts $got, in-process $ref"
  pass
}

case_commands_in_order() {
  # 20 commands back to back (alternating subtasks and gains) during a lockstep run: each is
  # applied once, in order, and every one is in the recording (applied_command, with its step).
  "$bin/subtask" run "$src/configs/paper_sim3.json" --set duration=3600 --session cmds --out "$tmp/run" \
    "${dds[@]}" >/dev/null 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  : >"$tmp/ids"
  # A generous wait for each acknowledgement: a busy machine may hold the run for seconds.
  ack=(--set dds.peer_timeout=50)
  for i in $(seq 20); do
    if [ $((i % 2)) -eq 1 ]; then args=(min_motion); else args=(manipulability --kp $((100 + i)) --kv $((90 + i))); fi
    timeout 60 "$bin/subtask" set-subtask "${args[@]}" --config "$src/configs/paper_sim3.json" --session cmds \
      "${dds[@]}" "${ack[@]}" >"$tmp/set.out" 2>&1 || fail "command $i: $(cat "$tmp/set.out" "$tmp/run.err")"
    grep -oE '\(command [0-9]+\)' "$tmp/set.out" | grep -oE '[0-9]+' >>"$tmp/ids"
  done
  timeout 60 "$bin/subtask" set-subtask none --kp 2e6 --config "$src/configs/paper_sim3.json" --session cmds \
    "${dds[@]}" >"$tmp/set.out" 2>&1
  [ $? -eq 2 ] && grep -q "controller.kp: 2e+06 is outside the allowed range" "$tmp/set.out" \
    || fail "a gain out of range: $(cat "$tmp/set.out")"
  kill -INT "$launcher"
  # SIGINT stops every node within dds.peer_timeout and a grace: 120 s is a hang, named here
  # with what is left (once, in a sanitized suite, ctest's timeout ended this case instead).
  wait_until 120 "$launcher" exited "$launcher" ||
    fail "the run did not end within 120 s of SIGINT: $(ps -o pid,stat,args --ppid "$launcher"; cat "$tmp/run.err")"
  wait "$launcher"
  [ $? -eq 130 ] || fail "the run did not stop on SIGINT: $(cat "$tmp/run.err")"
  "$bin/subtask" export "$tmp/run/run.mcap" --csv "$tmp/csv" || fail "export"
  /usr/bin/python3 - "$tmp/ids" "$tmp/csv" <<'PY' || fail "commands"
import csv, glob, sys
ids = [int(line) for line in open(sys.argv[1])]
assert len(ids) == 20, ids
def rows(topic):
    return list(csv.DictReader(open(glob.glob(f"{sys.argv[2]}/*{topic}.csv")[0])))
recorded = [int(r["id"]) for r in rows("applied_command")]
assert recorded == ids, (recorded, ids)
steps = [int(r["apply_at_k"]) for r in rows("applied_command")]
assert steps == sorted(steps), steps
applied = []
for r in rows("controller_status"):
    c = int(r["command_id"])
    if c and (not applied or applied[-1] != c):
        applied.append(c)
assert applied == ids, (applied, ids)
print("20 commands applied in order and recorded")
PY
  pass
}

case_plant_memory_flat() {
  # Nothing subscribes to a topic it does not consume: plant_node's resident memory over a
  # 60 s lockstep run stays within 2 MB of its value a sixth of the way in (about 10 s).
  # Simulation 2: simulation 1's free self-motion takes joint 7 out of its range after 31 s.
  "$bin/subtask" run "$src/configs/paper_sim2.json" --set duration=60 --no-record "${dds[@]}" \
    >/dev/null 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  : >"$tmp/rss"
  while kill -0 "$launcher" 2>/dev/null; do
    plant=$(pgrep -P "$launcher" -x plant_node)
    [ -n "$plant" ] && awk '/^VmRSS/ {print $2}' "/proc/$plant/status" 2>/dev/null >>"$tmp/rss"
    sleep 0.2
  done
  wait "$launcher"
  code=$?
  [ $code -eq 0 ] || fail "run exited $code: $(cat "$tmp/run.err")"
  /usr/bin/python3 - "$tmp/rss" <<'PY' || fail "plant_node's memory grew"
import sys
rss = [int(line) for line in open(sys.argv[1]) if line.strip()]
assert len(rss) > 24, f"only {len(rss)} samples"
early = rss[len(rss) // 6]
grown = max(rss[len(rss) // 6:]) - early
print(f"plant_node RSS {early} kB at 1/6 of the run, at most {grown} kB more later ({len(rss)} samples)")
assert grown <= 2048, grown
PY
  pass
}

case_start_again() {
  # Nodes that do not find each other at start-up exit 4 ("peers not found"), and `subtask run`
  # starts them again: here the plant waits for a second recorder (dds.recorders=2), which comes
  # only once the launcher has said it starts the nodes again. That run is the in-process one,
  # every step recorded; three starts that fail so end the run with exit 1.
  cfg=$src/configs/paper_sim3.json
  want=$(sim_hash "$cfg" --set duration=2) || fail "sim"
  timeout 300 "$bin/subtask" run "$cfg" --set duration=2 --set dds.recorders=2 --set dds.peer_timeout=4 \
    --session again "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  wait_until 120 "$launcher" grep -q "starting them again (attempt 2 of 3)" "$tmp/run.err" \
    || fail "the nodes were not started again: $(cat "$tmp/run.err")"
  grep -q "plant_node: timed out after .* waiting for the subscribers of joint_state" "$tmp/run.err" \
    || fail "what the plant waited for: $(cat "$tmp/run.err")"
  "$bin/subtask" record --config "$cfg" --session again "${dds[@]}" --out "$tmp/again.mcap" 2>"$tmp/rec.err" &
  recorder=$!
  children+=("$recorder")
  wait "$launcher" || fail "the run started again: $(cat "$tmp/run.err")"
  [ "$(field "$tmp/run.json" "['state_sha256']")" = "$want" ] || fail "the run started again differs from the in-process one"
  wait "$recorder" || fail "recorder: $(cat "$tmp/rec.err")"
  "$bin/subtask" info "$tmp/again.mcap" >"$tmp/info.json" || fail "info"
  /usr/bin/python3 - "$tmp/info.json" <<'PY' || fail "the recording of the run started again"
import json, sys
state = [t for t in json.load(open(sys.argv[1]))["topics"] if t["topic"].endswith("/joint_state")][0]
assert state["count"] == 2001 and state["step_counter"]["missing"] == 0, state
PY
  # Nobody comes: three starts, then exit 1.
  timeout 300 "$bin/subtask" run "$cfg" --set duration=2 --set dds.recorders=2 --set dds.peer_timeout=2 \
    --session never "${dds[@]}" >/dev/null 2>"$tmp/never.err"
  [ $? -eq 1 ] && grep -q "starting them again (attempt 3 of 3)" "$tmp/never.err" \
    && ! grep -q "attempt 4" "$tmp/never.err" || fail "three failed starts: $(cat "$tmp/never.err")"
  pass
}

case_handshake() {
  # Nodes that run different experiments never start: a plant at 100 Hz against a controller
  # and a trajectory at 1 kHz ends all three before step 0, naming both nodes and the field.
  cfg=$src/configs/paper_sim1.json
  # refused SESSION PATTERN PLANT_SET CONTROLLER_SET: the three nodes (one --set each for the
  # plant and the controller) all exit 1 before step 0, each naming the difference (PATTERN).
  refused() {
    local p c t f pid
    "$bin/plant_node" --config "$cfg" --session "$1" --set "$3" "${dds[@]}" 2>"$tmp/p.err" & p=$!
    "$bin/controller_node" --config "$cfg" --session "$1" --set "$4" "${dds[@]}" 2>"$tmp/c.err" & c=$!
    "$bin/trajectory_node" --config "$cfg" --session "$1" "${dds[@]}" 2>"$tmp/t.err" & t=$!
    children+=($p $c $t)
    for pid in $p $c $t; do
      wait $pid
      [ $? -eq 1 ] || fail "$1: a node did not exit 1: $(cat "$tmp"/[pct].err)"
    done
    for f in p c t; do
      grep -qE "$2" "$tmp/$f.err" || fail "$1: the refusal does not name both nodes and the field: $(cat "$tmp/$f.err")"
    done
  }
  refused mismatch 'controller_node\[[0-9]+@[^]]*\]: plant.dt 0.001, plant_node\[[0-9]+@[^]]*\]: plant.dt 0.01' \
    plant.dt=0.01 plant.dt=0.001
  # A pose controller in a position run: refused the same way, naming the task.
  refused task_mismatch 'controller_node\[[0-9]+@[^]]*\]: task pose, plant_node\[[0-9]+@[^]]*\]: task position' \
    task=position task=pose
  # A second trajectory_node (another radius) joining a running run is refused by name, and the
  # run goes on with its own: the in-process state_sha256. The run must outlast both refusals,
  # which take a few seconds of wall time: 30 s of simulated time is 30,000 steps, about 10 s
  # on an idle machine (8 s, about 3 s, ended before the second plant matched in 1 of 3 runs).
  # The refused nodes join over UDP, as set-subtask does: one that opens the running nodes'
  # shared-memory ports can cost them their ports under load (docs/safety.md).
  want=$(sim_hash "$cfg" --set duration=30) || fail "sim"
  timeout 600 "$bin/subtask" run "$cfg" --set duration=30 --session dup "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=($launcher)
  # Once a command is applied, the run is under way (none -> none changes nothing).
  timeout 60 "$bin/subtask" set-subtask none --config "$cfg" --session dup "${dds[@]}" >/dev/null 2>"$tmp/set.err" \
    || fail "the run did not start: $(cat "$tmp/set.err" "$tmp/run.err")"
  timeout 60 "$bin/trajectory_node" --config "$cfg" --session dup --set trajectory.radius=0.1 "${dds[@]}" \
    --set dds.profile=udp_loopback 2>"$tmp/t2.err"
  [ $? -eq 1 ] && grep -q "refused: this session's run already has its trajectory" "$tmp/t2.err" \
    || fail "the second trajectory_node was not refused: $(cat "$tmp/t2.err")"
  # So is a second plant_node, which would otherwise publish states into the run.
  timeout 60 "$bin/plant_node" --config "$cfg" --session dup --set duration=30 "${dds[@]}" --set dds.profile=udp_loopback \
    2>"$tmp/p2.err"
  [ $? -eq 1 ] && grep -qE "refused: (this session's run already has its plant|another plant_node \(plant_node)" "$tmp/p2.err" \
    || fail "the second plant_node was not refused: $(cat "$tmp/p2.err")"
  wait $launcher || fail "the run: $(cat "$tmp/run.err")"
  [ "$(field "$tmp/run.json" "['state_sha256']")" = "$want" ] || fail "the run was disturbed"
  # A trajectory started elsewhere with exactly the arguments the launcher prints, its own
  # --set ones included (one of them needs the shell's quotes), joins and completes the run.
  sets=(--set duration=1 --set "trajectory.tilt_axis=[0, 1, 0]")
  want=$(sim_hash "$cfg" "${sets[@]}") || fail "sim"
  timeout 300 "$bin/subtask" run "$cfg" --local plant_node,controller_node "${sets[@]}" "${dds[@]}" \
    >"$tmp/run.json" 2>"$tmp/run.err" &
  launcher=$!
  children+=($launcher)
  printed() { grep -q "joins with" "$tmp/run.err"; }
  wait_until 60 $launcher printed || fail "no 'joins with' line: $(cat "$tmp/run.err")"
  args=$(sed -n 's/.*joins with \(.*\))$/\1/p' "$tmp/run.err")
  eval "timeout 300 \"\$bin/trajectory_node\" --config \"\$cfg\" $args" 2>"$tmp/t.err" || fail "trajectory_node $args: $(cat "$tmp/t.err")"
  wait $launcher || fail "the run the trajectory joined: $(cat "$tmp/run.err")"
  [ "$(field "$tmp/run.json" "['state_sha256']")" = "$want" ] || fail "the joined run differs from sim"
  pass
}

case_start_race() {
  # The step topics are VOLATILE: nothing may be lost at the start because every node
  # announces only once its endpoints have matched. 20 short runs, five at a time (discovery
  # under load is when a late match shows), each bit-identical to the in-process run. Each of
  # the five has a domain of its own (this case's and SUBTASK_TEST_SPARE_DOMAINS): every
  # participant of a domain tracks every other, and Fast DDS 2.9.1 can abort a process whose
  # lease check of a peer meets that peer's removal (docs/safety.md). Runs sharing a domain
  # are concurrent_runs.
  IFS=, read -ra domains <<<"$domain,${SUBTASK_TEST_SPARE_DOMAINS:?four spare DDS domains}"
  [ "${#domains[@]}" = 5 ] || fail "SUBTASK_TEST_SPARE_DOMAINS: four domains, not ${SUBTASK_TEST_SPARE_DOMAINS}"
  cfg=$src/configs/paper_sim2.json
  want=$(sim_hash "$cfg" --set duration=0.05) || fail "sim"
  for batch in 1 2 3 4; do
    pids=()
    for n in 1 2 3 4 5; do
      timeout 120 "$bin/subtask" run "$cfg" --set duration=0.05 --set "dds.domain=${domains[$((n - 1))]}" \
        --set "dds.prefix=$topic_prefix" \
        >"$tmp/run$n.json" 2>"$tmp/run$n.err" &
      pids+=($!)
      children+=($!)
    done
    for n in 1 2 3 4 5; do
      wait "${pids[$((n - 1))]}" || fail "batch $batch, run $n: $(cat "$tmp/run$n.err")"
      got=$(field "$tmp/run$n.json" "['state_sha256']")
      [ "$got" = "$want" ] || fail "batch $batch, run $n: $got, in-process $want"
    done
  done
  pass
}

case_concurrent_runs() {
  # Three different runs started together on one domain and prefix: each has a session of its
  # own, so each finishes with its own in-process state_sha256. Sharing a domain exposes them
  # to Fast DDS 2.9.1's lease-check abort (docs/safety.md, "A middleware abort"): a set of runs
  # that one ends that way, and only that way, is started again, up to three times.
  for attempt in 1 2 3; do
    pids=()
    for n in 1 2 3; do
      timeout 300 "$bin/subtask" run "$src/configs/paper_sim$n.json" --set duration=2 "${dds[@]}" \
        >"$tmp/run$n.json" 2>"$tmp/run$n.err" &
      pids+=($!)
      children+=($!)
    done
    failed=""
    for n in 1 2 3; do
      wait "${pids[$((n - 1))]}" || failed+=" $n"
    done
    [ -z "$failed" ] && break
    for n in $failed; do
      grep -q "check_remote_participant_liveliness.*Assertion" "$tmp/run$n.err" \
        || fail "run $n: $(cat "$tmp/run$n.err")"
    done
    echo "attempt $attempt: run(s)$failed ended by the middleware's lease-check abort"
    [ "$attempt" -lt 3 ] || fail "three attempts ended by the middleware's lease-check abort"
  done
  for n in 1 2 3; do
    want=$(sim_hash "$src/configs/paper_sim$n.json" --set duration=2) || fail "sim $n"
    got=$(field "$tmp/run$n.json" "['state_sha256']")
    [ "$got" = "$want" ] || fail "run $n: $got, in-process $want"
  done
  pass
}

case_thread_priority() {
  # dds.realtime_priority: every thread of the launcher and of every node (the middleware's
  # receive, event and discovery threads among them) runs SCHED_FIFO at it. Where the
  # process may not have it (77: skipped), loop_scheduling_test checks the refusal.
  chrt -f 7 true 2>/dev/null && [ "$(id -u)" = 0 ] || exit 77
  # Realtime, so that the run lasts its 4 s of wall time; a starved machine may trip the plant (3).
  "$bin/subtask" run "$src/configs/paper_sim2.json" --set mode=realtime --set duration=4 --set plant.command_timeout=1 \
    --no-record --set dds.realtime_priority=7 "${dds[@]}" >/dev/null 2>"$tmp/run.err" &
  launcher=$!
  children+=("$launcher")
  checked=""
  while kill -0 "$launcher" 2>/dev/null && [ "$(echo "$checked" | wc -w)" -lt 4 ]; do
    for node in subtask plant_node controller_node trajectory_node; do
      case " $checked " in *" $node "*) continue ;; esac
      pid=$launcher
      [ "$node" = subtask ] || pid=$(pgrep -P "$launcher" -x "$node") || continue
      # A node's threads once it has matched its peers (it has started them all by then).
      threads=$(ls "/proc/$pid/task" 2>/dev/null | wc -l)
      [ "$threads" -ge 4 ] || continue
      for task in /proc/"$pid"/task/*; do
        policy=$(chrt -p "${task##*/}" 2>/dev/null) || continue  # the thread has ended
        echo "$policy" | grep -q "policy: SCHED_FIFO" && echo "$policy" | grep -q "priority: 7" \
          || fail "$node thread ${task##*/} ($(cat "$task/comm")): $policy"
      done
      echo "$node: $threads threads, all SCHED_FIFO 7"
      checked="$checked $node"
    done
    sleep 0.05
  done
  wait "$launcher"
  code=$?
  [ $code -eq 0 ] || [ $code -eq 3 ] || fail "run exited $code: $(cat "$tmp/run.err")"
  [ "$(echo "$checked" | wc -w)" -eq 4 ] || fail "checked only:$checked"
  pass
}

case $case_name in
  watchdog_lockstep | watchdog_realtime) case_watchdog ;;
  *) declare -F "case_$case_name" >/dev/null || fail "unknown case $case_name"
     "case_$case_name" ;;
esac
