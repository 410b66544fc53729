#!/usr/bin/env bash
# The main job: installs what is missing, builds, and shows the verified LWA 4D model at the
# paper's initial pose.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
echo "== LWA 4D at the paper's initial pose q0 = [0 -25 0 -35 0 0 0] deg"
build/cli/subtask model robots/lwa4d.urdf --q 0,-25,0,-35,0,0,0 --deg
