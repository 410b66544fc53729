#!/usr/bin/env bash
# The Rust controller node (rust/subtask/examples/controller_node.rs) in place of the C++ one in
# lockstep runs, the pose task's too: every step, and the in-process run's state_sha256 (the
# same C++ update runs underneath); alone, it exits 4 (no peers).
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
  timeout 300 $runner "$node" "$cfg" --session "rust$n" --set duration=4 --set dds.recorders=1 "${dds[@]}" 2>"$tmp/node.err" \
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
timeout 60 $runner "$node" "$src/configs/paper_sim1.json" --session rustalone --set dds.peer_timeout=1 "${dds[@]}" \
  2>"$tmp/alone.err"
code=$?
[ "$code" = 4 ] || fail "the Rust node without peers exited $code, not 4: $(cat "$tmp/alone.err")"
grep -q "timed out waiting for the peers of its joint_state" "$tmp/alone.err" || fail "alone: $(cat "$tmp/alone.err")"
echo "without peers: exit 4"
echo "1 passed, 0 failed"
