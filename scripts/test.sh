#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors under CI), runs ctest,
# then the sanitizers and the fuzzers (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
bash scripts/build.sh -DSUBTASK_WERROR="$werror"
# The sanitizers' build (all compute) beside the Release suite (which spends much of its time
# waiting on processes and discovery): the suite must pass on a busy machine anyway.
log=$(mktemp)
bash scripts/fuzz.sh --build-only >"$log" 2>&1 &
sanitize_build=$!
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600 || { kill "$sanitize_build" 2>/dev/null; exit 1; }
wait "$sanitize_build" || { tail -50 "$log"; echo "test.sh: the sanitizers' build failed"; exit 1; }
rm -f "$log"
# The whole suite again under AddressSanitizer and UBSan, then every fuzzer for 30 s.
bash scripts/fuzz.sh 30
