#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors under CI), runs ctest,
# then the sanitizers and the fuzzers (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# Where the time goes (the whole command has 30 minutes on CI's two cores).
phase() { echo "test.sh: $1 after $((SECONDS / 60)) min $((SECONDS % 60)) s"; }
bash scripts/install-deps.sh
phase "packages installed"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
bash scripts/build.sh -DSUBTASK_WERROR="$werror"
phase "built"
# The sanitizers' build (all compute) beside the Release suite (which spends much of its time
# waiting on processes and discovery): the suite must pass on a busy machine anyway.
log=$(mktemp)
bash scripts/fuzz.sh --build-only >"$log" 2>&1 &
sanitize_build=$!
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600 || { kill "$sanitize_build" 2>/dev/null; exit 1; }
phase "the suite passed"
wait "$sanitize_build" || { tail -50 "$log"; echo "test.sh: the sanitizers' build failed"; exit 1; }
rm -f "$log"
phase "the sanitizers' build done"
# The whole suite again under AddressSanitizer and UBSan, then every fuzzer for 20 s.
bash scripts/fuzz.sh 20
phase "the sanitized suite and the fuzzers passed"
