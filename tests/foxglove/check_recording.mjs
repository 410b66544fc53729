// Reads a subtask recording with the reference MCAP library (@mcap/core) and decodes every
// message with Foxglove's own OMG IDL deserializer, checks the link frames' schema against
// Foxglove's published one (@foxglove/schemas), then compares each value with the CSV
// files of `subtask export`, and the robot description it carries (attachment and metadata,
// through the summary's indexes) with the URDF file.
//   usage: node check_recording.mjs FILE.mcap CSV_DIR URDF
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import foxgloveSchemas from "@foxglove/schemas/dist/internal/schemas.js";
import { MessageReader } from "@foxglove/omgidl-serialization";
import fs from "node:fs";
import path from "node:path";

const [file, csvDir, urdfPath] = process.argv.slice(2);
const bytes = new Uint8Array(fs.readFileSync(file));
let passed = 0;
let failed = 0;
const check = (ok, what) => {
  if (ok) passed++;
  else {
    failed++;
    console.log(`FAIL: ${what}`);
  }
};

// 1. Every record, in file order, with every CRC validated; the messages kept in that order
// (the CSV export's), as the indexed reader orders them by log time, and events share one.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let records = 0;
const inFileOrder = [];
for (let r; (r = stream.nextRecord()); records++) if (r.type === "Message") inFileOrder.push(r);
check(stream.done(), `the stream reader read the whole file (${records} records)`);

// 2. Through the summary: statistics, chunk indexes and message indexes.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
const reader = await McapIndexedReader.Initialize({ readable });
check(reader.chunkIndexes.length > 0, "the file has chunk indexes");

