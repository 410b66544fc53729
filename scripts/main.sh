#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the paper's three simulations (each as
# three DDS processes in lockstep) and prints the comparison. Results go to the folder given
# as $1 (default: out/paper).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p "$out"
for n in 1 2 3; do
  echo "== paper simulation $n: plant_node, controller_node, trajectory_node over DDS (lockstep)"
  build/bin/subtask run "configs/paper_sim$n.json" --out "$out/sim$n" >/dev/null
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
rows = [json.load(open(f"{out}/sim{n}/summary.json")) for n in (1, 2, 3)]
print(f"\n{'simulation':<24}{'max |e| x/y/z [mm]':>26}{'mean |qd|':>11}{'mean w':>10}{'final |eN_dot|':>16}")
for n, s in enumerate(rows, 1):
    e = "/".join(f"{v:.3f}" for v in s["max_abs_error_mm"])
    print(f"{n} ({s['subtask']})".ljust(24) + f"{e:>26}{s['mean_qd_norm']:>11.4f}"
          f"{s['mean_manipulability']:>10.5f}{s['final_eN_norm']:>16.2e}")
PY
echo
echo "results: $out/sim{1,2,3}/summary.json and timeseries.csv"
