// The arm in 3-D: each link's URDF visuals posed by the link frames (parent -> child
// transforms from the base frame B, which is the scene's origin, z up), and the desired
// (green) and actual (orange) end-effector paths. Lengths in m.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const kMaxPathPoints = 1 << 17;
const kArmColor = 0xb8bcc4;

function shapeGeometry(shape) {
  switch (shape.type) {
    case "box":
      return shape.size && new THREE.BoxGeometry(...shape.size);
    case "cylinder": // URDF's along z, three.js's along y
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 32).rotateX(Math.PI / 2);
    case "sphere":
      return new THREE.SphereGeometry(shape.radius, 32, 16);
    default:
      return null;
  }
}

function pathLine(color) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * kMaxPathPoints), 3));
  geometry.setDrawRange(0, 0);
  const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color }));
  line.frustumCulled = false;
  return line;
}

export class ArmScene {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1c2029);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(1.9, -1.6, 1.3);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0.1, 0, 0.5);
    this.controls.update();
    this.dirty = true; // a frame is rendered only when it would differ from the last
    this.controls.addEventListener("change", () => (this.dirty = true));
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(2, -1, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(2, 20, 0x3b4252, 0x2b303b);
    grid.rotation.x = Math.PI / 2; // the base frame's xy plane
    this.scene.add(grid);
    this.links = new Map(); // link name -> Group posed in B
    this.paths = { desired: pathLine(0x3ddc84), actual: pathLine(0xff9f1c) };
    this.scene.add(this.paths.desired, this.paths.actual);
    this.framesRendered = 0;
    this.framed = false; // the camera aimed at the arm once it is first posed
  }

  setRobot(robot) {
    for (const group of this.links.values()) this.scene.remove(group);
    this.links.clear();
    for (const [name, visuals] of robot.links) {
      const group = new THREE.Group();
      group.matrixAutoUpdate = false;
      for (const v of visuals) {
        const geometry = shapeGeometry(v.shape);
        if (!geometry) continue;
        const color = v.rgba ? new THREE.Color(v.rgba[0], v.rgba[1], v.rgba[2]) : new THREE.Color(kArmColor);
        const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, metalness: 0.2, roughness: 0.5 }));
        mesh.position.set(...v.xyz);
        mesh.rotation.set(v.rpy[0], v.rpy[1], v.rpy[2], "ZYX");
        group.add(mesh);
      }
      this.links.set(name, group);
      this.scene.add(group);
    }
    this.dirty = true;
  }

  // `transforms`: foxglove.FrameTransform[] in chain order (each parent posed before its child).
  pose(transforms) {
    const world = new Map();
    for (const t of transforms) {
      const parent = world.get(t.parent_frame_id) ?? new THREE.Matrix4();
      const local = new THREE.Matrix4().compose(
        new THREE.Vector3(t.translation.x, t.translation.y, t.translation.z),
        new THREE.Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
        new THREE.Vector3(1, 1, 1),
      );
      if (!world.has(t.parent_frame_id)) world.set(t.parent_frame_id, parent);
      world.set(t.child_frame_id, parent.clone().multiply(local));
    }
    for (const [name, matrix] of world) {
      const group = this.links.get(name);
      if (!group) continue;
      group.matrix.copy(matrix);
      group.matrixWorldNeedsUpdate = true;
    }
    if (!this.framed) this.frameArm();
    this.dirty = true;
  }

  // Aims the camera at the arm's middle from far enough to see all of it.
  frameArm() {
    const box = this.linkBox();
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).add(new THREE.Vector3(1, -0.85, 0.45).normalize().multiplyScalar(1.6 * size));
    this.controls.update();
    this.framed = true;
  }

  linkBox() {
    const box = new THREE.Box3();
    for (const group of this.links.values()) {
      group.updateMatrixWorld(true);
      if (group.children.length) box.expandByObject(group);
    }
    return box;
  }

  // The paths' first `count` points of `series` (a Series of 3 lines).
  setPath(which, series, count) {
    const line = this.paths[which];
    const positions = line.geometry.attributes.position;
    const n = Math.min(count, kMaxPathPoints);
    const drawn = line.geometry.drawRange.count;
    const from = n >= drawn ? drawn : 0;
    for (let i = from; i < n; i++) positions.setXYZ(i, series.y[0][i], series.y[1][i], series.y[2][i]);
    if (n > from) positions.needsUpdate = true;
    if (n !== drawn) this.dirty = true;
    line.geometry.setDrawRange(0, n);
  }

  resize() {
    const canvas = this.renderer.domElement;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * devicePixelRatio) || canvas.height !== Math.floor(h * devicePixelRatio)) {
      this.renderer.setPixelRatio(devicePixelRatio);
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / Math.max(h, 1);
      this.camera.updateProjectionMatrix();
      this.dirty = true;
    }
  }

  // Renders if anything changed since the last frame (an idle page costs no GPU time).
  render() {
    this.resize();
    if (!this.dirty) return;
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
    this.framesRendered++;
  }

  // Where the arm is on the canvas [CSS px, from its top left]: the box around the drawn links'
  // shapes, or null before they are posed.
  armBox() {
    const box = this.linkBox();
    if (box.isEmpty()) return null;
    const canvas = this.renderer.domElement;
    const out = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
    for (let i = 0; i < 8; i++) {
      const corner = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
      corner.project(this.camera);
      const x = ((corner.x + 1) / 2) * canvas.clientWidth;
      const y = ((1 - corner.y) / 2) * canvas.clientHeight;
      out.left = Math.min(out.left, x);
      out.right = Math.max(out.right, x);
      out.top = Math.min(out.top, y);
      out.bottom = Math.max(out.bottom, y);
    }
    return out;
  }
}
