#!/usr/bin/env bash
# The sanitizers and the fuzzers: builds the project with clang, AddressSanitizer and UBSan into
# build-sanitize/, runs its C++ tests there, then each libFuzzer target of fuzz/ for SECONDS
# (default 20) from its seed corpus (fuzz/corpus/TARGET and the project's own files of that
# kind). A finding stops it, with the input saved as build-sanitize/crash-*.
# usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=build-sanitize
# -O1 with line tables: what the sanitizers' reports need, at half the build time of -O2 -g;
# without NDEBUG, so Eigen checks every size and index too.
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DSUBTASK_SANITIZE=ON -DSUBTASK_FUZZ=ON -DSUBTASK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
# Fast DDS 2.9 deletes its statistics readers through the base class of another size, and leaks
# at exit: inside libfastrtps, not here.
export ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Python and Rust load the libraries into programs built without the sanitizers. The dds_ cases
# time processes on the wall clock (1 kHz realtime, 20 ms watchdogs), which the sanitizers slow
# three times: the nodes run under them in the recording_ and cli cases instead.
ctest --test-dir "$build" -E '^(python_|rust_|c_install|dds_)' --output-on-failure -j"$(nproc)" --timeout 900
export ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp
declare -A seeds=([urdf]="robots" [config]="configs" [mcap]="" [cdr]="")
for target in urdf config mcap cdr; do
  work=$(mktemp -d)
  # The first directory collects what the run finds; the seeds are only read.
  (cd "$build" && "bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    "$work" "$OLDPWD/fuzz/corpus/$target" ${seeds[$target]:+"$OLDPWD/${seeds[$target]}"} 2>&1 | tail -12) \
    || { rm -rf "$work"; echo "fuzz_$target: a finding (see above)"; exit 1; }
  rm -rf "$work"
done
echo "fuzz: every target ran $seconds s without a finding"
