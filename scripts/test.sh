#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors under CI), runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
bash scripts/build.sh -DSUBTASK_WERROR="$werror"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
