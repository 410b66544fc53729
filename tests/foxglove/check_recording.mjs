// Reads a subtask recording with the reference MCAP library (@mcap/core) and decodes every
// message with Foxglove's own OMG IDL deserializer, then compares each value with the CSV
// files of `subtask export`, and the robot description it carries (attachment and metadata,
// through the summary's indexes) with the URDF file.
//   usage: node check_recording.mjs FILE.mcap CSV_DIR URDF
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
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

// 1. Every record, in order, with every CRC validated.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let records = 0;
for (let r; (r = stream.nextRecord()); ) records++;
check(stream.done(), `the stream reader read the whole file (${records} records)`);

// 2. Through the summary: statistics, chunk indexes and message indexes.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
const reader = await McapIndexedReader.Initialize({ readable });
check(reader.chunkIndexes.length > 0, "the file has chunk indexes");

const decoders = new Map();
const decoded = new Map();  // topic -> [value]
for await (const message of reader.readMessages()) {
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

// 3. The same values as the project's own CSV export.
const asNumber = (v) => (typeof v === "bigint" ? Number(v) : typeof v === "boolean" ? (v ? 1 : 0) : v);
for (const [topic, values] of decoded) {
  const csv = fs.readFileSync(path.join(csvDir, topic.replaceAll("/", "_") + ".csv"), "utf8").trim().split("\n");
  const header = csv[0].split(",");
  check(csv.length - 1 === values.length, `${topic}: ${values.length} messages, ${csv.length - 1} CSV rows`);
  let mismatches = 0;
  values.forEach((value, i) => {
    const row = csv[i + 1].split(",");
    header.forEach((column, c) => {
      if (column.endsWith("_time_ns")) return;
      const seq = column.match(/^(.*)_(\d+)$/);
      const isSeq = seq && (Array.isArray(value[seq[1]]) || ArrayBuffer.isView(value[seq[1]]));
      const expected = isSeq ? value[seq[1]][Number(seq[2])] : value[column];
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
// 4. The robot description: the URDF byte for byte, as an attachment (its CRC validated) and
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
