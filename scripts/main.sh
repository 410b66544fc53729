#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the paper's three simulations (each as
# three DDS processes in lockstep, every topic recorded to MCAP), and draws the paper's figures
# with a report comparing the runs, then compares the paper's null-space law with the exact one
# (docs/null_space_law.md). Results go to the folder given as $1 (default: out/paper).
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
# Beyond the paper (docs/null_space_law.md): simulation 2 with the arm's full dynamics
# compensated, 6 s at 0.2 ms, with the paper's law and the exact one (in process).
echo "== the null-space laws: simulation 2, 6 s at 0.2 ms with N = G + C qd, the paper's law and the exact one"
for law in paper exact; do
  build/bin/subtask sim configs/paper_sim2.json --set plant.dt=0.0002 --set duration=6 --set controller.coriolis_compensation=true \
    --set controller.null_space_law=$law --out "$out/law_$law" --quiet >/dev/null
done
build/bin/subtask plot "$out/law_paper" "$out/law_exact" --out "$out/null_space_law" >/dev/null
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
rows = [json.load(open(f"{out}/sim{n}/summary.json")) for n in (1, 2, 3)]
print(f"\n{'simulation':<24}{'max |e| x/y/z [mm]':>26}{'mean |qd|':>11}{'mean w':>10}{'final |eN_dot|':>16}")
for n, s in enumerate(rows, 1):
    e = "/".join(f"{v:.3f}" for v in s["max_abs_error_mm"])
    print(f"{n} ({s['subtask']})".ljust(24) + f"{e:>26}{s['mean_qd_norm']:>11.4f}"
          f"{s['mean_manipulability']:>10.5f}{s['final_eN_norm']:>16.2e}")
for law in ("paper", "exact"):
    s = json.load(open(f"{out}/law_{law}/summary.json"))
    print(f"null-space law {law}: max |eN_dot| {s['max_eN_norm']:.3g} rad/s (simulation 2, 6 s at 0.2 ms, N = G + C qd)")
PY
echo
echo "recordings: $out/sim{1,2,3}/run.mcap (subtask info / export / plot read them)"
echo "figures and report: $out/figures/report.md; the null-space laws: $out/null_space_law/report.md"
