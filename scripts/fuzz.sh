#!/usr/bin/env bash
# The sanitizers and the fuzzers: builds the project with clang, AddressSanitizer and UBSan into
# build-sanitize/, runs the whole test suite there, then each libFuzzer target of fuzz/ for
# SECONDS (default 60; one per core at a time) from its seed corpus (fuzz/corpus/TARGET and the
# project's own files of that kind) with its dictionary (fuzz/dict/TARGET.dict), on inputs of up
# to 1 MiB (the config and URDF readers' cap). A finding fails it, with the input saved as
# build-sanitize/crash-*. With --build-only it only builds (scripts/test.sh runs that beside
# the Release suite). docs/development.md says how to run one target for longer.
# usage: scripts/fuzz.sh [--build-only] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=false
[ "${1:-}" = "--build-only" ] && { build_only=true; shift; }
seconds=${1:-60}
build=build-sanitize
# -O1 with line tables: what the sanitizers' reports need, at half the build time of -O2 -g;
# without NDEBUG, so Eigen checks every size and index too.
generator=()  # as scripts/build.sh
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
CC=clang CXX=clang++ cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DSUBTASK_SANITIZE=ON -DSUBTASK_FUZZ=ON -DSUBTASK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
$build_only && exit 0
# Fast DDS 2.9 deletes its statistics readers through the base class of another size, and leaks
# at exit: inside libfastrtps, not here.
export ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left out here, as the Release suite runs them: long numerics the shorter cases already run
# under the sanitizers (the null-space law, the paper's claims and the engines' agreement over
# whole runs, of which the digest's cases keep one per simulation; the docs' tables), what
# exercises no memory of ours (the report's figures, packaging, the Rust crates' own build) and
# the benches, whose figures mean nothing under the sanitizers; the page in Chromium is
# JavaScript (its server is page_serving_test and live_foxglove_client here).
skip='^(NullSpaceResidual\.|Paper/ExactNullSpaceLaw\.|PaperClaims\.|SecondArm\.|Paper/PaperSimulation\.(Tracks|Keeps)|BothArms/PlantEngines\.|PoseTask\.TheSelfMotion|Subtasks/PoseTask\.|recording_plot_report$|python_docs$|cmake_package$|c_install$|python_install$|rust_crates$|rust_controller_node$|realtime_bench_runs$|realtime_bench_runs_fifo$|sweep_bench_runs$|live_bench_runs$|live_page_chromium$)'
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -E "$skip"
export ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp
# libFuzzer's own runtime comes first in a target's libraries: the shared sanitizer runtime the
# build links everything with (CMakeLists.txt) is preloaded ahead of it.
runtime=$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)
declare -A seeds=([urdf]="robots" [config]="configs" [mcap]="" [cdr]="")
# fuzz_one TARGET: runs it, its report in $build/fuzz_TARGET.log, its exit code in .code
fuzz_one() {
  local target=$1 work code=0
  work=$(mktemp -d)
  # The first directory collects what the run finds; the seeds are only read.
  (cd "$build" && LD_PRELOAD=$runtime "bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -max_len=1048576 -dict="$OLDPWD/fuzz/dict/$target.dict" \
    "$work" "$OLDPWD/fuzz/corpus/$target" ${seeds[$target]:+"$OLDPWD/${seeds[$target]}"}) >"$build/fuzz_$target.log" 2>&1 \
    || code=$?
  rm -rf "$work"
  echo "$code" >"$build/fuzz_$target.code"
}
targets=(urdf config mcap cdr)
for target in "${targets[@]}"; do  # one target per core at a time
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n; done
  fuzz_one "$target" &
done
wait
found=()
for target in "${targets[@]}"; do
  echo "== fuzz_$target"
  log=$build/fuzz_$target.log
  if [ "$(cat "$build/fuzz_$target.code")" = 0 ]; then
    tail -6 "$log"
    continue
  fi
  found+=("fuzz_$target")
  # The whole report (a stack is longer than a tail), and the input: CI keeps no artifacts.
  sed -n '/ERROR: \|==[0-9]*== \|deadly signal\|in LLVMFuzzerTestOneInput/,$p' "$log" | head -150
  artifact=$(sed -n "s/.*Test unit written to \(.*\)/\1/p" "$log" | tail -1)
  [ -n "$artifact" ] && [ -f "$build/$artifact" ] && { echo "-- the input (base64):"; head -c 8192 "$build/$artifact" | base64; }
done
[ ${#found[@]} -eq 0 ] || { echo "a finding in ${found[*]} (see above)"; exit 1; }
echo "fuzz: every target ran $seconds s without a finding"
