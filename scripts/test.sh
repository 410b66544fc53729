#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors under CI), runs ctest,
# then the sanitizers and the fuzzers (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
bash scripts/build.sh -DSUBTASK_WERROR="$werror"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
# The whole suite again under AddressSanitizer and UBSan, then every fuzzer for 60 s.
bash scripts/fuzz.sh 60
