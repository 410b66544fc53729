// What the page knows of one run, live or from a recording: each series in time order, so a
// cursor (the newest sample live, the replay's position otherwise) picks what is drawn.
// Times are the run's simulated time t [s]; positions in the arm's base frame B [m].

// The index of the last of `times` (ascending) at or before `t` (-1: none).
export function indexAt(times, t) {
  let lo = 0;
  let hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid + 1;
    else hi = mid;
  }
  return lo - 1;
}

export class Series {
  constructor(lines) {
    this.t = [];
    this.y = Array.from({ length: lines }, () => []);
  }
  push(t, values) {
    this.t.push(t);
    values.forEach((v, i) => this.y[i]?.push(v));
  }
  indexAt(t) {
    return indexAt(this.t, t);
  }
}

const norm = (v, from = 0, to = v.length) => {
  let s = 0;
  for (let i = from; i < to; i++) s += v[i] * v[i];
  return Math.sqrt(s);
};

export class RunData {
  // `velocityLimits` [rad/s], one per joint of the chain, from the URDF.
  constructor(velocityLimits) {
    this.limits = velocityLimits;
    this.error = new Series(1); // |p_d - p| [mm]
    this.speed = new Series(velocityLimits.length); // |qd_i| / its limit [%]
    this.manipulability = new Series(1); // sqrt(det(J J^T))
    this.eNdot = new Series(1); // |eN_dot| [rad/s]
    this.desired = new Series(3); // p_d [m]
    this.actual = new Series(3); // p = p_d - e [m]
    this.frames = { t: [], transforms: [] }; // the link frames at each joint state
    this.pending = { setpoint: new Map(), status: new Map() }; // by step k, until both are in
    this.end = 0; // the last time seen [s]
    this.counts = {};
    this.added = 0; // messages taken in all
  }

  // One decoded message of `topic` (its name without the session's prefix).
  add(topic, m) {
    this.counts[topic] = (this.counts[topic] ?? 0) + 1;
    this.added++;
    switch (topic) {
      case "joint_state":
        this.speed.push(m.t, Array.from(m.qd, (v, i) => (100 * Math.abs(v)) / this.limits[i]));
        break;
      case "controller_status":
        this.error.push(m.t, [1000 * norm(m.e, 0, 3)]);
        this.manipulability.push(m.t, [m.manipulability]);
        this.eNdot.push(m.t, [norm(m.eN_dot)]);
        this.match("status", m);
        break;
      case "task_setpoint":
        this.match("setpoint", m);
        break;
      case "frame_transforms": {
        const stamp = m.transforms[0]?.timestamp;
        if (!stamp) return;
        this.frames.t.push(stamp.sec + stamp.nsec * 1e-9);
        this.frames.transforms.push(m.transforms);
        break;
      }
      default:
        return;
    }
    if (m.t > this.end) this.end = m.t;
  }

  // Over every sample so far: the largest tracking error [mm], joint speed [% of its limit] and
  // |eN_dot| [rad/s], and the smallest manipulability (a run's summary.json has the same).
  peaks() {
    const max = (series) => Math.max(...series.y.map((line) => line.reduce((m, v) => Math.max(m, v), -Infinity)));
    const min = (series) => series.y[0].reduce((m, v) => Math.min(m, v), Infinity);
    return { error: max(this.error), speed: max(this.speed), eNdot: max(this.eNdot), manipulability: min(this.manipulability) };
  }

  // The actual path needs step k's setpoint and status, which may come in either order.
  match(kind, m) {
    const other = kind === "status" ? "setpoint" : "status";
    const k = Number(m.k);
    const peer = this.pending[other].get(k);
    if (!peer) {
      const waiting = this.pending[kind];
      waiting.set(k, m);
      // A sample lost on the way (best-effort readers) leaves its peer waiting: keep a bounded few.
      if (waiting.size > 1000) waiting.delete(waiting.keys().next().value);
      return;
    }
    this.pending[other].delete(k);
    const [setpoint, status] = kind === "status" ? [peer, m] : [m, peer];
    const x = Array.from(setpoint.x.slice(0, 3));
    this.desired.push(m.t, x);
    this.actual.push(m.t, x.map((v, i) => v - status.e[i]));
  }
}
