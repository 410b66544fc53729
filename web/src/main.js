// The live view's page (docs/live.md): the run served by this page's server, or a recording
// opened for replay, as the arm in 3-D with its desired and actual paths and four plots.
// window.subtaskView reports what the page has drawn (tests/page_test.sh reads it).
import { parseUrdf } from "./urdf.js";
import { RunData, indexAt } from "./run_data.js";
import { ArmScene } from "./scene.js";
import { Plot } from "./plots.js";
import { connectLive } from "./live_source.js";
import { readRecording } from "./recording_source.js";

const kTopics = new Set(["joint_state", "controller_status", "task_setpoint", "frame_transforms", "robot_description"]);
const kMaxEarly = 10000; // messages kept while the URDF has not come yet

const $ = (id) => document.getElementById(id);
const arm = new ArmScene($("arm"));
const plots = {
  error: new Plot($("plot-error"), "tracking error |p_d - p| [mm]"),
  speed: new Plot($("plot-speed"), "|qd_i| / velocity limit [%]", 100),
  manipulability: new Plot($("plot-manipulability"), "manipulability sqrt(det(J J^T))"),
  eNdot: new Plot($("plot-endot"), "|eN_dot| [rad/s]"),
};

const view = {
  mode: "live", // or "replay"
  run: null, // RunData, once the URDF is known
  runs: 0, // how many were started (a new one is drawn afresh)
  early: [],
  cursor: Infinity, // [s] live: the newest sample
  playing: false,
  loaded: false, // replay: the whole recording is read
  error: null,
};
window.subtaskView = {
  get framesRendered() {
    return arm.framesRendered;
  },
  get mode() {
    return view.mode;
  },
  get loaded() {
    return view.loaded;
  },
  get counts() {
    return view.run ? { ...view.run.counts } : {};
  },
  get cursor() {
    return view.cursor;
  },
  get end() {
    return view.run ? view.run.end : 0;
  },
  get armBox() {
    return arm.armBox();
  },
  get error() {
    return view.error;
  },
  get subscribed() {
    return live.subscribed();
  },
  get peaks() {
    return view.run ? view.run.peaks() : null;
  },
};

const setState = (text) => ($("state").textContent = text);

function start(urdfText) {
  const robot = parseUrdf(urdfText);
  const limits = robot.joints.filter((j) => j.type === "revolute" || j.type === "prismatic" || j.type === "continuous").map((j) => j.velocity);
  view.run = new RunData(limits);
  view.runs++;
  arm.setRobot(robot);
}

function onMessage(topic, message) {
  if (topic === "robot_description") {
    try {
      start(message.data);
    } catch (e) {
      view.error = e.message;
      setState(`live: ${e.message}`);
      return;
    }
    for (const [t, m] of view.early) view.run.add(t, m);
    view.early = [];
  } else if (view.run) {
    view.run.add(topic, message);
  } else if (view.early.length < kMaxEarly) {
    view.early.push([topic, message]);
  }
}

function showSessions(sessions, shown) {
  const select = $("session");
  select.replaceChildren(...sessions.map((s) => new Option(s.replace(/\/$/, "") || "(no session)", s, false, s === shown)));
  select.hidden = sessions.length < 2;
}

const live = connectLive(`ws://${location.host}/`, kTopics, {
  message: (topic, m) => view.mode === "live" && onMessage(topic, m),
  state: setState,
  sessions: showSessions,
});
$("session").addEventListener("change", (e) => {
  view.run = null; // the next session's URDF starts it afresh
  view.early = [];
  live.choose(e.target.value);
});

async function openRecording(file) {
  live.close();
  view.mode = "replay";
  view.run = null;
  view.playing = false;
  view.loaded = false;
  setState(`reading ${file.name}...`);
  try {
    const bytes = new Uint8Array(await file.arrayBuffer());
    await readRecording(bytes, kTopics, start, (topic, m) => view.run.add(topic, m));
    view.cursor = 0;
    arm.setPath("desired", view.run.desired, 0);
    arm.setPath("actual", view.run.actual, 0);
    setState(`replay: ${file.name}, ${view.run.end.toFixed(3)} s`);
    $("seek").max = String(view.run.end);
    $("seek").disabled = $("play").disabled = false;
    view.loaded = true;
  } catch (e) {
    view.error = `${file.name}: ${e.message}`;
    setState(view.error);
  }
}

$("open").addEventListener("change", (e) => e.target.files[0] && openRecording(e.target.files[0]));
$("play").addEventListener("click", () => {
  if (view.cursor >= view.run.end) view.cursor = 0;
  view.playing = !view.playing;
});
$("seek").addEventListener("input", (e) => {
  view.cursor = Number(e.target.value);
  view.playing = false;
});
document.body.addEventListener("dragover", (e) => e.preventDefault());
document.body.addEventListener("drop", (e) => {
  e.preventDefault();
  if (e.dataTransfer.files[0]) openRecording(e.dataTransfer.files[0]);
});

let lastWall = performance.now();
let lastPlots = 0;
let plotsStale = false;
let shown = ""; // what the scene and plots were last given: only a change is drawn
function frame(now) {
  const run = view.run;
  if (view.playing && run) {
    view.cursor = Math.min(run.end, view.cursor + (now - lastWall) / 1000);
    if (view.cursor >= run.end) view.playing = false;
  }
  lastWall = now;
  if (run) {
    const i = Math.max(0, indexAt(run.frames.t, view.cursor));
    const t = Math.min(view.cursor, run.end);
    const showing = `${view.runs} ${run.added} ${i} ${t}`;
    if (showing !== shown) {
      if (i < run.frames.t.length) arm.pose(run.frames.transforms[i]);
      arm.setPath("desired", run.desired, run.desired.indexAt(view.cursor) + 1);
      arm.setPath("actual", run.actual, run.actual.indexAt(view.cursor) + 1);
      $("time").textContent = `t = ${t.toFixed(3)} s`;
      if (view.mode === "replay") $("seek").value = String(t);
      plotsStale = true;
      shown = showing;
    }
    // Live plots at most 10 times a second; the last change is drawn too.
    if (plotsStale && (now - lastPlots > 100 || view.mode === "replay")) {
      for (const [name, plot] of Object.entries(plots)) plot.draw(run[name], run[name].indexAt(view.cursor), run.end);
      lastPlots = now;
      plotsStale = false;
    }
    $("play").textContent = view.playing ? "Pause" : "Play";
  }
  arm.render();
  requestAnimationFrame(frame);
}

requestAnimationFrame(frame);
