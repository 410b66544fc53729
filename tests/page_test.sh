#!/usr/bin/env bash
# The built-in page (web/, docs/live.md) in Debian's headless Chromium, as a user meets it, in
# network and mount namespaces of the test's own (loopback, a private /dev/shm):
#   usage: page_test.sh BIN_DIR SOURCE_DIR DOMAIN BUILD_DIR
# `subtask view` serves the page; Chromium opens it, and once it has subscribed a recorded
# lockstep run starts (the view counted as one of its recorders, so the run waits for it). The
# page renders the arm posed by the run's link frames: a screenshot has the arm's colour where
# the page says the arm is. Then the page opens the run's recording: it reads every message the
# recording has, its plots' extremes are the run's summary's, and seek, play and pause move its
# time as asked. The screenshots stay in the test's output folder for a person to look at.
set -uo pipefail
bin=$1
src=$2
domain=$3
build=$4
. "$(dirname "$0")/common.sh"
js=$build/foxglove
out=$build/page_test
namespaced || foxglove_packages "$build" "$src"  # first: the namespaces have no network
[ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (scripts/install-deps.sh installs Debian's chromium)"
in_own_namespaces "$0" "$@"
rm -rf "$out"
mkdir -p "$out"
children=()
trap 'for p in "${children[@]}"; do kill -9 "$p" 2>/dev/null; done' EXIT
case_topics "$bin" page "$domain"
cfg=$src/configs/paper_sim3.json
duration=4
run=(--set duration=$duration --session page "${dds[@]}")

"$bin/subtask" view --config "$cfg" "${run[@]}" --listen 127.0.0.1:8765 --until-end --as-recorder 2>"$out/view.err" &
view=$!
children+=($view)
wait_until 60 "$view" grep -q "ws://127.0.0.1:8765" "$out/view.err" || fail "the view did not start: $(cat "$out/view.err")"
node "$js/page_check.mjs" http://127.0.0.1:8765/ "$out" "$out/run/run.mcap" >"$out/browser.log" 2>&1 &
browser=$!
children+=($browser)
wait_until 180 "$browser" test -e "$out/ready" || fail "the page did not subscribe: $(cat "$out/browser.log" "$out/page.json" 2>/dev/null)"

timeout 300 "$bin/subtask" run "$cfg" "${run[@]}" --set dds.recorders=2 --out "$out/run" >/dev/null 2>"$out/run.err" \
  || fail "run: $(cat "$out/run.err")"
touch "$out/run/run.mcap.done"
wait_until 600 "$browser" exited "$browser" || fail "the browser did not finish"
wait "$browser" || fail "the page: $(cat "$out/browser.log" "$out/page.json")"
wait_until 60 "$view" exited "$view" || fail "the view did not end with the run: $(cat "$out/view.err")"
"$bin/subtask" info "$out/run/run.mcap" >"$out/info.json" || fail "info"
"$bin/subtask" export "$out/run/run.mcap" --csv "$out/csv" >/dev/null || fail "export"

/usr/bin/python3 - "$out" "$topic_prefix" "$duration" <<'PY' || fail "the page (screenshots and page.json in $out)"
import csv, glob, json, math, sys
import matplotlib.image
out, prefix, duration = sys.argv[1:]
page = json.load(open(f"{out}/page.json"))
summary = json.load(open(f"{out}/run/summary.json"))
info = json.load(open(f"{out}/info.json"))
errors = [c for c in page["console"] if c.startswith(("error", "pageerror"))]
assert not errors, errors

def arm_pixels(png, box):
    """The share of the arm's box, and of the rest of the 3-D view, in the arm's lit grey."""
    image = matplotlib.image.imread(png)[:, :, :3]  # floats in [0, 1], rows from the top
    grey = (image.min(axis=2) > 0.45) & (image.max(axis=2) - image.min(axis=2) < 0.12)
    view = grey[40:, : int(image.shape[1] * 0.6)]  # the 3-D view: below the bar, left of the plots
    top, bottom, left, right = (int(box[k]) for k in ("top", "bottom", "left", "right"))
    inside = grey[top:bottom, left:right]
    return inside.mean(), (view.sum() - inside.sum()) / (view.size - inside.size)

for name in ("live", "replay"):
    inside, outside = arm_pixels(f"{out}/{name}.png", page[name]["boxAtScreenshot"])
    assert inside > 0.06 and outside < 0.01, f"{name}.png: {inside:.1%} of the arm's box, {outside:.1%} elsewhere in the arm's grey"
    print(f"{name}.png: {inside:.1%} of the arm's box in the arm's grey, {outside:.2%} of the rest")
live = page["live"]
assert live["framesRendered"] >= 2 and live["counts"]["frame_transforms"] >= 200, live  # the empty scene, then the arm

counts = {t["topic"].removeprefix(f"{prefix}page/"): t["count"] for t in info["topics"]}
replay = page["replay"]
for topic, n in replay["counts"].items():
    assert n == counts[topic], f"replay read {n} {topic}, the recording has {counts[topic]}"
assert replay["end"] == float(duration), replay["end"]
peaks = replay["peaks"]
close = lambda a, b: abs(a - b) <= 1e-9 * max(1.0, abs(b))
# The summary has the error's largest components; the page plots its norm.
status = csv.DictReader(open(glob.glob(f"{out}/csv/*_controller_status.csv")[0]))
error = max(1000 * math.sqrt(sum(float(r[f"e_{i}"]) ** 2 for i in range(3))) for r in status)
assert close(peaks["error"], error), (peaks, error)
assert close(peaks["manipulability"], summary["min_manipulability"]), (peaks, summary["min_manipulability"])
assert close(peaks["speed"], 100 * summary["max_joint_speed_ratio"]), (peaks, summary["max_joint_speed_ratio"])
assert close(peaks["eNdot"], summary["max_eN_norm"]), (peaks, summary["max_eN_norm"])
assert page["seek"]["cursor"] == page["seek"]["asked"], page["seek"]
assert page["pause"]["paused"] > page["seek"]["asked"] and page["pause"]["later"] == page["pause"]["paused"], page["pause"]
print(f"live: {live['framesRendered']} frames rendered, {live['counts']['frame_transforms']} link frames;",
      f"replay: {sum(replay['counts'].values())} messages, as the recording")
PY
echo "screenshots: $out/live.png $out/replay.png"
pass
