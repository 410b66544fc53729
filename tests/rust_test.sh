#!/usr/bin/env bash
# The Rust controller node (rust/subtask/examples/controller_node.rs, on the controller node kit)
# in place of the C++ one in lockstep runs, the pose task's too: every step, and the in-process
# run's state_sha256 (the same C++ update runs underneath); alone, it exits 4 (no peers). Then the Rust trajectory on
# the trajectory node kit, and the Rust driver of the example arm as the plant.
# usage: rust_test.sh BUILD_DIR SOURCE_DIR DOMAIN
set -uo pipefail
build=$1
src=$2
domain=$3
tmp=$(mktemp -d)
run_pid=""
cleanup() { [ -n "$run_pid" ] && kill -9 "$run_pid" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
. "$(dirname "$0")/common.sh"
case_topics "$build/bin" rust "$domain"
export RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc CARGO_TARGET_DIR=$build/rust-target SUBTASK_BUILD_DIR=$build
/usr/bin/cargo build --offline --release --example controller_node --manifest-path "$src/rust/Cargo.toml" \
  2>"$tmp/cargo.err" || fail "cargo build: $(cat "$tmp/cargo.err")"
node=$build/rust-target/release/examples/controller_node
runner=${CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER:-}  # cargo's convention (tests/CMakeLists.txt)

for n in paper_sim2 paper_sim3 pose_sim3; do
  cfg=$src/configs/$n.json
  "$build/bin/subtask" sim "$cfg" --set duration=4 --quiet >"$tmp/sim.json" || fail "sim $n"
  timeout 300 "$build/bin/subtask" run "$cfg" --set duration=4 --local plant_node,trajectory_node --session "rust$n" \
    "${dds[@]}" >"$tmp/run.json" 2>"$tmp/run.err" &
  run_pid=$!
  timeout 300 $runner "$node" --config "$cfg" --session "rust$n" --set duration=4 --set dds.recorders=1 "${dds[@]}" 2>"$tmp/node.err" \
    || fail "$n: the Rust node: $(cat "$tmp/node.err") / $(cat "$tmp/run.err")"
  wait "$run_pid" || fail "$n: subtask run: $(cat "$tmp/run.err")"
  run_pid=""
  [ "$(field "$tmp/run.json" "['steps']")" = 4000 ] || fail "$n: steps"
  a=$(field "$tmp/sim.json" "['state_sha256']")
  b=$(field "$tmp/run.json" "['state_sha256']")
  [ "$a" = "$b" ] || fail "$n: in-process $a, with the Rust controller $b"
  echo "$n: the Rust controller node gives the in-process state_sha256 $a"
done
# Alone, it finds no peers: exit 4 (EXIT_NO_PEERS) as the C++ nodes, so `subtask run` would
# start it again, naming what it waited for.
timeout 60 $runner "$node" --config "$src/configs/paper_sim1.json" --session rustalone --set dds.peer_timeout=1 "${dds[@]}" \
  2>"$tmp/alone.err"
code=$?
[ "$code" = 4 ] || fail "the Rust node without peers exited $code, not 4: $(cat "$tmp/alone.err")"
grep -q "waiting for a plant_node (publisher of joint_state)" "$tmp/alone.err" || fail "alone: $(cat "$tmp/alone.err")"
echo "without peers: exit 4"

# The Rust trajectory on the trajectory node kit (rust/subtask/examples/line_trajectory.rs) takes
# the role and gives the state stream of the C one (examples/c/line_trajectory.c): the same
# curve's arithmetic through the same kit.
/usr/bin/cargo build --offline --release --example line_trajectory --manifest-path "$src/rust/Cargo.toml" \
  2>"$tmp/cargo.err" || fail "cargo build: $(cat "$tmp/cargo.err")"
cfg=$src/configs/paper_sim1.json
for lang in c rust; do
  line=$build/bin/c_line_trajectory
  [ $lang = rust ] && line="$runner $build/rust-target/release/examples/line_trajectory"
  timeout 300 "$build/bin/subtask" run "$cfg" --set duration=4 --local plant_node,controller_node --session "line$lang" \
    "${dds[@]}" >"$tmp/line_$lang.json" 2>"$tmp/run.err" &
  run_pid=$!
  timeout 300 $line --config "$cfg" --session "line$lang" --set duration=4 --set dds.recorders=1 "${dds[@]}" \
    2>"$tmp/node.err" || fail "the $lang line trajectory: $(cat "$tmp/node.err") / $(cat "$tmp/run.err")"
  wait "$run_pid" || fail "the run with the $lang line trajectory: $(cat "$tmp/run.err")"
  run_pid=""
done
a=$(field "$tmp/line_c.json" "['state_sha256']")
b=$(field "$tmp/line_rust.json" "['state_sha256']")
[ "$a" = "$b" ] || fail "the C line trajectory gave $a, the Rust one $b"
echo "the Rust line trajectory gives the C one's state_sha256 $a"

# The example arm's driver in Rust (rust/subtask/examples/udp_arm_driver.rs, on the kit through
# subtask::run_plant_node) as the run's plant: a realtime run completes, and when the device
# process is killed the kit ends the run in its safe state, exit 3, naming the Rust driver's arm.
/usr/bin/cargo build --offline --release --example udp_arm_driver --manifest-path "$src/rust/Cargo.toml" \
  2>"$tmp/cargo.err" || fail "cargo build: $(cat "$tmp/cargo.err")"
driver=$build/rust-target/release/examples/udp_arm_driver
cfg=$src/configs/paper_sim2.json
SUBTASK_UDP_ARM_PORT=$(/usr/bin/python3 -c "import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
export SUBTASK_UDP_ARM_PORT
# Through the runner: the driver loads the sanitized library where the suite is sanitized.
printf '#!/bin/sh\nexec %s %s "$@"\n' "$runner" "$driver" >"$tmp/driver" && chmod +x "$tmp/driver"
rt=(--set mode=realtime --set trajectory.duration=15 --set plant.command_timeout=1 "${dds[@]}")
for part in completes killed; do
  "$build/bin/udp_arm_device" --config "$cfg" --port "$SUBTASK_UDP_ARM_PORT" --lifetime 300 2>"$tmp/dev.err" &
  device=$!
  duration=2
  [ $part = killed ] && duration=600
  timeout 120 "$build/bin/subtask" run "$cfg" --set duration=$duration "${rt[@]}" --plant "$tmp/driver" \
    --out "$tmp/$part" >"$tmp/$part.json" 2>"$tmp/$part.err" &
  run_pid=$!
  if [ $part = killed ]; then
    wait_until 120 "$run_pid" larger_than "$tmp/$part/run.mcap" 300000 || fail "the run did not start: $(cat "$tmp/$part.err")"
    kill -9 "$device"
  fi
  wait "$run_pid"
  code=$?
  run_pid=""
  kill -9 "$device" 2>/dev/null
  wait "$device" 2>/dev/null
  if [ $part = completes ]; then
    [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || fail "the Rust driver: exit $code: $(cat "$tmp/$part.err")"
    [ "$(field "$tmp/$part.json" "['steps']")" -gt 0 ] || fail "the Rust driver: no steps: $(cat "$tmp/$part.err")"
  else
    [ "$code" -eq 3 ] || fail "device killed under the Rust driver: exit $code, expected 3: $(cat "$tmp/$part.err")"
    grep -q "the udp arm (Rust driver) began no cycle" "$tmp/$part.json" || fail "device killed: $(cat "$tmp/$part.json")"
  fi
  echo "the Rust driver, $part: exit $code"
done
echo "1 passed, 0 failed"
