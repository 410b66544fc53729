// The robot description as the page draws it: each link's visual shapes (box, cylinder, sphere;
// meshes are not drawn) in the link's frame, and each joint's velocity limit [rad/s]. URDF's
// conventions: lengths in m, an origin's rpy as R = Rz(y) Ry(p) Rx(r), a cylinder along its z.

const numbers = (text, count, fallback) => {
  const values = (text ?? "").trim().split(/\s+/).filter((s) => s !== "").map(Number);
  return values.length === count && values.every(Number.isFinite) ? values : fallback;
};

const origin = (element) => {
  const o = element?.querySelector(":scope > origin");
  return { xyz: numbers(o?.getAttribute("xyz"), 3, [0, 0, 0]), rpy: numbers(o?.getAttribute("rpy"), 3, [0, 0, 0]) };
};

function geometry(visual) {
  const g = visual.querySelector(":scope > geometry > *");
  if (!g) return null;
  const attr = (name) => Number(g.getAttribute(name));
  switch (g.tagName) {
    case "box":
      return { type: "box", size: numbers(g.getAttribute("size"), 3, null) };
    case "cylinder":
      return { type: "cylinder", radius: attr("radius"), length: attr("length") };
    case "sphere":
      return { type: "sphere", radius: attr("radius") };
    default:
      return null; // a mesh: its file is not served
  }
}

// Throws an Error naming what is wrong if `text` is not a URDF.
export function parseUrdf(text) {
  const doc = new DOMParser().parseFromString(text, "application/xml");
  const robot = doc.documentElement;
  if (doc.querySelector("parsererror") || robot.tagName !== "robot") throw new Error("robot_description is not a URDF");
  const colors = new Map();
  for (const m of robot.querySelectorAll(":scope > material")) {
    colors.set(m.getAttribute("name"), numbers(m.querySelector("color")?.getAttribute("rgba"), 4, null));
  }
  const colorOf = (visual) => {
    const m = visual.querySelector(":scope > material");
    if (!m) return null;
    return numbers(m.querySelector("color")?.getAttribute("rgba"), 4, null) ?? colors.get(m.getAttribute("name")) ?? null;
  };
  const links = new Map();
  for (const link of robot.querySelectorAll(":scope > link")) {
    const visuals = [];
    for (const v of link.querySelectorAll(":scope > visual")) {
      const shape = geometry(v);
      if (shape) visuals.push({ ...origin(v), shape, rgba: colorOf(v) });
    }
    links.set(link.getAttribute("name"), visuals);
  }
  const joints = [];
  for (const j of robot.querySelectorAll(":scope > joint")) {
    const limit = j.querySelector(":scope > limit");
    joints.push({
      name: j.getAttribute("name"),
      type: j.getAttribute("type"),
      parent: j.querySelector(":scope > parent")?.getAttribute("link"),
      child: j.querySelector(":scope > child")?.getAttribute("link"),
      velocity: limit ? Number(limit.getAttribute("velocity")) : NaN,
    });
  }
  return { name: robot.getAttribute("name"), links, joints };
}
