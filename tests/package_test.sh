#!/usr/bin/env bash
# The installed package: `cmake --install` into a fresh prefix; from another folder the installed
# `subtask sim` and `subtask run` of an installed config give the build's state_sha256 (and
# `subtask plot` draws the run), nothing installed names the source tree, and examples/cmake
# builds against find_package(subtask), gives the same digest, and builds the example driver on
# the installed plant node kit.
# usage: package_test.sh BUILD_DIR SOURCE_DIR DOMAIN
set -uo pipefail
build=$1
src=$2
domain=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/common.sh"
case_topics "$build/bin" package "$domain"
digest() { /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['state_sha256'])"; }

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || fail "install: $(tail -5 "$tmp/install.log")"
for f in bin/subtask bin/plant_node bin/controller_node bin/trajectory_node share/subtask/robots/lwa4d.urdf \
    share/subtask/configs/paper_sim1.json share/subtask/configs/dds_profiles.xml share/subtask/python/subtask_plot.py \
    lib/cmake/subtask/subtaskConfig.cmake include/subtask/subtask_controller.hpp include/subtask/msg/subtask.h; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
named=$(grep -rIl -- "$src" "$prefix" || true)
[ -z "$named" ] || fail "installed files name the source tree: $named"

cfg=$prefix/share/subtask/configs/paper_sim1.json
want=$("$build/bin/subtask" sim "$src/configs/paper_sim1.json" --set duration=0.5 --quiet | digest)
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere" || fail "cd"
got=$("$prefix/bin/subtask" sim "$cfg" --set duration=0.5 --quiet | digest) || fail "installed sim"
[ "$got" = "$want" ] || fail "installed sim: $got, build: $want"
got=$(timeout 120 "$prefix/bin/subtask" run "$cfg" --set duration=0.5 "${dds[@]}" --out run 2>"$tmp/run.err" | digest) || fail "installed run: $(cat "$tmp/run.err")"
[ "$got" = "$want" ] || fail "installed run: $got, build: $want"
"$prefix/bin/subtask" plot run --out figures >/dev/null 2>"$tmp/plot.err" && [ -s figures/report.md ] \
  || fail "installed plot: $(cat "$tmp/plot.err")"

cmake -S "$src/examples/cmake" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$tmp/example.log" 2>&1 && cmake --build "$tmp/example" >>"$tmp/example.log" 2>&1 \
  || fail "examples/cmake: $(tail -20 "$tmp/example.log")"
out=$("$tmp/example/paper_run" "$cfg" duration=0.5) || fail "paper_run: $out"
[ "${out##* }" = "$want" ] || fail "paper_run: $out, build: $want"
help=$("$tmp/example/udp_arm_node" --help 2>&1) && [[ $help == *--config* ]] \
  || fail "udp_arm_node on the installed kit: $help"
echo "installed: sim, run and examples/cmake give $want"