let indexed = 0;
for await (const message of reader.readMessages()) indexed++;
check(indexed === inFileOrder.length, `the indexes lead to ${indexed} messages, the file holds ${inFileOrder.length}`);
const decoders = new Map();
const decoded = new Map();  // topic -> [value], in file order
for (const message of inFileOrder) {
  const channel = reader.channelsById.get(message.channelId);
  const schema = reader.schemasById.get(channel.schemaId);
  if (!decoders.has(schema.id)) {
    check(schema.encoding === "omgidl" && channel.messageEncoding === "cdr", `${channel.topic}: omgidl / cdr`);
    decoders.set(schema.id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  }
  if (!decoded.has(channel.topic)) decoded.set(channel.topic, []);
  decoded.get(channel.topic).push(decoders.get(schema.id).readMessage(message.data));
}
const total = [...decoded.values()].reduce((n, v) => n + v.length, 0);
check(BigInt(total) === reader.statistics.messageCount, `statistics count ${reader.statistics.messageCount}, read ${total}`);

// 3. The same values as the project's own CSV export (the link frames: one row per frame).
const asNumber = (v) => (typeof v === "bigint" ? Number(v) : typeof v === "boolean" ? (v ? 1 : 0) : v);
const framesTopic = [...decoded.keys()].find((t) => t.endsWith("frame_transforms"));
const flattenFrames = (messages) =>
  messages.flatMap((m, i) =>
    m.transforms.map((f, index) => ({
      index, timestamp_ns: BigInt(f.timestamp.sec) * 1000000000n + BigInt(f.timestamp.nsec),
      parent_frame_id: f.parent_frame_id, child_frame_id: f.child_frame_id,
      translation: [f.translation.x, f.translation.y, f.translation.z],
      rotation: [f.rotation.x, f.rotation.y, f.rotation.z, f.rotation.w], message: i,
    })));
for (const [topic, messages] of decoded) {
  const values = topic === framesTopic ? flattenFrames(messages) : messages;
  const csv = fs.readFileSync(path.join(csvDir, topic.replaceAll("/", "_") + ".csv"), "utf8").trim().split("\n");
  const header = csv[0].split(",");
  check(csv.length - 1 === values.length, `${topic}: ${values.length} messages, ${csv.length - 1} CSV rows`);
  let mismatches = 0;
  values.forEach((value, i) => {
    const row = csv[i + 1].split(",");
    header.forEach((column, c) => {
      if (column.endsWith("_time_ns")) return;
      const seq = column.match(/^(.*)_(\d+)$/) || column.match(/^(translation|rotation)_([xyzw])$/);
      const isSeq = seq && (Array.isArray(value[seq[1]]) || ArrayBuffer.isView(value[seq[1]]));
      const element = seq && /[xyzw]/.test(seq[2]) ? "xyzw".indexOf(seq[2]) : seq && Number(seq[2]);
      const expected = isSeq ? value[seq[1]][element] : value[column];
      if (expected === undefined) {
        if (row[c] !== "") mismatches++;
        return;
      }
      if (typeof expected === "string") {
        if (row[c] !== `"${expected}"`) mismatches++;
      } else if (asNumber(expected) !== Number(row[c])) {
        mismatches++;
      }
    });
  });
  check(mismatches === 0, `${topic}: ${mismatches} values differ from the CSV export`);
}
// 4. The link frames' schema is Foxglove's published one (@foxglove/schemas): every struct it
// uses, field for field, in order, with the same types (Foxglove's Timestamp is OMG IDL's Time;
// the parser names primitives as Foxglove does: float64, uint32, string).
const frameSchema = [...reader.schemasById.values()].find((schema) => schema.name === "foxglove::FrameTransforms");
check(frameSchema !== undefined, "a foxglove::FrameTransforms schema");
const ours = new Map(parseIDL(new TextDecoder().decode(frameSchema.data)).map((d) => [d.name, d.definitions]));
const idlName = (schema) => `foxglove::${schema.name === "Timestamp" ? "Time" : schema.name}`;
const compared = new Set();
const compareStruct = (schema) => {
  if (compared.has(schema.name)) return;
  compared.add(schema.name);
  const fields = ours.get(idlName(schema)) ?? [];
  const expected = schema.fields.map((f) => [f.name, f.type.type === "nested" ? idlName(f.type.schema) : f.type.name,
                                              f.array !== undefined]);
  const got = fields.map((f) => [f.name, f.type, f.isArray === true]);
  check(JSON.stringify(got) === JSON.stringify(expected), `${idlName(schema)}: ${JSON.stringify(got)} is Foxglove's ${JSON.stringify(expected)}`);
  for (const f of schema.fields) if (f.type.type === "nested") compareStruct(f.type.schema);
};
compareStruct(foxgloveSchemas.foxgloveMessageSchemas.FrameTransforms);
check(compared.size === 5, `compared ${[...compared].join(", ")}`);

// 5. The link frames, composed from the base along the chain, put the end effector where the
// controller measured it (x = x_d - e) at every step: the transforms are the core's FK.
const compose = ([p, q], [t, r]) => {  // (p, q) * (t, r): quaternions x, y, z, w
  const [x, y, z, w] = q;
  const rotate = (v) => {  // q v q*
    const u = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
    const uu = [y * u[2] - z * u[1], z * u[0] - x * u[2], x * u[1] - y * u[0]];
    return v.map((c, i) => c + 2 * (w * u[i] + uu[i]));
  };
  const [a, b, c, d] = r;
  return [rotate(t).map((c0, i) => c0 + p[i]),
          [w * a + x * d + y * c - z * b, w * b - x * c + y * d + z * a, w * c + x * b - y * a + z * d,
           w * d - x * a - y * b - z * c]];
};
const byTopic = (suffix) => decoded.get([...decoded.keys()].find((t) => t.endsWith(suffix)));
const setpoints = byTopic("task_setpoint"), status = byTopic("controller_status"), frames = byTopic("frame_transforms");
let worst = 0;
status.forEach((s, k) => {
  let pose = [[0, 0, 0], [0, 0, 0, 1]];
  for (const f of frames[k].transforms) {
    pose = compose(pose, [[f.translation.x, f.translation.y, f.translation.z],
                          [f.rotation.x, f.rotation.y, f.rotation.z, f.rotation.w]]);
  }
  for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(pose[0][i] - (setpoints[k].x[i] - s.e[i])));
});
console.log(`link frames: the composed chain is the controller's x within ${worst.toExponential(2)} m`);
check(frames.length === status.length + 1 && worst < 1e-9,
      `${frames.length} frame messages; the composed chain is the controller's x within ${worst.toExponential(2)} m`);

// 6. The robot description: the URDF byte for byte, as an attachment (its CRC validated) and
// in the metadata, both found through the summary's indexes.
const urdf = new Uint8Array(fs.readFileSync(urdfPath));
const sameBytes = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);
const attachments = [];
for await (const a of reader.readAttachments({ name: "robot.urdf", validateCrcs: true })) attachments.push(a);
check(attachments.length === 1 && attachments[0].mediaType === "application/xml" && sameBytes(attachments[0].data, urdf),
      `one robot.urdf attachment equal to ${urdfPath} (${attachments.length} found)`);
const metadata = [];
for await (const m of reader.readMetadata({ name: "robot_description" })) metadata.push(m);
check(metadata.length === 1 && sameBytes(new TextEncoder().encode(metadata[0].metadata.get("urdf")), urdf) &&
      metadata[0].metadata.get("tip_link") !== undefined,
      `one robot_description metadata record with the URDF (${metadata.length} found)`);
console.log(`decoded ${total} messages on ${decoded.size} topics`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
