#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the paper's three simulations (each as
# three DDS processes in lockstep, every topic recorded to MCAP), and draws the paper's figures
# with a report comparing the runs. Results go to the folder given as $1 (default: out/paper).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
echo "== installing the Debian packages (if missing)"
bash scripts/install-deps.sh
echo "== building"
bash scripts/build.sh >/dev/null
mkdir -p "$out"
for n in 1 2 3; do
  echo "== paper simulation $n ($(/usr/bin/python3 -c "import json; print(json.load(open('configs/paper_sim$n.json'))['controller']['subtask'])")): plant_node, controller_node, trajectory_node over DDS, lockstep, recorded"
  build/bin/subtask run "configs/paper_sim$n.json" --out "$out/sim$n" >/dev/null
done
echo "== drawing the figures"
build/bin/subtask plot "$out/sim1" "$out/sim2" "$out/sim3" --out "$out/figures" >/dev/null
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
echo "recordings: $out/sim{1,2,3}/run.mcap (subtask info / export / plot read them)"
echo "figures and report: $out/figures/report.md"
