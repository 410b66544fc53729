#!/usr/bin/env bash
# Draws the figures of docs/results.md into docs/figures/ (or OUT): the runs in process, since
# each is bit for bit its DDS run (`state_sha256`), then `subtask plot` and `subtask sweep`. The
# test `docs_figures` draws them again and fails if a committed figure differs, so a change that
# moves a result moves its figure in the same commit.
#   usage: scripts/docs-figures.sh [--bin DIR] [OUT]     (DIR: default build/bin)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin
[ "${1:-}" = --bin ] && { bin=$2; shift 2; }
out=$(realpath -m "${1:-docs/figures}")
bin=$(realpath "$bin")
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

sim() { "$bin/subtask" sim "configs/$1.json" --out "$runs/$2" --quiet "${@:3}" >/dev/null; }
plot() { "$bin/subtask" plot "${@:2}" --out "$runs/$1" >/dev/null; }
for n in 1 2 3; do
  sim "paper_sim$n" "sim$n" && sim "panda_sim$n" "panda$n" && sim "pose_sim$n" "pose$n"
done
for law in paper exact; do
  sim paper_sim2 "law_$law" --set plant.dt=0.0002 --set duration=6 \
    --set controller.coriolis_compensation=true --set controller.null_space_law=$law
done
# The four plots at once (each is mostly matplotlib's own start and rendering).
cd "$runs"
pids=()
plot paper sim1 sim2 sim3 & pids+=($!)
plot panda panda1 panda2 panda3 & pids+=($!)
plot pose pose1 pose2 pose3 & pids+=($!)
plot null_space_law law_paper law_exact & pids+=($!)
for p in "${pids[@]}"; do wait "$p"; done
cd - >/dev/null
"$bin/subtask" sweep configs/paper_sim3.json --set controller.k=0,50,200,500,1000,2000,5000 \
  --out "$runs/sweep" >/dev/null 2>&1
# docs/model-error.md: each paper run against a payload and a link mass scale, on two engines
# at 1 kHz and 100 Hz.
for n in 1 2 3; do
  for error in payload.mass=0,0.001,0.003,0.01,0.03,0.1,0.3,1,3 mass_scale=0.7,0.8,0.9,0.95,0.98,1,1.02,1.05,1.1,1.2,1.3; do
    "$bin/subtask" sweep "configs/paper_sim$n.json" --set "plant.robot.$error" --set plant.engine=simbody,mujoco \
      --set plant.dt=0.001,0.01 --out "$runs/model_error_${error%%[.=]*}$n" --quiet >/dev/null 2>&1
  done
done

rm -rf "$out" && mkdir -p "$out"
keep() { mkdir -p "$out/$1" && for f in "${@:2}"; do cp "$runs/$1/$f.png" "$out/$1/"; done; }
keep paper fig2_trajectory fig3_errors fig6_qd_norm fig7_manipulability fig8_eN_min_motion fig10_arm
keep panda fig7_manipulability
keep pose fig_orientation_error
keep null_space_law fig_null_space_law
keep sweep sweep_mean_manipulability sweep_max_joint_speed_ratio
for n in 1 2 3; do keep "model_error_payload$n" sweep_max_error_mm && keep "model_error_mass_scale$n" sweep_max_error_mm; done
